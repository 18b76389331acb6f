// imulab: the bench application for the MEMS IMU reliability procedure.
#include "AppLog.h"
#include "MainWindow.h"
#include "Theme.h"
#include "SettingsDialog.h"
#include "Translations.h"
#include "lab/LabDatabase.h"

#include "imulab/version.h"
#include "platform/RuntimeDir.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QTimer>

int main(int argc, char **argv)
{
    imulab::platform::ensureRuntimeDir();
    imulab::ui::installMessageHandler();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("imulab"));
    QApplication::setApplicationName(QStringLiteral("imulab"));
    QApplication::setApplicationDisplayName(QStringLiteral("IMU Reliability Lab"));
    QGuiApplication::setDesktopFileName(QStringLiteral("org.imulab.ImuLab")); // the window's app id: the menu entry's icon
    QApplication::setApplicationVersion(QLatin1String(imulab::kVersion));
    QApplication::setStyle(QStringLiteral("Fusion"));

    const QString language = imulab::ui::SettingsDialog::language();
    imulab::ui::installTranslations(language.isEmpty() ? QLocale() : QLocale(language));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "IMU Reliability Lab"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption quitAfter(QStringLiteral("quit-after"),
                                       QApplication::translate("main", "Close the window after MS milliseconds "
                                                                       "(smoke tests, scripted screenshots)."),
                                       QStringLiteral("MS"));
    parser.addOption(quitAfter);
    const QCommandLineOption db(QStringLiteral("db"),
                                QApplication::translate("main", "Open the lab database FILE (default: the one used last, "
                                                                "else the application's data folder)."),
                                QStringLiteral("FILE"));
    parser.addOption(db);
    parser.process(app);

    imulab::ui::Theme::instance().restore();
    imulab::ui::MainWindow window;
    window.show();
    window.openDatabase(parser.isSet(db) ? parser.value(db) : imulab::ui::LabDatabase::rememberedPath());
    if (parser.isSet(quitAfter))
        QTimer::singleShot(parser.value(quitAfter).toInt(), &window, &QWidget::close);
    return QApplication::exec();
}
