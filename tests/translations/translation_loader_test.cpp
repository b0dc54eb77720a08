// nf::op::applyLanguage on a real QApplication: the embedded catalogue translates, widgets get
// LanguageChange (live switching), Qt's own catalogue comes along, bad input changes nothing.
// Expected texts are read from translations/*.ts with the XML checker, not written here.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLibraryInfo>
#include <QTemporaryDir>
#include <QWidget>

#include "app/settings/translation_loader.h"
#include "ts_audit.h"

namespace {

using nf::op::applyLanguage;
using nf::op::currentLanguage;
using nf::op::languageDisplayName;

class LanguageWatcher : public QWidget {
public:
    using QWidget::QWidget;
    int changes = 0;

protected:
    void changeEvent(QEvent* e) override {
        if (e->type() == QEvent::LanguageChange) ++changes;
        QWidget::changeEvent(e);
    }
};

QString chineseSystemLanguage() {
    return nf::test::tsTranslation(QStringLiteral(NF_TS_DIR "/northfinder_zh_CN.ts"), "nf::op::Language",
                                   "System language");
}

bool haveQtChinese() { return QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + "/qtbase_zh_CN.qm"); }

// Qt's standard "Cancel" button text (context QPlatformTheme in qtbase_*.qm).
QString qtCancel() { return QCoreApplication::translate("QPlatformTheme", "Cancel"); }

class TranslationLoader : public ::testing::Test {
protected:
    void TearDown() override { nf::op::setCatalogueDirectory(":/i18n"); }
};

TEST_F(TranslationLoader, ChineseTranslatesAndNotifiesWidgetsLive) {
    const QString expected = chineseSystemLanguage();
    ASSERT_FALSE(expected.isEmpty()) << "translations/northfinder_zh_CN.ts must translate 'System language'";
    ASSERT_NE(expected, "System language");

    ASSERT_TRUE(applyLanguage("en"));
    LanguageWatcher window;
    auto* child = new LanguageWatcher(&window);
    QCoreApplication::processEvents();
    window.changes = child->changes = 0;

    QString error;
    ASSERT_TRUE(applyLanguage("zh_CN", &error)) << error.toStdString();
    QCoreApplication::processEvents();  // QApplication posts LanguageChange to top-level widgets
    EXPECT_GT(window.changes, 0);
    EXPECT_GT(child->changes, 0);
    EXPECT_EQ(currentLanguage(), "zh_CN");
    EXPECT_EQ(languageDisplayName("system"), expected);
    EXPECT_EQ(QLocale().language(), QLocale::Chinese);
    EXPECT_EQ(QLocale().territory(), QLocale::China);
    if (haveQtChinese()) {
        EXPECT_EQ(qtCancel(), QString::fromUtf8("取消"));
    } else {
        EXPECT_EQ(qtCancel(), "Cancel");
    }
}

TEST_F(TranslationLoader, EnglishRestoresTheSourceTexts) {
    ASSERT_TRUE(applyLanguage("zh_CN"));
    LanguageWatcher window;
    QCoreApplication::processEvents();
    window.changes = 0;

    ASSERT_TRUE(applyLanguage("en"));
    QCoreApplication::processEvents();
    EXPECT_GT(window.changes, 0);
    EXPECT_EQ(currentLanguage(), "en");
    EXPECT_EQ(languageDisplayName("system"), "System language");
    EXPECT_EQ(qtCancel(), "Cancel");
    EXPECT_EQ(QLocale().language(), QLocale::English);
}

TEST_F(TranslationLoader, UnknownCodeIsRejectedAndChangesNothing) {
    ASSERT_TRUE(applyLanguage("zh_CN"));
    LanguageWatcher window;
    QCoreApplication::processEvents();
    window.changes = 0;
    const QString before = languageDisplayName("system");

    QString error;
    EXPECT_FALSE(applyLanguage("fr", &error));
    // In the current UI language (Chinese here), naming the code and what is accepted.
    EXPECT_TRUE(error.contains("fr")) << error.toStdString();
    EXPECT_TRUE(error.contains("system, en, zh_CN")) << error.toStdString();
    QCoreApplication::processEvents();
    EXPECT_EQ(window.changes, 0);
    EXPECT_EQ(currentLanguage(), "zh_CN");
    EXPECT_EQ(languageDisplayName("system"), before);
    EXPECT_EQ(QLocale().language(), QLocale::Chinese);
    EXPECT_FALSE(applyLanguage("", &error));
    EXPECT_FALSE(applyLanguage("zh", &error));
}

TEST_F(TranslationLoader, MissingCatalogueIsReportedAndChangesNothing) {
    ASSERT_TRUE(applyLanguage("en"));
    QTemporaryDir empty;
    nf::op::setCatalogueDirectory(empty.path());
    QString error;
    EXPECT_FALSE(applyLanguage("zh_CN", &error));
    EXPECT_TRUE(error.contains(QDir::toNativeSeparators(empty.path()))) << error.toStdString();
    EXPECT_TRUE(error.contains("northfinder_zh_CN.qm")) << error.toStdString();
    EXPECT_EQ(currentLanguage(), "en");
    EXPECT_EQ(languageDisplayName("system"), "System language");
    EXPECT_EQ(QLocale().language(), QLocale::English);
}

TEST_F(TranslationLoader, LoadsTheCataloguesAsInstalledFiles) {
    // The .qm files lrelease wrote, which `cmake --install` copies to share/northfinder/translations.
    nf::op::setCatalogueDirectory(NF_QM_DIR);
    QString error;
    ASSERT_TRUE(applyLanguage("zh_CN", &error)) << error.toStdString();
    EXPECT_EQ(languageDisplayName("system"), chineseSystemLanguage());
    ASSERT_TRUE(applyLanguage("en"));
}

TEST_F(TranslationLoader, SystemFollowsTheDesktopLocale) {
    ASSERT_TRUE(applyLanguage("system"));
    EXPECT_EQ(currentLanguage(), "system");
    EXPECT_EQ(QLocale().name(), QLocale::system().name());
    // Our catalogue for a Simplified-Chinese desktop, the English source texts for one without
    // a catalogue of ours.
    const QLocale system = QLocale::system();
    if (system.language() == QLocale::Chinese && system.script() != QLocale::TraditionalChineseScript &&
        system.territory() != QLocale::Taiwan && system.territory() != QLocale::HongKong) {
        EXPECT_EQ(languageDisplayName("system"), chineseSystemLanguage());
    } else {
        EXPECT_EQ(languageDisplayName("system"), "System language");
    }
}

TEST_F(TranslationLoader, EveryOfferedLanguageApplies) {
    for (const QString& code : nf::op::supportedLanguages()) {
        QString error;
        EXPECT_TRUE(applyLanguage(code, &error)) << code.toStdString() << ": " << error.toStdString();
        EXPECT_FALSE(languageDisplayName(code).isEmpty()) << code.toStdString();
    }
    EXPECT_TRUE(languageDisplayName("xx").isEmpty());
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
