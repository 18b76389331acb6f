#include "Translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLoggingCategory>
#include <QTranslator>

Q_LOGGING_CATEGORY(lcTranslations, "imulab.ui.i18n", QtInfoMsg)

namespace imulab::ui {

QString installTranslations(const QLocale &locale)
{
    auto *qt = new QTranslator(QCoreApplication::instance());
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    auto *app = new QTranslator(QCoreApplication::instance());
    if (!app->load(locale, QStringLiteral("imulab"), QStringLiteral("_"), QStringLiteral(":/i18n")) &&
        !app->load(QStringLiteral("imulab_en"), QStringLiteral(":/i18n"))) {
        qCWarning(lcTranslations) << "no translation found, not even English's plural forms";
        delete app;
        return {};
    }
    QCoreApplication::installTranslator(app);
    qCDebug(lcTranslations) << "installed" << app->language() << "for" << locale.name();
    return app->language();
}

} // namespace imulab::ui
