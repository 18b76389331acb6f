// A serial source recorded into the lab database, end to end over a real pseudo-terminal opened in
// this process: the virtual IMU encoded in each protocol → PtyDevice → SerialSource (its thread) →
// RecordingSink → RecordingWriter (its thread) → SQLite, read back with RecordingReader. Counts are
// exact, a hang-up is stored as a gap (duration, missing samples) with nothing else lost, and 60 s of
// 2 kHz data go in without a lost sample (unpaced writer: a test of counts, not of time).
#include "core/io/AcquisitionTestSupport.h"
#include "core/io/PtyDevice.h"

#include "io/MemorySink.h"
#include "acquisition/RecordingSink.h"
#include "io/SerialSource.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"

#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <thread>

using namespace imulab;
using namespace imulab::io;
using namespace imulab::io::protocol;
using namespace imulab::test;

namespace {
/// A lab database with one unit and one empty recording of it at `rate`.
struct Lab
{
    QString path;
    std::unique_ptr<store::Connection> connection;
    qint64 recordingId = 0;

    Lab(const QTemporaryDir &dir, double rate)
        : path(dir.filePath(QStringLiteral("lab.sqlite")))
    {
        QString e;
        connection = store::Connection::open(path, {}, &e);
        if (!connection)
            return;
        const auto unit = store::UnitRepository(connection->db(), QStringLiteral("test")).findOrAdd(QStringLiteral("PTY-1"), &e);
        store::Recording r;
        r.unitId = unit ? unit->id : 0;
        r.sourceKind = store::SourceKind::Serial;
        r.sampleRate = rate;
        r.hasTemperature = true;
        if (unit && repository().create(r, &e))
            recordingId = r.id;
    }
    [[nodiscard]] store::RecordingRepository repository() const { return {connection->db(), QStringLiteral("test")}; }
    [[nodiscard]] store::Recording row() const { return repository().byId(recordingId).value_or(store::Recording{}); }
    [[nodiscard]] SampleBlock samples() const
    {
        QString e;
        return store::RecordingReader(connection->db()).readAll(recordingId, &e).value_or(SampleBlock{});
    }
};

/// Same samples, channel by channel, bit for bit (NaN temperatures compare equal).
bool identical(const SampleBlock &a, const SampleBlock &b)
{
    auto same = [](const std::vector<double> &x, const std::vector<double> &y) {
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))))
                return false;
        return true;
    };
    bool ok = a.size() == b.size() && a.counter == b.counter && same(a.t, b.t) && same(a.temp, b.temp);
    for (int k = 0; k < 3; ++k)
        ok = ok && same(a.acc[k], b.acc[k]) && same(a.gyro[k], b.gyro[k]);
    return ok;
}

SerialSettings settingsFor(const PtyDevice &pty)
{
    SerialSettings s;
    s.portPath = pty.linkPath();
    s.baudRate = 921600;
    s.reconnectIntervalMs = 50;
    return s;
}
} // namespace

