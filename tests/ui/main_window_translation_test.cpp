// The main window in Simplified Chinese: after nf::op::applyLanguage("zh_CN") every text a user
// sees in the window (labels, buttons, group and menu titles, menu actions, tabs, tool tips,
// placeholders, combo items, dock titles) carries no untranslated English word, and switching
// back to English re-applies the English texts live.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QtCharts/QAbstractAxis>
#include <QtCharts/QAbstractSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>

#include "app/settings/translation_loader.h"
#include "gui_app.h"
#include "app/station/station.h"
#include "ui/archive_browser.h"
#include "owning_main_window.h"
#include "ui/main_window.h"
#include "ui/session_panel.h"

namespace nf::ui {
namespace {

struct Text {
    QString where;  // widget class and object name, to find the culprit
    QString text;
};

QString describe(const QObject* o) {
    return QString::fromLatin1(o->metaObject()->className()) + " '" + o->objectName() + "'";
}

// Rich text (labels with <b>, tool tips) compared as the user reads it.
QString plain(const QString& s) {
    if (!Qt::mightBeRichText(s)) return s;
    QTextDocument d;
    d.setHtml(s);
    return d.toPlainText();
}

void addAction(QList<Text>& out, const QAction* a) {
    if (a->isSeparator()) return;
    out << Text{"QAction " + a->objectName(), a->text()} << Text{"QAction tooltip " + a->objectName(), a->toolTip()};
    if (a->menu()) {
        out << Text{"QMenu " + a->menu()->objectName(), a->menu()->title()};
        for (const QAction* sub : a->menu()->actions()) addAction(out, sub);
    }
}

QList<Text> visibleTexts(const QMainWindow& w) {
    QList<Text> out;
    out << Text{"window title", w.windowTitle()};
    for (const QLabel* l : w.findChildren<QLabel*>())
        out << Text{describe(l), l->text()} << Text{describe(l), l->toolTip()};
    for (const QAbstractButton* b : w.findChildren<QAbstractButton*>())
        out << Text{describe(b), b->text()} << Text{describe(b) + " tooltip", b->toolTip()};
    for (const QGroupBox* g : w.findChildren<QGroupBox*>()) out << Text{describe(g), g->title()};
    for (const QTabBar* t : w.findChildren<QTabBar*>())
        for (int i = 0; i < t->count(); ++i)
            out << Text{describe(t), t->tabText(i)} << Text{describe(t) + " tooltip", t->tabToolTip(i)};
    for (const QDockWidget* d : w.findChildren<QDockWidget*>()) out << Text{describe(d), d->windowTitle()};
    for (const QLineEdit* e : w.findChildren<QLineEdit*>())
        out << Text{describe(e) + " placeholder", e->placeholderText()} << Text{describe(e) + " tooltip", e->toolTip()};
    for (const QComboBox* c : w.findChildren<QComboBox*>()) {
        out << Text{describe(c) + " tooltip", c->toolTip()};
        for (int i = 0; i < c->count(); ++i) out << Text{describe(c) + " item", c->itemText(i)};
    }
    for (const QAction* a : w.menuBar()->actions()) addAction(out, a);
    // The plots: titles, axis titles and legends (chart items, not widgets).
    for (const QChartView* v : w.findChildren<QChartView*>()) {
        const QChart* c = v->chart();
        const QString where = "chart '" + c->title() + "'";
        out << Text{where + " title", c->title()};
        for (const QAbstractAxis* a : c->axes()) out << Text{where + " axis", a->titleText()};
        for (const QAbstractSeries* s : c->series()) out << Text{where + " series", s->name()};
        for (const QLegendMarker* m : c->legend()->markers()) out << Text{where + " legend", m->label()};
    }
    QList<Text> nonEmpty;
    for (Text& t : out) {
        t.text = plain(t.text);
        if (!t.text.trimmed().isEmpty()) nonEmpty << t;
    }
    return nonEmpty;
}

// Latin words a Chinese user reads as such: unit and file-format symbols, abbreviations of the
// field, keys, and the simulator's and devices' names shown as data; GNU Gama's XML is the
// input format of the survey-adjustment program (Job ▸ Export).
const QSet<QString>& allowed() {
    static const QSet<QString> words = {
        "CRC", "JSON", "CSV", "PDF",    "DMS",   "ARW", "RMS", "rms",    "UTC",    "SHA", "USB", "mil",  "gon", "Hz",
        "kHz", "min",  "ms",  "Ctrl",   "Shift", "Esc", "nfr", "sqlite", "json",   "csv", "pdf", "sin",  "cos", "sqrt",
        "id",  "dev",  "tty", "ttyUSB", "pts",   "rad", "deg", "mrad",   "arcsec", "XML", "GNU", "Gama",
    };
    return words;
}

QStringList untranslatedWords(const QString& text) {
    QString t = text;
    t.remove(QRegularExpression(QStringLiteral("(/[\\w.-]+)+")));  // file and device paths
    t.remove(QRegularExpression(QStringLiteral("\\b[\\w.-]+\\.(sqlite|json|csv|pdf|nfr|ini)\\b")));
    QStringList bad;
    const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
    for (auto it = word.globalMatch(t); it.hasNext();) {
        const QString w = it.next().captured();
        if (!allowed().contains(w)) bad << w;
    }
    return bad;
}

bool hasChinese(const QString& s) { return s.contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]"))); }

// After a finished session (its state, result, quality checks, plots and archive details on
// screen), a live switch both ways leaves no text of the other language anywhere.
TEST(MainWindowTranslation, LiveSwitchAfterASessionLeavesNoOldLanguageTextBothWays) {
    test::guiApp();
    QTemporaryDir dir;
    MainWindowOptions o;
    o.archivePath = dir.filePath("archive.sqlite");
    o.simulatorTimeScale = 200.0;
    test::OwningMainWindow window(dir.filePath("settings.ini"), o);
    window.resize(1400, 900);
    window.show();
    ASSERT_TRUE(test::waitFor([&] { return window.station().linkState() == op::LinkState::Connected; }, 5000));
    window.sessionPanel()->setDuration(120.0);
    window.findButton()->click();
    ASSERT_TRUE(test::waitFor(
        [&] { return window.station().lastOutcome().has_value() && !window.station().isRunning(); }, 60000));
    window.archiveBrowser()->parentWidget()->show();
    window.archiveBrowser()->refresh();
    window.archiveBrowser()->selectSessions({window.station().sessionId()});
    QCoreApplication::processEvents();
    ASSERT_TRUE(test::waitFor([&] { return window.archiveBrowser()->shownSessionId() == window.station().sessionId(); },
                              10000));

    QString error;
    ASSERT_TRUE(op::applyLanguage("zh_CN", &error)) << error.toStdString();
    QCoreApplication::processEvents();
    QStringList problems;
    for (const Text& t : visibleTexts(window)) {
        const QStringList bad = untranslatedWords(t.text);
        if (!bad.isEmpty()) problems << t.where + ": \"" + t.text + "\" (" + bad.join(", ") + ")";
    }
    EXPECT_TRUE(problems.isEmpty()) << problems.size() << " texts still English after the switch:\n"
                                    << problems.join('\n').toStdString();

    ASSERT_TRUE(op::applyLanguage("en", &error)) << error.toStdString();
    QCoreApplication::processEvents();
    problems.clear();
    for (const Text& t : visibleTexts(window))
        if (hasChinese(t.text)) problems << t.where + ": \"" + t.text + "\"";
    EXPECT_TRUE(problems.isEmpty()) << problems.size() << " texts still Chinese after switching back:\n"
                                    << problems.join('\n').toStdString();
}

TEST(MainWindowTranslation, EveryVisibleTextIsChineseThenEnglishAgain) {
    test::guiApp();
    QTemporaryDir dir;
    MainWindowOptions o;
    o.archivePath = dir.filePath("archive.sqlite");
    o.autoConnectSimulator = false;
    test::OwningMainWindow window(dir.filePath("settings.ini"), o);
    window.show();
    ASSERT_EQ(window.findButton()->text(), "Find North");

    QString error;
    ASSERT_TRUE(op::applyLanguage("zh_CN", &error)) << error.toStdString();
    QCoreApplication::processEvents();  // LanguageChange is delivered through the event loop

    const QList<Text> texts = visibleTexts(window);
    // The walk must have found the window's texts, or the check below proves nothing.
    ASSERT_GT(texts.size(), 60);
    int chinese = 0;
    QStringList problems;
    for (const Text& t : texts) {
        if (t.text.contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]")))) ++chinese;
        const QStringList bad = untranslatedWords(t.text);
        if (!bad.isEmpty()) problems << t.where + ": \"" + t.text + "\" (" + bad.join(", ") + ")";
    }
    EXPECT_TRUE(problems.isEmpty()) << problems.size() << " untranslated texts:\n" << problems.join('\n').toStdString();
    EXPECT_GT(chinese, texts.size() / 2) << "few texts are Chinese";
    EXPECT_NE(window.findButton()->text(), "Find North");
    EXPECT_TRUE(window.findButton()->text().contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]"))))
        << window.findButton()->text().toStdString();

    // Live switching: back to English without rebuilding the window.
    ASSERT_TRUE(op::applyLanguage("en", &error)) << error.toStdString();
    QCoreApplication::processEvents();
    EXPECT_EQ(window.findButton()->text(), "Find North");
    EXPECT_EQ(window.windowTitle(), "North Finder");
}

}  // namespace
}  // namespace nf::ui
