// End to end over a real pseudo-terminal opened in this process (no external tool): the virtual IMU
// encoded in each protocol → PtyDevice → SerialSource (its own thread) → an in-memory sink. Sample
// counts are exact; a hang-up in the middle is followed by reconnection with the gap reported and
// nothing else lost; 60 s of 2 kHz data arrive without a lost sample (count-based, unpaced writer).
#include "AcquisitionTestSupport.h"
#include "PtyDevice.h"

#include "io/MemorySink.h"
#include "io/SerialSource.h"
#include "io/protocol/Encoders.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <thread>

using namespace imulab;
using namespace imulab::io;
using namespace imulab::io::protocol;
using namespace imulab::test;

class TestSerialSource : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { qRegisterMetaType<ImuSource::State>(); }

    void everyProtocolArrivesCompleteOverAPty_data() { addRows(); }
    void everyProtocolArrivesCompleteOverAPty()
    {
        QFETCH(Protocol, protocol);
        // A healthy stream logs no warning: a night run's log must not fill with per-read noise.
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".")));
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSettings s;
        s.portPath = pty.linkPath();
        s.baudRate = 921600;
        s.rawCapturePath = dir.filePath(QStringLiteral("raw.bin"));
        SerialSource source(s, makeDecoder(protocol));
        MemorySink sink;
        connectSink(&source, &sink, this);
        QStringList errors;
        connect(&source, &ImuSource::errorOccurred, this, [&](const QString &e) { errors << e; });
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));

        Device dev(protocol, 1000);
        const std::size_t n = 3000;
        std::string bytes = makeEncoder(protocol)->preamble() + dev.next(n);
        std::thread writer([&] { pty.write(bytes); });
        const bool all = waitFor([&] { return sink.samples().size() >= n; });
        writer.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY(all);
        QCOMPARE(sink.samples().size(), n);
        QVERIFY(contiguous(sink.samples(), 0, n));
        QCOMPARE(sink.lastCounters().samples, std::uint64_t(n));
        QCOMPARE(sink.lastCounters().checksumErrors, std::uint64_t(0));
        QCOMPARE(sink.lastCounters().missingSamples, std::uint64_t(0));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(';'))); // no DTR on a pty is not an error
        QVERIFY(sink.gaps().empty());
        // Host times increase, and batches are not single samples.
        for (std::size_t i = 1; i < n; ++i)
            QVERIFY(sink.samples().t[i] > sink.samples().t[i - 1]);
        QVERIFY(sink.blocks() < n / 4);
        // The raw byte stream was kept next to the samples, byte for byte.
        QFile raw(s.rawCapturePath);
        QVERIFY(raw.open(QIODevice::ReadOnly));
        QCOMPARE(raw.readAll(), QByteArray(bytes.data(), int(bytes.size())));
    }

    void aHangUpMidStreamReconnectsAndReportsTheGap_data() { addRows(); }
    void aHangUpMidStreamReconnectsAndReportsTheGap()
    {
        QFETCH(Protocol, protocol);
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSettings s;
        s.portPath = pty.linkPath();
        s.reconnectIntervalMs = 50;
        SerialSource source(s, makeDecoder(protocol));
        MemorySink sink;
        connectSink(&source, &sink, this);
        int errors = 0, reconnecting = 0;
        connect(&source, &ImuSource::errorOccurred, this, [&](const QString &) { ++errors; });
        connect(&source, &ImuSource::stateChanged, this, [&](ImuSource::State st) { reconnecting += st == ImuSource::State::Reconnecting; });
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));

        Device dev(protocol, 1000);
        const std::size_t before = 1500, lost = 300, after = 1200; // 300 > 256: MAVLink's 8-bit seq wraps
        QVERIFY(pty.write(makeEncoder(protocol)->preamble()));
        std::string first = dev.next(before);
        std::thread w1([&] { pty.write(first); });
        QVERIFY(waitFor([&] { return sink.samples().size() >= before; }));
        w1.join();

        pty.hangUp();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Reconnecting; }));
        dev.next(lost); // the device kept sampling while nobody listened
        QVERIFY(pty.plugIn());
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        std::string second = makeEncoder(protocol)->preamble() + dev.next(after);
        std::thread w2([&] { pty.write(second); });
        QVERIFY(waitFor([&] { return sink.samples().size() >= before + after; }));
        w2.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));

        const SampleBlock &got = sink.samples();
        QCOMPARE(got.size(), before + after);
        QCOMPARE(sink.gaps().size(), std::size_t(1));
        const GapEvent &g = sink.gaps().front();
        QCOMPARE(g.missingSamples, std::uint64_t(lost));
        QVERIFY(g.duration() > 0);
        QVERIFY(g.start >= got.t[before - 1] && g.end == got.t[before]);
        QVERIFY(contiguous(got, 0, before));
        QVERIFY(contiguous(got, before, before + after));
        QCOMPARE(got.counter[before], got.counter[before - 1] + lost + 1);
        QCOMPARE(errors, 1);       // reported once ...
        QCOMPARE(reconnecting, 1); // ... closed once
        QCOMPARE(sink.lastCounters().linkLosses, std::uint64_t(1));
        QCOMPARE(sink.lastCounters().reconnections, std::uint64_t(1));
        QCOMPARE(sink.lastCounters().missingSamples, std::uint64_t(lost));
    }

    void theEndOfTheLinkDecodesTheFramesAFalseHeaderHeldBack_data()
    {
        QTest::addColumn<Protocol>("protocol");
        QTest::addColumn<QByteArray>("falseHeader");
        QTest::addColumn<bool>("hangUp"); // else stop()
        // Each claims more bytes than the two frames after it: an unknown MAVLink id of length 255, a
        // VectorNav packet of every Common field, an Xsens frame of 2000 bytes.
        const std::pair<const char *, std::pair<Protocol, QByteArray>> rows[] = {
            {"mavlink", {Protocol::MavLink, QByteArray("\xFD\xFF\x00\x00\x07\x01\x01\xDE\xBC\x0A", 10)}},
            {"vectornav", {Protocol::VectorNav, QByteArray("\xFA\x01\xFF\x7F", 4)}},
            {"xsens", {Protocol::Xsens, QByteArray("\xFA\xFF\x36\xFF\x07\xD0", 6)}},
        };
        for (const auto &[name, row] : rows) {
            QTest::addRow("%s hang-up", name) << row.first << row.second << true;
            QTest::addRow("%s stop", name) << row.first << row.second << false;
        }
    }
    void theEndOfTheLinkDecodesTheFramesAFalseHeaderHeldBack()
    {
        QFETCH(Protocol, protocol);
        QFETCH(QByteArray, falseHeader);
        QFETCH(bool, hangUp);
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSettings s;
        s.portPath = pty.linkPath();
        s.reconnectIntervalMs = 50;
        SerialSource source(s, makeDecoder(protocol));
        MemorySink sink;
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));

        Device dev(protocol, 1000);
        const std::size_t before = 50, after = 2;
        std::string bytes = dev.next(before) + falseHeader.toStdString();
        bytes += dev.next(after);
        QVERIFY(pty.write(bytes));
        // Every byte read (the counters come once a second), the last two frames still held back.
        QVERIFY(waitFor([&] { return sink.lastCounters().bytes == bytes.size(); }));
        QCOMPARE(sink.samples().size(), before);
        if (hangUp) {
            pty.hangUp();
            QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Reconnecting; }));
            // Handed on before the link was reported lost.
            QCOMPARE(sink.samples().size(), before + after);
            source.stop();
        } else {
            source.stop();
            QVERIFY(waitFor([&] { return sink.finished(); }));
            QCOMPARE(sink.samples().size(), before + after);
        }
        QVERIFY(contiguous(sink.samples(), 0, before + after));
    }

    void twoKilohertzForSixtySecondsLosesNoSample()
    {
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        SerialSettings s;
        s.portPath = pty.linkPath();
        s.baudRate = 2000000;
        SerialSource source(s, makeDecoder(Protocol::MavLink));
        MemorySink sink;
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        // 60 s of device time at 2 kHz, written as fast as the pty takes it (faster than real time),
        // so the test checks the counts the pipeline keeps, not the machine's timing.
        const std::size_t n = 2000 * 60;
        Device dev(Protocol::MavLink, 2000);
        std::thread writer([&] {
            for (std::size_t sent = 0; sent < n; sent += 100) // 50 ms of device time per write
                pty.write(dev.next(100));
        });
        const bool all = waitFor([&] { return sink.samples().size() >= n; }, 300000);
        writer.join();
        source.stop();
        QVERIFY(waitFor([&] { return sink.finished(); }));
        QVERIFY(all);
        QCOMPARE(sink.samples().size(), n);
        QVERIFY(contiguous(sink.samples(), 0, n));
        QCOMPARE(sink.lastCounters().missingSamples, std::uint64_t(0));
        QCOMPARE(sink.lastCounters().checksumErrors, std::uint64_t(0));
        QCOMPARE(sink.samples().counter.back(), std::uint64_t(n - 1));
    }

    void aMissingPortIsReportedOnceAndOpenedWhenItAppears()
    {
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        SerialSettings s;
        s.portPath = pty.linkPath();
        s.reconnectIntervalMs = 50;
        SerialSource source(s, makeDecoder(Protocol::Xsens));
        MemorySink sink;
        connectSink(&source, &sink, this);
        int errors = 0;
        connect(&source, &ImuSource::errorOccurred, this, [&](const QString &) { ++errors; });
        source.start();
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Reconnecting; }));
        QVERIFY(pty.plugIn());
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Running; }));
        Device dev(Protocol::Xsens, 100);
        QVERIFY(pty.write(dev.next(50)));
        QVERIFY(waitFor([&] { return sink.samples().size() >= 50; }));
        source.stop();
        QCOMPARE(errors, 1);
        QVERIFY(sink.gaps().empty()); // a late first open is not a gap
    }

    void ptysAreNotAmongTheEnumeratedPorts()
    {
        QTemporaryDir dir;
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        QVERIFY(!SerialSource::enumeratedPorts().contains(pty.slavePath())); // hence the typed path
    }

    void serialOptionsParseAndRejectClearly()
    {
        SerialSettings s;
        QVERIFY(parseSerialOption("baud", "250000", &s).isEmpty());
        QCOMPARE(s.baudRate, 250000);
        QVERIFY(parseSerialOption("parity", "even", &s).isEmpty());
        QCOMPARE(s.parity, QSerialPort::EvenParity);
        QVERIFY(parseSerialOption("stop-bits", "2", &s).isEmpty());
        QVERIFY(parseSerialOption("data-bits", "7", &s).isEmpty());
        QVERIFY(parseSerialOption("flow", "hardware", &s).isEmpty());
        QVERIFY(!parseSerialOption("baud", "fast", &s).isEmpty());
        QVERIFY(!parseSerialOption("parity", "maybe", &s).isEmpty());
        QVERIFY(!parseSerialOption("data-bits", "9", &s).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestSerialSource)
#include "tst_serialsource.moc"
