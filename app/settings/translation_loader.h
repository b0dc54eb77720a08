// The user-interface language: installs the application's catalogue (embedded under :/i18n by
// the translations/ target) and Qt's own (qtbase_*.qm from QLibraryInfo::TranslationsPath, for
// the standard dialogs' buttons) on the running QCoreApplication. Installing a translator sends
// QEvent::LanguageChange, which QApplication forwards to every top-level widget, so a window
// that re-applies its texts in changeEvent() switches language live.
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

namespace nf::op {

/// Language codes offered in Settings: "system" (follow the desktop's locale), "en", "zh_CN".
QStringList supportedLanguages();

/// The name shown for a code in a language chooser: languages by their own name (so a user
/// finds theirs whatever the current language), "system" translated. Empty for an unknown code.
QString languageDisplayName(const QString& code);

/// Switches the running application to `code` (one of supportedLanguages()). Also makes the
/// chosen locale the default QLocale, so numbers and dates shown in the UI follow it (files
/// keep using QLocale::c()). On failure (unknown code, no application object, missing
/// catalogue) returns false, sets *error to a message naming the problem, and changes nothing.
bool applyLanguage(const QString& code, QString* error = nullptr);

/// The code last applied successfully, empty before the first call.
QString currentLanguage();

/// Where the application's catalogues are looked up (":/i18n" unless overridden; the override
/// exists so the installed share/northfinder/translations or a test directory can be used).
QString catalogueDirectory();
void setCatalogueDirectory(const QString& directory);

}  // namespace nf::op