class TestRecordingSink : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { qRegisterMetaType<ImuSource::State>(); }

    void everyProtocolIsStoredCompleteOverAPty_data() { addRows(); }
    void everyProtocolIsStoredCompleteOverAPty()
    {
        QFETCH(Protocol, protocol);
        QTemporaryDir dir;
        Lab lab(dir, 1000);
        QVERIFY(lab.recordingId > 0);
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSource source(settingsFor(pty), makeDecoder(protocol));
        acquisition::RecordingSink sink(lab.path, lab.recordingId);
        QString e;
        QVERIFY2(sink.start(&e), qPrintable(e));
        MemorySink seen; // what the source delivered, to compare with what was stored
        connectSink(&source, &sink, this);
        connectSink(&source, &seen, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));

        Device dev(protocol, 1000);
        const std::size_t n = 3000;
        const std::string bytes = makeEncoder(protocol)->preamble() + dev.next(n);
        std::thread writer([&] { pty.write(bytes); });
        const bool all = waitFor([&] { return sink.samplesReceived() >= qint64(n); });
        writer.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY(all);
        QVERIFY2(sink.close(&e), qPrintable(e));

        const store::Recording r = lab.row();
        QCOMPARE(r.status, store::RecordingStatus::Complete);
        QCOMPARE(r.sampleCount, qint64(n));
        QCOMPARE(r.counters.frames, quint64(sink.lastCounters().frames));
        QVERIFY(r.counters.frames >= qint64(n));
        QCOMPARE(r.counters.checksumErrors, quint64(0));
        QCOMPARE(r.counters.missingSamples, quint64(0));
        QCOMPARE(r.counters.gaps, quint64(0));
        QCOMPARE(r.counters.reconnections, quint64(0));
        QVERIFY(lab.repository().segments(lab.recordingId).empty());
        const SampleBlock stored = lab.samples();
        QCOMPARE(stored.size(), n);
        QVERIFY(contiguous(stored, 0, n));
        QVERIFY(identical(stored, seen.samples()));
        QVERIFY2(store::RecordingReader(lab.connection->db()).verify(lab.recordingId, &e), qPrintable(e));
    }

    void aHangUpIsStoredAsAGapAndNothingElseIsLost_data() { addRows(); }
    void aHangUpIsStoredAsAGapAndNothingElseIsLost()
    {
        QFETCH(Protocol, protocol);
        QTemporaryDir dir;
        Lab lab(dir, 1000);
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSource source(settingsFor(pty), makeDecoder(protocol));
        acquisition::RecordingSink sink(lab.path, lab.recordingId);
        QString e;
        QVERIFY2(sink.start(&e), qPrintable(e));
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));

        Device dev(protocol, 1000);
        const std::size_t before = 1500, lost = 300, after = 1200; // 300 > 256: MAVLink's 8-bit seq wraps
        const std::string first = makeEncoder(protocol)->preamble() + dev.next(before);
        std::thread w1([&] { pty.write(first); });
        QVERIFY(waitFor([&] { return sink.samplesReceived() >= qint64(before); }));
        w1.join();
        pty.hangUp();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Reconnecting; }));
        dev.next(lost); // the device kept sampling while nobody listened
        QVERIFY(pty.plugIn());
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        const std::string second = makeEncoder(protocol)->preamble() + dev.next(after);
        std::thread w2([&] { pty.write(second); });
        QVERIFY(waitFor([&] { return sink.samplesReceived() >= qint64(before + after); }));
        w2.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY2(sink.close(&e), qPrintable(e));

        const store::Recording r = lab.row();
        QCOMPARE(r.status, store::RecordingStatus::Complete);
        QCOMPARE(r.sampleCount, qint64(before + after));
        QCOMPARE(r.counters.missingSamples, quint64(lost));
        QCOMPARE(r.counters.gaps, quint64(1));
        QCOMPARE(r.counters.reconnections, quint64(1));
        QCOMPARE(r.counters.checksumErrors, quint64(0));

        const SampleBlock stored = lab.samples();
        QCOMPARE(stored.size(), before + after);
        QVERIFY(contiguous(stored, 0, before));
        QVERIFY(contiguous(stored, before, before + after));
        QCOMPARE(stored.counter[before], stored.counter[before - 1] + lost + 1);

        // The gap itself: a segment spanning the time the link was down, labelled with what it cost.
        QCOMPARE(sink.gaps().size(), std::size_t(1));
        const GapEvent &g = sink.gaps().front();
        const auto segments = lab.repository().segments(lab.recordingId);
        QCOMPARE(segments.size(), std::size_t(1));
        QCOMPARE(segments[0].kind, store::SegmentKind::Gap);
        QCOMPARE(segments[0].label, QString::number(lost));
        QCOMPARE(segments[0].tStart, g.start);
        QCOMPARE(segments[0].tEnd, g.end);
        QVERIFY(segments[0].tEnd > segments[0].tStart);
        QVERIFY(segments[0].tStart >= stored.t[before - 1]);
        QCOMPARE(segments[0].tEnd, stored.t[before]);
    }

    void twoKilohertzForSixtySecondsIntoTheStoreLosesNoSample()
    {
        QTemporaryDir dir;
        Lab lab(dir, 2000);
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSettings s = settingsFor(pty);
        s.baudRate = 2000000;
        SerialSource source(s, makeDecoder(Protocol::MavLink));
        acquisition::RecordingSink sink(lab.path, lab.recordingId); // durable, as `record` writes
        QString e;
        QVERIFY2(sink.start(&e), qPrintable(e));
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        // 60 s of device time at 2 kHz, written as fast as the pty takes it (faster than real time).
        const std::size_t n = 2000 * 60;
        Device dev(Protocol::MavLink, 2000);
        std::thread writer([&] {
            for (std::size_t sent = 0; sent < n; sent += 100) // 50 ms of device time per write
                pty.write(dev.next(100));
        });
        const bool all = waitFor([&] { return sink.samplesReceived() >= qint64(n); }, 300000);
        writer.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY(all);
        QVERIFY2(sink.close(&e), qPrintable(e));

        const store::Recording r = lab.row();
        QCOMPARE(r.status, store::RecordingStatus::Complete);
        QCOMPARE(r.sampleCount, qint64(n));
        QCOMPARE(r.counters.missingSamples, quint64(0));
        QCOMPARE(r.counters.checksumErrors, quint64(0));
        QVERIFY(r.chunkCount >= 60); // about one chunk per second of data, not one per batch
        const SampleBlock stored = lab.samples();
        QCOMPARE(stored.size(), n);
        QVERIFY(contiguous(stored, 0, n));
        QCOMPARE(stored.counter.front(), std::uint64_t(0));
        QCOMPARE(stored.counter.back(), std::uint64_t(n - 1));
    }

    void anUnknownRateIsMeasuredAndNoHeldSampleIsLost()
    {
        QTemporaryDir dir;
        Lab lab(dir, 1); // provisional
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSource source(settingsFor(pty), makeDecoder(Protocol::Xsens));
        acquisition::RecordingSink sink(lab.path, lab.recordingId, {}, acquisition::RecordingSink::Rate::Measured);
        QString e;
        QVERIFY2(sink.start(&e), qPrintable(e));
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        // Paced writes, so the source's one-second rate window closes while samples are held.
        Device dev(Protocol::Xsens, 500);
        std::size_t sent = 0;
        std::thread writer([&] {
            for (; sent < 1500; sent += 50) {
                pty.write(dev.next(50));
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
        });
        QVERIFY(waitFor([&] { return sink.lastCounters().rateHz > 0; }));
        writer.join();
        QVERIFY(waitFor([&] { return sink.samplesReceived() >= 1500; }));
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY2(sink.close(&e), qPrintable(e));
        const store::Recording r = lab.row();
        // Stored before the first chunk, so readers see the device's rate (whole hertz), not 1 Hz.
        QVERIFY(r.sampleRate > 1);
        QCOMPARE(r.sampleRate, std::round(r.sampleRate));
        QVERIFY(r.chunkCount < 100); // chunks sized from the measured rate: at 1 Hz there would be 1500
        QCOMPARE(r.sampleCount, qint64(1500));
        QCOMPARE(lab.samples().size(), std::size_t(1500));
    }

    void aRateMeasuredOverTooLittleIsNotTheRecordingsRate()
    {
        // A loaded PC: the source's first window counted 50 samples a second from a 100 Hz device.
        QTemporaryDir dir;
        Lab lab(dir, 50); // the provisional rate the panel had
        acquisition::RecordingSink sink(lab.path, lab.recordingId, {}, acquisition::RecordingSink::Rate::Measured);
        QString e;
        QVERIFY2(sink.start(&e), qPrintable(e));
        AcquisitionCounters c;
        c.rateHz = 50;
        c.rateSettled = false;
        SampleBlock b;
        for (int k = 0; k < 300; ++k) {
            b.t.push_back(k * 0.01);
            b.counter.push_back(std::uint64_t(k));
            for (int a = 0; a < 3; ++a)
                b.acc[a].push_back(0), b.gyro[a].push_back(0);
            b.temp.push_back(20);
        }
        sink.consume(b);
        sink.counters(c);
        QCOMPARE(sink.samplesCommitted(), qint64(0)); // held: no writer on a rate not yet known
        c.rateHz = 99.97;
        c.rateSettled = true;
        sink.counters(c);
        sink.finish();
        QVERIFY2(sink.close(&e), qPrintable(e));
        QCOMPARE(lab.row().sampleRate, 100.0);
        QCOMPARE(lab.row().sampleCount, qint64(300)); // nothing held was lost
    }

    void aRecordingThatDoesNotExistIsOneMessage()
    {
        QTemporaryDir dir;
        Lab lab(dir, 100);
        acquisition::RecordingSink sink(lab.path, lab.recordingId + 41);
        QString e;
        QVERIFY(!sink.start(&e));
        QVERIFY(e.contains(QString::number(lab.recordingId + 41)));
        QVERIFY(!e.contains(QLatin1Char('\n')));
    }
};

QTEST_GUILESS_MAIN(TestRecordingSink)
#include "tst_recordingsink.moc"
