// The Live tab: the device panel's settings round trip, connecting the virtual IMU (a source on its
// own thread filling the LiveBuffer), replaying a stored recording, and recording from the virtual IMU
// into the lab database with the status bar telling what happens.
#include "MainWindow.h"
#include "NoticeBar.h"
#include "devices/BenchPage.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "acquisition/Recorder.h"
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "live/LiveBuffer.h"
#include "io/protocol/Encoders.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using State = io::ImuSource::State;

namespace {
/// `samples` of the paper's unit at 100 Hz as a MAVLink device sent them: what `record --raw` keeps.
bool writeMavlinkCapture(const QString &path, std::size_t samples, std::uint64_t seed)
{
    sim::VirtualImu imu(*sim::preset(QStringLiteral("paper")), sim::Environment::torino(), seed);
    const SampleBlock b = imu.generate(samples);
    auto encoder = io::protocol::makeEncoder(io::protocol::Protocol::MavLink, false);
    std::string bytes = encoder->preamble();
    for (std::size_t i = 0; i < b.size(); ++i)
        encoder->encode(b, i, bytes);
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes.data(), qint64(bytes.size())) == qint64(bytes.size());
}
} // namespace

class TestDevicePanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init() { QSettings().clear(); }

    void settingsSurviveARestart()
    {
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Serial;
        s.preset = QStringLiteral("consumer");
        s.damaged = true;
        s.port = QStringLiteral("/dev/pts/42");
        s.protocol = QStringLiteral("xsens");
        s.baud = 921600;
        s.speed = 4;
        s.capturePath = QStringLiteral("/data/session.bin");
        s.captureProtocol = QStringLiteral("vectornav");
        s.textColumns = QStringLiteral("t,ax,ay,az,gx,gy,gz");
        s.textAccUnit = QStringLiteral("m/s2");
        s.textGyroUnit = QStringLiteral("rad/s");
        s.textTimeUnit = QStringLiteral("ms");
        s.textPrefix = QStringLiteral("Uni");
        s.mavSystemId = 7;
        s.mavComponentId = 200;
        {
            ui::DevicePanel panel(nullptr);
            panel.setSettings(s);
            QCOMPARE(panel.settings().port, s.port);
        } // saved when the panel goes
        ui::DevicePanel again(nullptr);
        const auto r = again.settings();
        QCOMPARE(r.kind, s.kind);
        QCOMPARE(r.preset, s.preset);
        QCOMPARE(r.damaged, true);
        QCOMPARE(r.port, s.port);
        QCOMPARE(r.protocol, s.protocol);
        QCOMPARE(r.baud, 921600);
        QCOMPARE(r.speed, 4.0);
        QCOMPARE(r.capturePath, s.capturePath);
        QVERIFY(r == s); // the protocol settings too
        QSettings q;
        QVERIFY(ui::DeviceSettings::load(q) == r);
    }

    void theVirtualImuRunsOnItsOwnThreadAndFillsTheLiveBuffer()
    {
        ui::DevicePanel panel(nullptr);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Virtual;
        panel.setSettings(s);
        QSignalSpy states(&panel, &ui::DevicePanel::stateChanged);
        QSignalSpy counters(&panel, &ui::DevicePanel::countersChanged);
        QVERIFY(panel.connectDevice());
        QVERIFY(panel.isConnected());
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), State::Running, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(counters.count() >= 1, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.buffer()->size() >= 100, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.counters().rateHz > 50 && panel.counters().rateHz < 200, 10000); // about 100 Hz, also on a loaded machine
        panel.disconnectDevice();
        QVERIFY(!panel.isConnected());
        QCOMPARE(panel.state(), State::Stopped);
        QCOMPARE(panel.stateText(), QStringLiteral("Not connected"));
        // and again: a second connection works from a clean buffer
        QVERIFY(panel.connectDevice());
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), State::Running, 5000);
        panel.disconnectDevice();
    }

    void anUnusableSerialSettingIsOneProblemNotADialog()
    {
        ui::DevicePanel panel(nullptr);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Serial;
        s.port.clear();
        panel.setSettings(s);
        QSignalSpy problems(&panel, &ui::DevicePanel::problem);
        QVERIFY(!panel.connectDevice());
        QCOMPARE(problems.count(), 1);
        QVERIFY(!panel.isConnected());
    }

    void recordingFromTheVirtualImuStoresACompleteRecording()
    {
        QTemporaryDir dir;
        ui::MainWindow w;
        QVERIFY(w.openDatabase(dir.filePath(QStringLiteral("lab.sqlite"))));
        auto *device = w.benchPage()->devicePanel();
        auto *record = w.benchPage()->recordPanel();
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Virtual;
        device->setSettings(s);
        // not connected: refused with one notice
        QVERIFY(!record->startRecording());
        QCOMPARE(w.notices()->key(), QStringLiteral("device"));
        QVERIFY(device->connectDevice());
        QTRY_COMPARE_WITH_TIMEOUT(device->state(), State::Running, 5000);
        record->setUnitSerial(QStringLiteral("AIS-TEST-7"));
        record->setSession(0, store::StepKind::StaticAllan);
        QSignalSpy stopped(record->recorder(), &acquisition::Recorder::stopped);
        QVERIFY(record->startRecording());
        QVERIFY(record->recorder()->isRecording());
        QVERIFY(w.acquisitionStatus()->text().contains(QStringLiteral("REC")));
        QTest::qWait(2200);
        QTRY_VERIFY_WITH_TIMEOUT(record->recorder()->samplesCommitted() > 0, 3000);
        QVERIFY(record->elapsedText().startsWith(QStringLiteral("00:00:0")));
        QVERIFY(record->sizeText().contains(QStringLiteral("samples")));
        record->stopRecording();
        QVERIFY(stopped.wait(10000));
        QVERIFY2(stopped.first().at(0).toBool(), qPrintable(stopped.first().at(1).toString()));
        const qint64 id = stopped.first().at(2).toLongLong();
        QVERIFY(!w.acquisitionStatus()->text().contains(QStringLiteral("REC")));
        device->disconnectDevice();

        const auto r = store::RecordingRepository(*w.database()->connection(), {}).byId(id);
        QVERIFY(r);
        QCOMPARE(r->status, store::RecordingStatus::Complete);
        QCOMPARE(r->sourceKind, store::SourceKind::Virtual);
        QCOMPARE(r->sampleRate, 100.0);
        // about 2.2 s at 100 Hz went in (more when a loaded machine stretches the wait)
        QVERIFY2(r->sampleCount >= 150 && r->sampleCount <= 2000, qPrintable(QString::number(r->sampleCount)));
        const auto unit = store::UnitRepository(*w.database()->connection(), {}).bySerial(QStringLiteral("AIS-TEST-7"));
        QVERIFY(unit);
        QCOMPARE(r->unitId, unit->id);
        QVERIFY(r->sessionId && r->stepId);
        const auto session = store::SessionRepository(*w.database()->connection(), {}).byId(*r->sessionId);
        QVERIFY(session);
        for (const auto &st : session->steps)
            if (st.id == *r->stepId)
                QCOMPARE(st.kind, store::StepKind::StaticAllan);
    }

    void aStoredRecordingReplaysAsADevice()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        procedure::DemoContents small;
        small.dwellSeconds = 2;
        small.transitionSeconds = 1;
        small.staticSeconds = 3;
        QString error;
        QVERIFY2(procedure::buildDemo(path, small, {}, &error), qPrintable(error));
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        const auto recs = store::RecordingRepository(*db.connection(), {}).list({});
        const auto stat = std::find_if(recs.begin(), recs.end(), [](const auto &r) { return r.sampleCount == 300; });
        QVERIFY(stat != recs.end());
        ui::DevicePanel panel(&db);
        ui::RecordPanel record(&db, &panel);
        ui::AcquisitionStatus status(&panel, &record);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Replay;
        s.recordingId = stat->id;
        s.speed = 10;
        panel.setSettings(s);
        QCOMPARE(panel.settings().recordingId, stat->id);
        std::size_t seen = 0;
        QVERIFY(panel.connectDevice());
        QTRY_VERIFY_WITH_TIMEOUT((seen = std::max(seen, panel.buffer()->size())) == 300 || !panel.isConnected(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isConnected(), 10000); // finished by itself
        QCOMPARE(panel.buffer()->size(), std::size_t(300));
        QCOMPARE(panel.counters().samples, quint64(300));
        // Disconnected: no rate is claimed; the counts stay, greyed, as the last connection's.
        auto *rate = status.findChild<QLabel *>(QStringLiteral("statusRate"));
        auto *frames = status.findChild<QLabel *>(QStringLiteral("statusFrames"));
        QCOMPARE(rate->text(), QStringLiteral("— Hz"));
        QVERIFY(!frames->isEnabled());
        QVERIFY(status.text().contains(QStringLiteral("Not connected")));
    }

    void aRawCaptureReplaysThroughItsDecoder()
    {
        // 250 samples as a MAVLink device sent them: what `record --raw` keeps next to a recording.
        QTemporaryDir dir;
        const QString capture = dir.filePath(QStringLiteral("session.bin"));
        QVERIFY(writeMavlinkCapture(capture, 250, 3));

        ui::DevicePanel panel(nullptr);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Capture;
        s.capturePath = capture;
        s.captureProtocol = QStringLiteral("mavlink");
        s.speed = 20;
        panel.setSettings(s);
        // The capture is paced like a stored replay: its speed is on screen, fixed while connected.
        auto *speed = panel.findChild<QDoubleSpinBox *>(QStringLiteral("replaySpeed"));
        QVERIFY(speed && speed->isVisibleTo(&panel));
        QCOMPARE(speed->value(), 20.0);
        QVERIFY(panel.connectDevice());
        QVERIFY(!speed->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(panel.buffer()->size() == 250 || !panel.isConnected(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.buffer()->size() == 250, 10000);
        QCOMPARE(panel.counters().checksumErrors, std::uint64_t(0));

        s.capturePath = dir.filePath(QStringLiteral("missing.bin"));
        panel.disconnectDevice();
        panel.setSettings(s);
        QVERIFY(!panel.connectDevice()); // one clear problem, no dialog
        s.kind = ui::DeviceSettings::Kind::Serial;
        panel.setSettings(s);
        QVERIFY(!speed->isVisibleTo(&panel)); // a live port runs at its own pace
    }

    void aTextUnitInSiUnitsIsReadInSiUnits()
    {
        // A text device printing m/s² and rad/s: with its units set, 9.81 is 9.81 m/s², not 9.81 g.
        QTemporaryDir dir;
        const QString capture = dir.filePath(QStringLiteral("text.log"));
        QFile f(capture);
        QVERIFY(f.open(QIODevice::WriteOnly));
        for (int i = 0; i < 200; ++i)
            f.write(QStringLiteral("%1,0.01,0.02,9.81,0.001,0.002,0.003\n").arg(i * 10).toLatin1());
        f.close();
        ui::DevicePanel panel(nullptr);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Capture;
        s.capturePath = capture;
        s.captureProtocol = QStringLiteral("text");
        s.textColumns = QStringLiteral("t,ax,ay,az,gx,gy,gz");
        s.textTimeUnit = QStringLiteral("ms");
        s.textAccUnit = QStringLiteral("m/s2");
        s.textGyroUnit = QStringLiteral("rad/s");
        s.speed = 20;
        panel.setSettings(s);
        QVERIFY(panel.findChild<QWidget *>(QStringLiteral("protocolOptions"))->isVisibleTo(&panel));
        QCOMPARE(panel.settings().textAccUnit, QStringLiteral("m/s2"));
        std::vector<double> az, gz;
        connect(&panel, &ui::DevicePanel::sourceStarted, this, [&](io::ImuSource *src, const QJsonObject &d) {
            QCOMPARE(d.value(QStringLiteral("decoder")).toObject().value(QStringLiteral("acc_unit")).toString(), QStringLiteral("m/s2"));
            connect(src, &io::ImuSource::samplesReady, this, [&](const SampleBlock &b) {
                az.insert(az.end(), b.acc[2].begin(), b.acc[2].end());
                gz.insert(gz.end(), b.gyro[2].begin(), b.gyro[2].end());
            });
        });
        QVERIFY(panel.connectDevice());
        QTRY_COMPARE_WITH_TIMEOUT(az.size(), std::size_t(200), 10000);
        QVERIFY2(std::abs(az.front() - 9.81) < 1e-9, qPrintable(QString::number(az.front())));
        QVERIFY2(std::abs(gz.front() - 0.003) < 1e-12, qPrintable(QString::number(gz.front())));
        panel.disconnectDevice();
        // A column it does not know is one clear problem, before anything is opened.
        s.textColumns = QStringLiteral("t,ax,ay,az,wobble");
        panel.setSettings(s);
        QSignalSpy problems(&panel, &ui::DevicePanel::problem);
        QVERIFY(!panel.connectDevice());
        QCOMPARE(problems.count(), 1);
        QVERIFY(problems.first().at(0).toString().contains(QStringLiteral("wobble")));
    }

    void aRawCaptureCanBeRecordedAtItsOwnRate()
    {
        // 20 s of a 100 Hz MAVLink capture replayed at 10 × real time: the rate is the capture's (from
        // its sample times), so it can be recorded, as an import, closed when the file ends.
        QTemporaryDir dir;
        const QString capture = dir.filePath(QStringLiteral("night.bin"));
        QVERIFY(writeMavlinkCapture(capture, 2000, 4));

        ui::LabDatabase db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("lab.sqlite"))));
        ui::DevicePanel panel(&db);
        ui::RecordPanel record(&db, &panel);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Capture;
        s.capturePath = capture;
        s.captureProtocol = QStringLiteral("mavlink");
        s.speed = 10;
        panel.setSettings(s);
        QVERIFY(panel.connectDevice());
        QTRY_VERIFY_WITH_TIMEOUT(panel.counters().rateHz > 0, 10000);
        QVERIFY2(std::abs(panel.counters().rateHz - 100) < 0.5, qPrintable(QString::number(panel.counters().rateHz)));
        record.setUnitSerial(QStringLiteral("CAP-1"));
        QSignalSpy stopped(record.recorder(), &acquisition::Recorder::stopped);
        QVERIFY(record.startRecording());
        QVERIFY(stopped.wait(30000)); // by itself, at the end of the file
        QVERIFY2(stopped.first().at(0).toBool(), qPrintable(stopped.first().at(1).toString()));
        const auto r = store::RecordingRepository(*db.connection(), {}).byId(stopped.first().at(2).toLongLong());
        QVERIFY(r);
        QCOMPARE(r->status, store::RecordingStatus::Complete);
        QCOMPARE(r->sourceKind, store::SourceKind::Import);
        QCOMPARE(r->sampleRate, 100.0);
        QVERIFY2(r->sampleCount > 1000 && r->sampleCount <= 2000, qPrintable(QString::number(r->sampleCount)));
        QCOMPARE(r->source.value(QStringLiteral("kind")).toString(), QStringLiteral("capture"));
    }
};

QTEST_MAIN(TestDevicePanel)
#include "tst_devicepanel.moc"
