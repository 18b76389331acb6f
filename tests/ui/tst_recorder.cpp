// Recording from the bench application (offscreen), through the device panel and the record panel:
// twelve hours of samples unattended with nothing lost and memory bounded, and a pulled serial cable
// stored as a gap segment of the recording, with the link counters in its row.
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "acquisition/Recorder.h"
#include "lab/LabDatabase.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"
#include "SerialBenchUnit.h"

#include <QApplication>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::ui;
using State = io::ImuSource::State;

namespace {

constexpr int kWait = 120000; // ms: a bound for a hung run, not a timing requirement

/// Resident memory of this process, bytes (Linux).
qint64 residentBytes()
{
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').first().toLongLong() * 1024;
    return -1;
}

/// Stores `seconds` of the paper's unit at 100 Hz as a recording of unit `serial`; its id.
qint64 storeSimulated(LabDatabase &db, const QString &serial, double seconds)
{
    QString error;
    const auto unit = store::UnitRepository(*db.connection(), {}).findOrAdd(serial, &error);
    if (!unit)
        return 0;
    const auto model = *sim::preset(QStringLiteral("paper"));
    store::Recording r;
    r.unitId = unit->id;
    r.sourceKind = store::SourceKind::Virtual;
    r.sampleRate = model.sampleRate;
    r.hasTemperature = model.temperature.enabled;
    r.source = {{QStringLiteral("preset"), model.name}};
    if (!store::RecordingRepository(*db.connection(), {}).create(r, &error))
        return 0;
    store::WriterOptions wo;
    wo.durable = false;
    store::RecordingWriter writer(db.path(), r.id, wo);
    if (!writer.start(&error))
        return 0;
    sim::VirtualImu imu(model, sim::Environment::torino(), 5);
    const auto total = std::size_t(std::llround(seconds * model.sampleRate));
    for (std::size_t done = 0; done < total;) {
        const std::size_t n = std::min<std::size_t>(100000, total - done);
        if (!writer.append(imu.generate(n)))
            return 0;
        done += n;
    }
    return writer.finish(&error) ? r.id : 0;
}

} // namespace

