// The virtual IMU as a source: batches, pacing-independent counts, commands while running, and the
// replay of its CSV (the simulate format) and of a raw capture.
#include "io/CsvSampleWriter.h"
#include "io/MemorySink.h"
#include "io/ReplaySource.h"
#include "io/SimulatedSource.h"
#include "io/protocol/Encoders.h"
#include "sim/Presets.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdio>

using namespace imulab;
using namespace imulab::io;

namespace {
template <typename F>
bool waitFor(F done, int failsafeMs = 60000)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < failsafeMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    return done();
}
sim::ImuModel model(double rate)
{
    auto m = *sim::preset(QStringLiteral("paper"));
    m.sampleRate = rate;
    return m;
}
} // namespace

class TestSimulatedSource : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void unpacedRunDeliversExactlyTheDurationInBatches()
    {
        SimulatedSource src(model(500), sim::Environment::torino(), 3);
        src.setSpeed(0);
        src.setDuration(4.0);
        MemorySink sink(false);
        connectSink(&src, &sink, this);
        src.start();
        QVERIFY(waitFor([&] { return src.state() == ImuSource::State::Finished; }));
        QVERIFY(sink.finished());
        QCOMPARE(sink.samples().size(), std::size_t(2000));
        QVERIFY(sink.blocks() >= 2000 / 25); // batches of at most ~50 ms, never the whole run at once
        QCOMPARE(sink.lastCounters().samples, std::uint64_t(2000));
    }

    void acceleratedRunFollowsTheHostClockScaled()
    {
        SimulatedSource src(model(200), sim::Environment::torino(), 3);
        src.setSpeed(20);
        src.setDuration(2.0);
        MemorySink sink(false);
        connectSink(&src, &sink, this);
        src.start();
        QVERIFY(waitFor([&] { return src.state() == ImuSource::State::Finished; }));
        QCOMPARE(sink.samples().size(), std::size_t(400));
        QCOMPARE(sink.samples().counter.back(), std::uint64_t(399));
    }

    void thePoseCanBeCommandedWhileRunning()
    {
        SimulatedSource src(model(100), sim::Environment::torino(), 3);
        src.setSpeed(0);
        MemorySink sink(false);
        connectSink(&src, &sink, this);
        src.start();
        QVERIFY(waitFor([&] { return sink.samples().size() >= 100; }));
        src.setPose(sim::Pose{sim::Face::XUp});
        const std::size_t turnedAt = sink.samples().size();
        QVERIFY(waitFor([&] { return sink.samples().size() >= turnedAt + 100; }));
        src.stop();
        const auto &b = sink.samples();
        QVERIFY(b.acc[2][turnedAt / 2] > 9.0);      // +z up before
        QVERIFY(b.acc[0][b.size() - 1] > 9.0);      // +x up after
        QVERIFY(std::abs(b.acc[2][b.size() - 1]) < 0.5);
    }

    void aSimulateCsvReplaysWithItsTimesAndValues()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("rec.csv"));
        sim::VirtualImu imu(model(100), sim::Environment::torino(), 5);
        const SampleBlock rec = imu.generate(300);
        {
            std::FILE *f = std::fopen(QFile::encodeName(path).constData(), "wb");
            CsvSampleWriter w(f, false);
            w.write(rec);
            w.flush();
            std::fclose(f);
        }
        auto src = ReplaySource::csv(path);
        MemorySink sink(false);
        connectSink(src.get(), &sink, this);
        src->start();
        QVERIFY(waitFor([&] { return src->state() == ImuSource::State::Finished; }));
        QCOMPARE(sink.samples().size(), rec.size());
        for (std::size_t i = 0; i < rec.size(); ++i) {
            QCOMPARE(sink.samples().acc[2][i], rec.acc[2][i]); // the CSV keeps every double exactly
            QCOMPARE(sink.samples().t[i] + rec.t[0], rec.t[i]);
        }
    }

    void aRawCaptureReplaysThroughItsDecoder()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cap.bin"));
        sim::VirtualImu imu(model(200), sim::Environment::torino(), 5);
        const SampleBlock rec = imu.generate(1000);
        protocol::XsensEncoder enc;
        std::string bytes;
        for (std::size_t i = 0; i < rec.size(); ++i)
            enc.encode(rec, i, bytes);
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes.data(), qint64(bytes.size()));
        f.close();
        ReplaySource src(path, protocol::makeDecoder(protocol::Protocol::Xsens));
        src.setSpeed(50);
        MemorySink sink(false);
        connectSink(&src, &sink, this);
        src.start();
        QVERIFY(waitFor([&] { return src.state() == ImuSource::State::Finished; }));
        QCOMPARE(sink.samples().size(), rec.size());
        QCOMPARE(sink.lastCounters().checksumErrors, std::uint64_t(0));
        QCOMPARE(float(sink.samples().acc[2][999]), float(rec.acc[2][999]));
    }

    void aCaptureEndingBehindAFalseHeaderReplaysEveryFrame()
    {
        // The capture's last two frames sit behind a false MAVLink header (an unknown id of length
        // 255) that the end of the file cuts off: the end of the file must not lose them.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cap.bin"));
        sim::VirtualImu imu(model(200), sim::Environment::torino(), 5);
        const SampleBlock rec = imu.generate(300);
        protocol::MavLinkEncoder enc;
        std::string bytes;
        for (std::size_t i = 0; i < rec.size(); ++i) {
            if (i == rec.size() - 2)
                bytes += std::string("\xFD\xFF\x00\x00\x07\x01\x01\xDE\xBC\x0A", 10);
            enc.encode(rec, i, bytes);
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes.data(), qint64(bytes.size()));
        f.close();
        ReplaySource src(path, protocol::makeDecoder(protocol::Protocol::MavLink));
        MemorySink sink(false);
        connectSink(&src, &sink, this);
        src.start();
        QVERIFY(waitFor([&] { return src.state() == ImuSource::State::Finished; }));
        QCOMPARE(sink.samples().size(), rec.size());
        QCOMPARE(float(sink.samples().acc[2].back()), float(rec.acc[2].back()));
        QCOMPARE(sink.lastCounters().discardedBytes, std::uint64_t(10));
    }

    void aMissingReplayFileFailsWithAMessage()
    {
        ReplaySource src(QStringLiteral("/nonexistent/x.bin"), protocol::makeDecoder(protocol::Protocol::MavLink));
        QString error;
        connect(&src, &ImuSource::errorOccurred, this, [&](const QString &e) { error = e; });
        src.start();
        QCOMPARE(src.state(), ImuSource::State::Failed);
        QVERIFY(error.contains(QLatin1String("/nonexistent/x.bin")));
    }
};

QTEST_GUILESS_MAIN(TestSimulatedSource)
#include "tst_simulatedsource.moc"
