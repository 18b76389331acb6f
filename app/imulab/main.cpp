// imulab: the bench application for the MEMS IMU reliability procedure.
#include "AppLog.h"
#include "MainWindow.h"
#include "Theme.h"
#include "SettingsDialog.h"
#include "Translations.h"
#include "SingleInstance.h"
#include "lab/LabDatabase.h"

#include "imulab/version.h"
#include "platform/RuntimeDir.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>

#include <cstdio>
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
    parser.addPositionalArgument(QStringLiteral("files"),
                                 QApplication::translate("main", "Session-transfer files (.imulab) to import into the lab database."),
                                 QStringLiteral("[FILE.imulab...]"));
    parser.process(app);

    // One window per lab database: a second start on the same file hands its files to the first.
    const QString databasePath = parser.isSet(db) ? parser.value(db) : imulab::ui::LabDatabase::rememberedPath();
    QStringList files;
    for (const QString &f : parser.positionalArguments())
        files << QFileInfo(f).absoluteFilePath();
    imulab::ui::SingleInstance instance(databasePath);
    if (instance.forward(QStringList{QStringLiteral("raise")} + files)) {
        std::fprintf(stderr, "%s\n",
                     qPrintable(QApplication::translate("main", "imulab: %1 is already open in another window; it was brought to the front%2")
                                    .arg(databasePath, files.isEmpty() ? QString() : QApplication::translate("main", " and given the files"))));
        return 0;
    }
    if (QString why; !instance.listen(&why))
        std::fprintf(stderr, "%s\n", qPrintable(QApplication::translate("main", "imulab: a second window on %1 will not be noticed: %2").arg(databasePath, why)));

    imulab::ui::Theme::instance().restore();
    imulab::ui::MainWindow window;
    window.show();
    window.openDatabase(databasePath);
    for (const QString &f : files)
        window.importSessionFile(f);
    QObject::connect(&instance, &imulab::ui::SingleInstance::messageReceived, &window, [&window](const QStringList &message) {
        window.setWindowState((window.windowState() & ~Qt::WindowMinimized) | Qt::WindowActive);
        window.raise();
        window.activateWindow();
        for (const QString &f : message.mid(1))
            window.importSessionFile(f);
    });
    if (parser.isSet(quitAfter))
        QTimer::singleShot(parser.value(quitAfter).toInt(), &window, &QWidget::close);
    return QApplication::exec();
}
