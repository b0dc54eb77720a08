#include "ui/help_actions.h"

#include <QAction>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QUrl>
#include <QWidget>

namespace nf::ui {
namespace {

struct Help {
    Q_DECLARE_TR_FUNCTIONS(nf::ui::Help)
};

void collect(const QList<QAction*>& actions, QStringList& out) {
    for (QAction* a : actions) {
        if (a->menu()) {
            collect(a->menu()->actions(), out);
            continue;
        }
        if (a->shortcut().isEmpty()) continue;
        QString text = a->text();
        text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
        const QString line = a->shortcut().toString(QKeySequence::NativeText) + QLatin1Char('\t') + text;
        if (!out.contains(line)) out << line;
    }
}

}  // namespace

QStringList manualCandidates() {
    return {QDir(QCoreApplication::applicationDirPath())
                .absoluteFilePath(QStringLiteral("../share/doc/northfinder/manual.md")),
            QStringLiteral(NF_SOURCE_DIR "/docs/manual.md")};
}

QString manualPath() {
    for (const QString& c : manualCandidates())
        if (QFileInfo(c).isFile()) return QFileInfo(c).canonicalFilePath();
    return {};
}

void openManual(QWidget* parent) {
    const QString path = manualPath();
    if (!path.isEmpty() && QDesktopServices::openUrl(QUrl::fromLocalFile(path))) return;
    QMessageBox::information(parent, Help::tr("Manual"),
                             path.isEmpty()
                                 ? Help::tr("The manual was not found. It was looked for at:\n%1")
                                       .arg(manualCandidates().join(QLatin1Char('\n')))
                                 : Help::tr("No program to show the manual is set up on this desktop. Open it "
                                            "yourself:\n%1")
                                       .arg(path));
}

QStringList shortcutLines(const QWidget* window) {
    QStringList out;
    if (const auto* w = qobject_cast<const QWidget*>(window)) {
        if (const QMenuBar* bar = w->findChild<QMenuBar*>()) collect(bar->actions(), out);
        collect(w->actions(), out);
    }
    return out;
}

void showShortcuts(QWidget* parent) {
    QString html = QStringLiteral("<table>");
    for (const QString& line : shortcutLines(parent)) {
        const QStringList parts = line.split(QLatin1Char('\t'));
        html += QStringLiteral("<tr><td><b>%1</b></td><td>&nbsp;&nbsp;%2</td></tr>")
                    .arg(parts.value(0).toHtmlEscaped(), parts.value(1).toHtmlEscaped());
    }
    html += QStringLiteral("</table><p>%1</p>").arg(Help::tr("In the live plots the mouse wheel zooms the time axis."));
    QMessageBox box(QMessageBox::NoIcon, Help::tr("Keyboard shortcuts"), html, QMessageBox::Close, parent);
    box.setObjectName(QStringLiteral("shortcutsBox"));
    box.setTextFormat(Qt::RichText);
    box.exec();
}

}  // namespace nf::ui
