// Screenshot tour: drives the real main window through its screens on a demo lab database (made by
// the same "Create the demo" path a newcomer uses) and saves a PNG of each. Run under Xvfb
// (tests/screenshots/take.sh) or with QT_QPA_PLATFORM=offscreen.
//   screenshot_tour OUTPUT_DIR
#include "AppLog.h"
#include "platform/RuntimeDir.h"
#include "MainWindow.h"
#include "ManualWindow.h"
#include "Shots.h"
#include "NoticeBar.h"
#include "SettingsDialog.h"
#include "Theme.h"
#include "Translations.h"
#include "allan/AllanView.h"
#include "devices/BenchPage.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "acquisition/Recorder.h"
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "review/ReviewView.h"
#include "store/RecordingRepository.h"
#include "units/UnitsBrowser.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>

using namespace imulab;
using shots::pause;
using shots::shoot;

int main(int argc, char **argv)
{
    platform::ensureRuntimeDir();
    ui::installMessageHandler();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("imulab-screenshots"));
    QApplication::setApplicationName(QStringLiteral("imulab-screenshots"));
    QApplication::setStyle(QStringLiteral("Fusion"));
    ui::installTranslations(); // as the application does: "1 curve", not "1 curve(s)"
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("screenshots");
    QDir().mkpath(out);
    QTemporaryDir data;
    QSettings().clear();

    ui::MainWindow window;
    window.resize(1500, 950);
    window.show();
    auto *tabs = window.findChild<QTabWidget *>(QStringLiteral("mainTabs"));
    window.openDatabase(data.filePath(QStringLiteral("lab.sqlite")));
    shoot(&window, out, QStringLiteral("01-first-start-demo-offer.png"));

    QSignalSpy demo(window.demoBuilder(), &procedure::DemoBuilder::finished);
    window.createDemo();
    demo.wait(600000);

    tabs->setCurrentWidget(window.unitsBrowser());
    shoot(&window, out, QStringLiteral("02-units-sessions-recordings.png"));

    // Live: the virtual IMU, then a recording of it
    tabs->setCurrentWidget(window.benchPage());
    auto *device = window.benchPage()->devicePanel();
    ui::DeviceSettings s;
    s.kind = ui::DeviceSettings::Kind::Virtual;
    device->setSettings(s);
    device->connectDevice();
    pause(4000);
    auto *record = window.benchPage()->recordPanel();
    record->setUnitSerial(QStringLiteral("VIRT-DEMO-01"));
    record->startRecording();
    pause(3000);
    shoot(&window, out, QStringLiteral("03-live-recording.png"));
    QSignalSpy stopped(record->recorder(), &acquisition::Recorder::stopped);
    record->stopRecording();
    stopped.wait(10000);
    device->disconnectDevice();

    // Review: the static recording after vibration, whole, then one second of it
    const auto recs = store::RecordingRepository(*window.database()->connection(), {}).list({});
    qint64 before = 0, after = 0, six = 0;
    for (const auto &r : recs) {
        const bool damaged = r.source.value(QStringLiteral("damaged")).toBool();
        const bool isStatic = r.source.value(QStringLiteral("sequence")).toString().startsWith(QLatin1String("+z:"));
        if (isStatic && !damaged && !before)
            before = r.id;
        if (isStatic && damaged && !after)
            after = r.id;
        if (!isStatic && !six && r.source.value(QStringLiteral("demo")).toBool())
            six = r.id;
    }
    auto *review = window.reviewView();
    tabs->setCurrentWidget(review);
    QSignalSpy loaded(review, &ui::ReviewView::spanLoaded);
    review->openRecording(six);
    loaded.wait(20000);
    shoot(&window, out, QStringLiteral("04-review-six-position-overview.png"));
    loaded.clear();
    review->setSpan(100, 101.5);
    loaded.wait(20000);
    shoot(&window, out, QStringLiteral("05-review-zoomed-to-samples.png"));

    // Allan: before vs after vibration, from the stored recordings through the Review button
    auto *allan = window.allanView();
    QSignalSpy done(allan, &ui::AllanView::computed);
    for (qint64 id : {before, after}) {
        tabs->setCurrentWidget(review);
        loaded.clear();
        review->openRecording(id);
        loaded.wait(20000);
        review->requestAllan();
        done.wait(600000);
    }
    shoot(&window, out, QStringLiteral("06-allan-before-after-from-store.png"));

    ui::Theme::instance().set(ui::Theme::Kind::Dark);
    tabs->setCurrentWidget(review);
    shoot(&window, out, QStringLiteral("07-review-dark.png"));
    ui::Theme::instance().set(ui::Theme::Kind::Light);

    // Settings, and a text device's protocol settings on the Live tab.
    if (auto *settings = window.findChild<QAction *>(QStringLiteral("actionSettings"))) {
        settings->trigger();
        if (auto *dialog = window.findChild<ui::SettingsDialog *>()) {
            dialog->adjustSize();
            shoot(dialog, out, QStringLiteral("08-settings.png"));
            dialog->close();
        }
    }
    device->disconnectDevice();
    ui::DeviceSettings text;
    text.kind = ui::DeviceSettings::Kind::Serial;
    text.port = QStringLiteral("/dev/ttyACM0");
    text.protocol = QStringLiteral("text");
    text.baud = 115200;
    text.textColumns = QStringLiteral("t,ax,ay,az,gx,gy,gz");
    text.textAccUnit = QStringLiteral("m/s2");
    text.textTimeUnit = QStringLiteral("ms");
    device->setSettings(text);
    tabs->setCurrentWidget(window.benchPage());
    shoot(&window, out, QStringLiteral("09-live-text-device-settings.png"));

    // Help ▸ User manual
    window.findChild<QAction *>(QStringLiteral("actionManual"))->trigger();
    if (auto *manual = window.findChild<ui::ManualWindow *>()) {
        pause(500);
        shoot(manual, out, QStringLiteral("10-user-manual.png"));
        manual->close();
    }
    return 0;
}
