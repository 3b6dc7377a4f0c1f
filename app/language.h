// language.h - the console's languages: which exist, which is in use, switching at run time.
//
// English is the source language; Spanish and French come as translations embedded under
// :/i18n (spoonful_<lang>.qm, built from translations/). Qt's own strings (the standard buttons
// and context menus) come from Qt's qtbase_<lang>.qm. The choice "System" follows the system
// locale. Switching installs new translators, and Qt sends QEvent::LanguageChange to every
// widget, which retranslates itself in changeEvent().
#ifndef SPOONFUL_APP_LANGUAGE_H
#define SPOONFUL_APP_LANGUAGE_H

#include <QList>
#include <QString>

namespace spoonful::ui {

class Language {
public:
    struct Choice {
        QString code;       // "en", "es", "fr"
        QString nativeName; // "English", "Español", "Français": never translated
    };
    // The languages the console speaks, English first.
    static QList<Choice> available();

    // Installs the translators for code ("" = follow the system locale); a code that is not
    // available falls back to English. Returns the language now in use ("en", "es", "fr").
    static QString apply(const QString &code);
    // The language in use ("en" when nothing was installed).
    static QString current();

    // The user's choice, kept in the preferences ("console/language"); "" = the system's.
    static QString preferred();
    static void setPreferred(const QString &code);
};

} // namespace spoonful::ui

#endif
