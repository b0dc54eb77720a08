#include "app/settings/translation_loader.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QPointer>
#include <QTranslator>

#include <memory>
#include <optional>

namespace nf::op {
namespace {

// The catalogue file names are <kBaseName>_<locale>.qm (lupdate/lrelease convention).
constexpr auto kBaseName = "northfinder";
// This file's messages share one translation context (free functions have no class tr());
// lupdate only recognises QCoreApplication::translate with the literal context written out.

struct LoaderState {
    // Parented to the application (deleted with it); QPointer notices that.
    QPointer<QTranslator> app;
    QPointer<QTranslator> qt;
    QString current;
    QString directory = QStringLiteral(":/i18n");
};

LoaderState& state() {
    static LoaderState s;
    return s;
}

std::optional<QLocale> localeFor(const QString& code) {
    if (code == QLatin1String("system")) return QLocale::system();
    if (code == QLatin1String("en")) return QLocale(QLocale::English, QLocale::UnitedStates);
    if (code == QLatin1String("zh_CN"))
        return QLocale(QLocale::Chinese, QLocale::SimplifiedChineseScript, QLocale::China);
    return std::nullopt;
}

void removeInstalled() {
    LoaderState& s = state();
    for (QPointer<QTranslator>* t : {&s.app, &s.qt}) {
        if (*t) {
            QCoreApplication::removeTranslator(*t);
            delete t->data();
        }
        *t = nullptr;
    }
}

}  // namespace

QStringList supportedLanguages() { return {QStringLiteral("system"), QStringLiteral("en"), QStringLiteral("zh_CN")}; }

QString languageDisplayName(const QString& code) {
    if (code == QLatin1String("system")) return QCoreApplication::translate("nf::op::Language", "System language");
    if (code == QLatin1String("en")) return QStringLiteral("English");
    if (code == QLatin1String("zh_CN")) return QStringLiteral("简体中文");
    return {};
}

bool applyLanguage(const QString& code, QString* error) {
    auto fail = [error](const QString& message) {
        if (error) *error = message;
        return false;
    };
    QCoreApplication* application = QCoreApplication::instance();
    if (!application)
        return fail(QCoreApplication::translate("nf::op::Language",
                                                "cannot set the language '%1' before the application object exists")
                        .arg(code));
    const std::optional<QLocale> locale = localeFor(code);
    if (!locale)
        return fail(QCoreApplication::translate("nf::op::Language", "unknown language '%1' (expected one of: %2)")
                        .arg(code, supportedLanguages().join(QStringLiteral(", "))));

    LoaderState& s = state();
    // Load everything first, so that a failure leaves the installed translators untouched.
    auto appTranslator = std::make_unique<QTranslator>(application);
    const bool english = locale->language() == QLocale::English;
    if (!appTranslator->load(*locale, QString::fromLatin1(kBaseName), QStringLiteral("_"), s.directory)) {
        // English is the source language: its catalogue only carries plural forms, and a
        // system locale without a catalogue of ours (fr_FR, say) falls back to English too.
        if (!english && code != QLatin1String("system"))
            return fail(
                QCoreApplication::translate("nf::op::Language", "no catalogue for '%1' in %2 (expected %3_%1.qm)")
                    .arg(code, QDir::toNativeSeparators(s.directory), QString::fromLatin1(kBaseName)));
        appTranslator.reset();
    }
    // Qt's own strings (standard buttons, file dialogs) come with the system's Qt when its
    // translations are installed (Debian: qt6-translations-l10n); without them they stay English.
    auto qtTranslator = std::make_unique<QTranslator>(application);
    if (english || !qtTranslator->load(*locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                                       QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        qtTranslator.reset();

    removeInstalled();
    // Translators are searched last-installed first: ours goes last so it wins over Qt's.
    if (qtTranslator) {
        QCoreApplication::installTranslator(qtTranslator.get());
        s.qt = qtTranslator.release();
    }
    if (appTranslator) {
        QCoreApplication::installTranslator(appTranslator.get());
        s.app = appTranslator.release();
    }
    QLocale::setDefault(*locale);
    s.current = code;
    return true;
}

QString currentLanguage() { return state().current; }

QString catalogueDirectory() { return state().directory; }

void setCatalogueDirectory(const QString& directory) { state().directory = directory; }

}  // namespace nf::op
