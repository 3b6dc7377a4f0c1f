// language.cpp - see language.h.
#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

namespace spoonful::ui {

namespace {

const char kPreferenceKey[] = "console/language";

// Owned by the application object, so they live exactly as long as it does.
QPointer<QTranslator> g_app;
QPointer<QTranslator> g_qt;
QString g_current = QStringLiteral("en");

bool isAvailable(const QString &code)
{
    for (const Language::Choice &c : Language::available())
        if (c.code == code)
            return true;
    return false;
}

} // namespace

QList<Language::Choice> Language::available()
{
    return {{QStringLiteral("en"), QStringLiteral("English")},
            {QStringLiteral("es"), QStringLiteral("Español")},
            {QStringLiteral("fr"), QStringLiteral("Français")}};
}

QString Language::apply(const QString &code)
{
    QCoreApplication *app = QCoreApplication::instance();
    if (!app)
        return g_current;
    if (g_app) {
        QCoreApplication::removeTranslator(g_app);
        delete g_app;
    }
    if (g_qt) {
        QCoreApplication::removeTranslator(g_qt);
        delete g_qt;
    }

    const QLocale locale = code.isEmpty() ? QLocale::system()
                                          : QLocale(isAvailable(code) ? code : QStringLiteral("en"));
    QLocale::setDefault(locale);

    // QTranslator::load(QLocale, ...) walks the locale's UI languages ("es-MX", "es", ...), so a
    // Mexican system picks up the Spanish file. English has no file: the source text is English.
    auto *mine = new QTranslator(app);
    if (mine->load(locale, QStringLiteral("spoonful"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        QCoreApplication::installTranslator(mine);
        g_app = mine;
        g_current = mine->language().left(2);
    } else {
        delete mine;
        g_current = QStringLiteral("en");
    }
    // Qt's own strings only where ours exist too: a German system gets an English console with
    // English standard buttons, not a mixture.
    if (g_current != QLatin1String("en")) {
        auto *qt = new QTranslator(app);
        if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                     QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QCoreApplication::installTranslator(qt);
            g_qt = qt;
        } else {
            delete qt;
        }
    }
    return g_current;
}

QString Language::current() { return g_current; }

QString Language::preferred()
{
    const QString code = QSettings().value(QLatin1String(kPreferenceKey)).toString();
    return isAvailable(code) ? code : QString();
}

void Language::setPreferred(const QString &code)
{
    QSettings().setValue(QLatin1String(kPreferenceKey), isAvailable(code) ? code : QString());
}

} // namespace spoonful::ui
