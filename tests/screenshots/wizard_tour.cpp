// Screenshot tour of the six-position wizard on the virtual IMU: every page and the main states of
// the positions page (hold still, acquiring, disturbed, resumed, complete), then the set-up with a
// bench device (a raw capture), saved as PNGs.
//   screenshot_wizard OUTPUT_DIR
#include "Translations.h"
#include "AppLog.h"
#include "platform/RuntimeDir.h"
#include "calibration/FixtureControl.h"
#include "calibration/SixPositionPositionsPage.h"
#include "acquisition/DeviceProbe.h"
#include "calibration/SixPositionSetupPage.h"
#include "calibration/SixPositionWizard.h"
#include "devices/DevicePanel.h"
#include "io/protocol/Encoders.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include "Shots.h"

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>

using namespace imulab;
using shots::pause;
using shots::shoot;

namespace {
template <typename F> void waitFor(F f, int ms)
{
    if (!QTest::qWaitFor(f, ms))
        std::fprintf(stderr, "screenshot_wizard: a state was not reached; the next picture may show why\n");
}
} // namespace

int main(int argc, char **argv)
{
    platform::ensureRuntimeDir();
    ui::installMessageHandler();
    QApplication app(argc, argv);
    QApplication::setStyle(QStringLiteral("Fusion"));
    ui::installTranslations(); // as the application does: "1 curve", not "1 curve(s)"
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("screenshots");
    QDir().mkpath(out);
    QTemporaryDir data;

    auto *wizard = new ui::SixPositionWizard;
    wizard->setSourceSpeed(10);
    wizard->findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(data.filePath(QStringLiteral("lab.sqlite")));
    wizard->findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("AIS402-0042"));
    wizard->findChild<QDoubleSpinBox *>(QStringLiteral("timeFactor"))->setValue(100);
    wizard->show();
    wizard->restart();
    shoot(wizard, out, QStringLiteral("wizard-01-setup.png"));

    wizard->next();
    auto *page = wizard->positionsPage();
    auto *p = wizard->run()->procedure();
    QTest::qWait(300);
    shoot(wizard, out, QStringLiteral("wizard-02-positions-hold-still.png"));
    waitFor([&] { return p->status().acquiredSeconds > 4; }, 60000);
    shoot(wizard, out, QStringLiteral("wizard-03-positions-acquiring.png"));
    page->fixture()->bump();
    waitFor([&] { return p->phase() == calibration::SixPositionProcedure::Phase::Disturbed; }, 60000);
    QTest::qWait(200);
    shoot(wizard, out, QStringLiteral("wizard-04-positions-disturbed.png"));
    page->findChild<QPushButton *>(QStringLiteral("excludeButton"))->click();
    waitFor([&] { return p->acquired(4).has_value(); }, 60000);
    page->fixture()->turnTo(1);
    waitFor([&] { return p->acquired(1).has_value(); }, 60000);
    page->fixture()->turnTo(2);
    QTest::qWait(150);
    shoot(wizard, out, QStringLiteral("wizard-05-positions-turning.png"));
    waitFor([&] { return p->acquired(2).has_value(); }, 60000);
    page->fixture()->turnTo(4); // already done
    waitFor([&] {
        return p->status().reason == calibration::WaitReason::AlreadyDone && p->status().faceUp
            && p->status().faceUp->index() == 4 && p->status().still;
    }, 60000);
    QTest::qWait(200);
    shoot(wizard, out, QStringLiteral("wizard-06-positions-already-done.png"));
    // Quit and reopen: the three positions come back from the store.
    wizard->reject();
    delete wizard;
    wizard = new ui::SixPositionWizard;
    wizard->setSourceSpeed(10);
    wizard->findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(data.filePath(QStringLiteral("lab.sqlite")));
    wizard->findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("AIS402-0042"));
    wizard->findChild<QDoubleSpinBox *>(QStringLiteral("timeFactor"))->setValue(100);
    wizard->show();
    wizard->restart();
    wizard->next();
    page = wizard->positionsPage();
    p = wizard->run()->procedure();
    QTest::qWait(300);
    shoot(wizard, out, QStringLiteral("wizard-07-positions-resumed.png"));
    for (int i : {0, 3, 5}) {
        page->fixture()->turnTo(i);
        waitFor([&] { return p->acquired(i).has_value(); }, 60000);
    }
    QTest::qWait(200);
    shoot(wizard, out, QStringLiteral("wizard-08-positions-complete.png"));
    wizard->next();
    shoot(wizard, out, QStringLiteral("wizard-09-result.png"));
    delete wizard;

    // The set-up with a bench device instead: a raw MAVLink capture played through its decoder.
    const QString capture = data.filePath(QStringLiteral("unit.bin"));
    {
        sim::VirtualImu imu(*sim::preset(sim::defaultPresetName()), sim::Environment::torino(), 3);
        const SampleBlock b = imu.generate(std::size_t(120 * imu.sampleRate()));
        auto enc = io::protocol::makeEncoder(io::protocol::Protocol::MavLink);
        std::string bytes;
        for (std::size_t i = 0; i < b.size(); ++i)
            enc->encode(b, i, bytes);
        QFile f(capture);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes.data(), qint64(bytes.size())) != qint64(bytes.size()))
            std::fprintf(stderr, "screenshot_wizard: cannot write %s\n", qPrintable(capture));
    }
    ui::DevicePanel panel(nullptr);
    ui::DeviceSettings settings;
    settings.kind = ui::DeviceSettings::Kind::Capture;
    settings.capturePath = capture;
    settings.captureProtocol = QStringLiteral("mavlink");
    panel.setSettings(settings);
    panel.connectDevice();
    wizard = new ui::SixPositionWizard;
    wizard->setDevicePanel(&panel);
    wizard->findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(data.filePath(QStringLiteral("lab.sqlite")));
    wizard->findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("AIS402-0043"));
    wizard->show();
    wizard->restart();
    waitFor([&] { return wizard->setupPage()->probe()->accelNoise() > 0; }, 60000);
    wizard->findChild<QPushButton *>(QStringLiteral("sensorDefaults"))->click();
    shoot(wizard, out, QStringLiteral("wizard-10-setup-bench-device.png"));
    delete wizard;
    return 0;
}
