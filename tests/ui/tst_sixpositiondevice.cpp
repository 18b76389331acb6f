// The six-position wizard driven by real hardware's path (offscreen): a virtual unit behind a
// pseudo-terminal speaking MAVLink HIGHRES_IMU at real time, connected on the device panel as a serial
// port, turned by the test. Its rate and noise are measured from the samples; a disconnect during a
// dwell restarts that dwell and loses nothing acquired; the saved result equals the truth within the
// noise bound and links the serial recordings.
#include "acquisition/DeviceProbe.h"
#include "calibration/PoseTile.h"
#include "calibration/SixPositionPositionsPage.h"
#include "calibration/SixPositionResultPage.h"
#include "calibration/SixPositionSetupPage.h"
#include "calibration/SixPositionWizard.h"
#include "calibration/FixtureControl.h"
#include "devices/DevicePanel.h"
#include "lab/LabDatabase.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "SerialBenchUnit.h"
#include "SixPositionTestSupport.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using namespace imulab::ui;

namespace {

constexpr int kWait = 120000; // ms: a bound for a hung run, not a timing requirement

} // namespace

class TestSixPositionDevice : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void aSerialDeviceDrivesTheWizardToTheTruth()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("lab.sqlite"));
        LabDatabase lab;
        QVERIFY(lab.open(dbPath));
        test::SerialBenchUnit unit(dir.filePath(QStringLiteral("ttyIMU")), test::knownUnit(), 11);
        QVERIFY(unit.start());

        DevicePanel panel(&lab);
        DeviceSettings s;
        s.kind = DeviceSettings::Kind::Serial;
        s.port = dir.filePath(QStringLiteral("ttyIMU"));
        s.protocol = QStringLiteral("mavlink");
        s.baud = 921600;
        panel.setSettings(s);
        QVERIFY(panel.connectDevice());

        SixPositionWizard wizard;
        wizard.setDevicePanel(&panel);
        auto *setup = wizard.setupPage();
        // A connected serial unit is what the technician means to calibrate.
        QVERIFY(setup->usesDevice());
        QVERIFY(!wizard.findChild<QWidget *>(QStringLiteral("preset"))->isEnabled());
        // Rate and noise come from the samples.
        QTRY_VERIFY_WITH_TIMEOUT(setup->probe()->rate() > 0 && setup->probe()->accelNoise() > 0, kWait);
        QCOMPARE(setup->probe()->rate(), 100.0);
        const auto truth = test::knownUnit();
        const double sigma = truth.accel.noise.whiteNoise * std::sqrt(truth.sampleRate);
        QVERIFY2(std::abs(setup->probe()->accelNoise() - sigma) < 0.35 * sigma,
                 qPrintable(QString::number(setup->probe()->accelNoise())));
        QVERIFY(wizard.findChild<QLabel *>(QStringLiteral("deviceLabel"))->text().contains(QStringLiteral("100 Hz")));
        wizard.findChild<QPushButton *>(QStringLiteral("sensorDefaults"))->click();
        // The stillness threshold from the measured noise: 4σ.
        const double still = wizard.findChild<QDoubleSpinBox *>(QStringLiteral("stillThreshold"))->value() * 1e-3;
        QVERIFY2(std::abs(still - 4 * setup->probe()->accelNoise()) < 0.1e-3, qPrintable(QString::number(still)));

        wizard.findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(dbPath);
        wizard.findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("HW-7"));
        wizard.findChild<QDoubleSpinBox *>(QStringLiteral("dwellMinutes"))->setValue(2);
        wizard.findChild<QDoubleSpinBox *>(QStringLiteral("timeFactor"))->setValue(40); // 3 s of data
        wizard.findChild<QDoubleSpinBox *>(QStringLiteral("settle"))->setValue(0.5);
        wizard.show();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SixPositionWizard::PositionsPage));
        auto *page = wizard.positionsPage();
        QVERIFY(page->fixture()->isHidden()); // a real unit is turned by hand
        auto *procedure = wizard.run()->procedure();
        auto acquire = [&](int i) {
            unit.imu.moveTo(sim::Pose{sim::kAllFaces[std::size_t(i)]}, 1.0);
            return QTest::qWaitFor([&] { return procedure->acquired(i).has_value(); }, kWait);
        };
        for (int i : {4, 0, 2})
            QVERIFY(acquire(i));

        // The cable is pulled during the dwell of −x: that dwell restarts, the three acquired stay.
        unit.imu.moveTo(sim::Pose{sim::Face::XDown}, 1.0);
        QVERIFY(QTest::qWaitFor([&] { return procedure->phase() == calibration::SixPositionProcedure::Phase::Acquiring; }, kWait));
        unit.muted = true;
        panel.disconnectDevice();
        auto *message = page->findChild<QLabel *>(QStringLiteral("message"));
        QVERIFY(message);
        QTRY_VERIFY_WITH_TIMEOUT(message->text().contains(QStringLiteral("disconnected")), kWait);
        QVERIFY(procedure->phase() != calibration::SixPositionProcedure::Phase::Acquiring);
        QVERIFY(!procedure->acquired(1).has_value());
        QCOMPARE(procedure->doneCount(), 3);
        unit.muted = false;
        QVERIFY(panel.connectDevice());
        QVERIFY(QTest::qWaitFor([&] { return procedure->acquired(1).has_value(); }, kWait));
        for (int i : {3, 5})
            QVERIFY(acquire(i));
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), kWait);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SixPositionWizard::ResultPage));
        const auto id = wizard.resultPage()->savedResultId();
        QVERIFY(id.has_value());

        QString error;
        auto c = store::Connection::open(dbPath, store::OpenOptions{}, &error);
        QVERIFY2(c, qPrintable(error));
        const auto r = store::ResultRepository(c->db(), store::defaultActor()).byId(*id, &error);
        QVERIFY2(r, qPrintable(error));
        // 3 s at 100 Hz per position; the poses are exact (no placement tilt).
        const QString off = test::differenceFromTruth(*r, truth, 300, 0.0);
        QVERIFY2(off.isEmpty(), qPrintable(off));
        QCOMPARE(r->parameters.value(QStringLiteral("source")).toString(), QStringLiteral("device"));
        // One recording before the pull, one after, both serial, complete and durable.
        QCOMPARE(r->inputs.size(), std::size_t(2));
        store::RecordingRepository recordings(c->db(), store::defaultActor());
        int positions = 0;
        for (const auto &in : r->inputs) {
            const auto rec = recordings.byId(in.recordingId);
            QVERIFY(rec);
            QCOMPARE(rec->sourceKind, store::SourceKind::Serial);
            QCOMPARE(rec->source.value(QStringLiteral("protocol")).toString(), QStringLiteral("mavlink"));
            QCOMPARE(rec->sampleRate, 100.0);
            QCOMPARE(rec->status, store::RecordingStatus::Complete);
            for (const auto &seg : recordings.segments(in.recordingId))
                positions += seg.kind == store::SegmentKind::Position;
        }
        QCOMPARE(positions, 6);
    }
};

QTEST_MAIN(TestSixPositionDevice)
#include "tst_sixpositiondevice.moc"