class TestRecorder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void twelveHoursRunUnattendedWithNothingLost()
    {
        // Twelve hours at 100 Hz, replayed at 1000 × real time (43 s) into a new recording: every
        // sample from the first recorded to the source's last arrives, the recording closes itself
        // when the source ends, and memory stays far below what twelve hours of samples take.
        QTemporaryDir dir;
        LabDatabase db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("lab.sqlite"))));
        constexpr double kHours = 12;
        const qint64 sourceId = storeSimulated(db, QStringLiteral("SRC-12H"), kHours * 3600);
        QVERIFY(sourceId > 0);
        const qint64 total = qint64(kHours * 3600 * 100);
        const qint64 wholeBytes = total * 8 * qint64(sizeof(double)); // t, 6 channels, temperature

        DevicePanel panel(&db);
        RecordPanel record(&db, &panel);
        DeviceSettings s;
        s.kind = DeviceSettings::Kind::Replay;
        s.recordingId = sourceId;
        s.speed = 1000;
        panel.setSettings(s);
        const qint64 baseline = residentBytes();
        QVERIFY(panel.connectDevice());
        record.setUnitSerial(QStringLiteral("AIS-12H"));
        record.setSession(0, store::StepKind::StaticAllan);
        QSignalSpy stopped(record.recorder(), &acquisition::Recorder::stopped);
        QVERIFY(record.startRecording());
        qint64 peak = baseline;
        QElapsedTimer clock;
        clock.start();
        while (stopped.isEmpty() && clock.elapsed() < 10 * kWait) {
            QTest::qWait(250);
            peak = std::max(peak, residentBytes());
        }
        QCOMPARE(stopped.count(), 1); // by itself, at the end of the source
        QVERIFY2(stopped.first().at(0).toBool(), qPrintable(stopped.first().at(1).toString()));
        QVERIFY(!panel.isConnected());
        const qint64 grown = peak - baseline;
        qInfo("12 h at 1000x: %.1f s wall, resident memory grew %.1f MB (12 h of samples: %.1f MB)",
              clock.elapsed() / 1000.0, grown / 1e6, wholeBytes / 1e6);
        QVERIFY2(grown < wholeBytes / 3, qPrintable(QString::number(grown / 1e6) + QStringLiteral(" MB")));

        const qint64 id = stopped.first().at(2).toLongLong();
        store::RecordingRepository recordings(*db.connection(), {});
        const auto r = recordings.byId(id);
        QVERIFY(r);
        QCOMPARE(r->status, store::RecordingStatus::Complete);
        QCOMPARE(r->counters.missingSamples, quint64(0));
        QCOMPARE(r->counters.gaps, quint64(0));
        // Contiguous from the first recorded sample to the source's last one.
        double first = -1, last = -1, worstStep = 0;
        qint64 seen = 0;
        QString error;
        QVERIFY2(store::RecordingReader(*db.connection()).forEachChunk(
                     id,
                     [&](const SampleBlock &b) {
                         for (std::size_t i = 0; i < b.size(); ++i) {
                             if (first < 0)
                                 first = b.t[i];
                             else
                                 worstStep = std::max(worstStep, std::abs(b.t[i] - last - 0.01));
                             last = b.t[i];
                         }
                         seen += qint64(b.size());
                         return true;
                     },
                     &error),
                 qPrintable(error));
        QCOMPARE(seen, r->sampleCount);
        QVERIFY2(worstStep < 1e-6, qPrintable(QString::number(worstStep)));
        QVERIFY2(std::abs(last - (total - 1) * 0.01) < 1e-6, qPrintable(QString::number(last, 'f', 6)));
        QCOMPARE(r->sampleCount, total - qint64(std::llround(first * 100)));
        QVERIFY2(r->sampleCount > total * 9 / 10, qPrintable(QString::number(r->sampleCount)));
        QVERIFY(r->tFirst && r->tLast && *r->tLast - *r->tFirst > 0.9 * kHours * 3600);
    }

    void aPulledCableIsAGapOfTheRecording()
    {
        QTemporaryDir dir;
        LabDatabase db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("lab.sqlite"))));
        test::SerialBenchUnit unit(dir.filePath(QStringLiteral("ttyIMU")), *sim::preset(QStringLiteral("paper")), 3);
        QVERIFY(unit.start());
        DevicePanel panel(&db);
        RecordPanel record(&db, &panel);
        DeviceSettings s;
        s.kind = DeviceSettings::Kind::Serial;
        s.port = dir.filePath(QStringLiteral("ttyIMU"));
        s.protocol = QStringLiteral("mavlink");
        s.baud = 921600;
        panel.setSettings(s);
        QVERIFY(panel.connectDevice());
        QTRY_VERIFY_WITH_TIMEOUT(panel.state() == State::Running && panel.counters().rateHz > 0, kWait);
        record.setUnitSerial(QStringLiteral("HW-GAP"));
        record.setSession(0, store::StepKind::StaticAllan);
        QSignalSpy stopped(record.recorder(), &acquisition::Recorder::stopped);
        QVERIFY(record.startRecording());

        QTRY_VERIFY_WITH_TIMEOUT(record.recorder()->samplesCommitted() >= 200, kWait);
        unit.pullCable();
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), State::Reconnecting, kWait);
        QTest::qWait(1500); // the unit goes on sampling, unheard
        QVERIFY(unit.plugBack());
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), State::Running, kWait);
        QVERIFY(record.recorder()->isRecording()); // the recording waited through the reconnection
        const qint64 atReconnect = record.recorder()->samplesCommitted();
        QTRY_VERIFY_WITH_TIMEOUT(record.recorder()->samplesCommitted() >= atReconnect + 200, kWait);
        record.stopRecording();
        QVERIFY(stopped.wait(kWait));
        QVERIFY2(stopped.first().at(0).toBool(), qPrintable(stopped.first().at(1).toString()));
        panel.disconnectDevice();

        const qint64 id = stopped.first().at(2).toLongLong();
        store::RecordingRepository recordings(*db.connection(), {});
        const auto r = recordings.byId(id);
        QVERIFY(r);
        QCOMPARE(r->status, store::RecordingStatus::Complete);
        QCOMPARE(r->sourceKind, store::SourceKind::Serial);
        QCOMPARE(r->sampleRate, 100.0); // the configured rate, not the measured 99.9x Hz
        QCOMPARE(r->counters.gaps, quint64(1));
        QCOMPARE(r->counters.reconnections, quint64(1));
        // What the unit sampled while unheard is missing, at least; nothing else is.
        QVERIFY2(qint64(r->counters.missingSamples) >= unit.unsent,
                 qPrintable(QStringLiteral("%1 < %2").arg(r->counters.missingSamples).arg(unit.unsent)));
        QString error;
        const auto stored = store::RecordingReader(*db.connection()).readAll(id, &error);
        QVERIFY2(stored, qPrintable(error));
        QCOMPARE(qint64(stored->size()), r->sampleCount);
        const auto span = qint64(stored->counter.back() - stored->counter.front()) + 1;
        QCOMPARE(r->sampleCount + qint64(r->counters.missingSamples), span);
        // The gap is a segment of the recording, spanning the silence, labelled with what it cost.
        const auto segments = recordings.segments(id);
        QCOMPARE(segments.size(), std::size_t(1));
        QCOMPARE(segments[0].kind, store::SegmentKind::Gap);
        QCOMPARE(segments[0].label, QString::number(r->counters.missingSamples));
        QVERIFY(segments[0].tEnd - segments[0].tStart > 1.0);
    }
};

QTEST_MAIN(TestRecorder)
#include "tst_recorder.moc"
