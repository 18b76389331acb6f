// Runs the real imulab-cli for the acquisition commands: convert (a raw capture to the simulate CSV)
// and emulate (the virtual IMU on a pty, read back through SerialSource).
#include "TestSupport.h"
#include "io/MemorySink.h"
#include "io/SerialSource.h"
#include "io/protocol/Encoders.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

using namespace imulab;
using namespace imulab::io;
using namespace imulab::io::protocol;

using Run = test::CliRun;

namespace {
Run cli(const QStringList &args) { return test::runCli(args); }

SampleBlock samples(std::size_t n, bool withTemp)
{
    SampleBlock b;
    for (std::size_t i = 0; i < n; ++i) {
        b.t.push_back(10.0 + 0.005 * double(i));
        for (int k = 0; k < 3; ++k) {
            b.acc[k].push_back(double(float(0.25 * k + 0.001 * double(i))));
            b.gyro[k].push_back(double(float(-0.01 * k)));
        }
        if (withTemp)
            b.temp.push_back(25.5);
        b.counter.push_back(i);
    }
    return b;
}

QString writeCapture(const QTemporaryDir &dir, const std::string &bytes)
{
    const QString path = dir.filePath(QStringLiteral("capture.bin"));
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(bytes.data(), qint64(bytes.size()));
    return path;
}

template <typename F>
bool waitFor(F done, int failsafeMs = 60000)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < failsafeMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    return done();
}
} // namespace

class TestCliIo : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void helpListsConvertAndEmulate()
    {
        const Run r = cli({QStringLiteral("help")});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains(QLatin1String("convert")));
        QVERIFY(r.out.contains(QLatin1String("emulate")));
        const Run h = cli({QStringLiteral("help"), QStringLiteral("emulate")});
        for (const char *word : {"--pty", "--port", "--protocol", "--preset", "--variant"})
            QVERIFY2(h.out.contains(QLatin1String(word)), word);
    }

    void convertWritesTheSimulateColumnsInSi()
    {
        QTemporaryDir dir;
        const SampleBlock in = samples(250, true);
        XsensEncoder enc;
        std::string bytes = "\x13\x37 garbage ";
        for (std::size_t i = 0; i < in.size(); ++i)
            enc.encode(in, i, bytes);
        const QString out = dir.filePath(QStringLiteral("out.csv"));
        const Run r = cli({QStringLiteral("convert"), QStringLiteral("--protocol"), QStringLiteral("xsens"), writeCapture(dir, bytes),
                           QStringLiteral("-o"), out});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        QVERIFY2(r.err.contains(QLatin1String("250 samples")), qPrintable(r.err));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 251);
        QCOMPARE(lines.first(), QStringLiteral("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,temp"));
        const QStringList row = lines.at(11).split(QLatin1Char(','));
        QCOMPARE(row.size(), 8);
        QCOMPARE(row.at(0).toDouble(), std::round(10.05 * 1e4) * 1e-4 - 10.0); // device time from the first sample
        QCOMPARE(row.at(3).toDouble(), in.acc[2][10]);
        QCOMPARE(row.at(7).toDouble(), 25.5);
    }

    void convertReportsChecksumErrorsAndMissingSamples()
    {
        QTemporaryDir dir;
        SampleBlock in = samples(20, false);
        in.counter[10] += 5; // five lost on the link before sample 10
        for (std::size_t i = 11; i < 20; ++i)
            in.counter[i] += 5;
        MavLinkEncoder enc;
        std::string bytes;
        for (std::size_t i = 0; i < in.size(); ++i) {
            std::string one;
            enc.encode(in, i, one);
            if (i == 3)
                one.back() = char(one.back() ^ 0x40);
            bytes += one;
        }
        const Run r = cli({QStringLiteral("convert"), QStringLiteral("--protocol"), QStringLiteral("mavlink"), writeCapture(dir, bytes)});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains(QLatin1String("19 samples")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("1 checksum errors")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("6 missing")), qPrintable(r.err)); // the corrupted one and the five
        QVERIFY(r.out.startsWith(QLatin1String("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n")));
    }

    void convertDecodesTheFramesBehindAFalseHeaderAtTheEnd()
    {
        // The case at the end of a capture: a false v2 magic with a large length and an id we
        // cannot check, then the last two frames, which the end of the file cuts the claim short of.
        QTemporaryDir dir;
        const SampleBlock in = samples(20, false);
        MavLinkEncoder enc;
        std::string bytes;
        for (std::size_t i = 0; i < in.size(); ++i) {
            if (i == in.size() - 2)
                bytes += std::string("\xFD\xFF\x00\x00\x07\x01\x01\xDE\xBC\x0A", 10);
            enc.encode(in, i, bytes);
        }
        const Run r = cli({QStringLiteral("convert"), QStringLiteral("--protocol"), QStringLiteral("mavlink"), writeCapture(dir, bytes)});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains(QLatin1String("20 samples")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("10 bytes skipped")), qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 21);
        QCOMPARE(lines.last().split(QLatin1Char(',')).at(3).toDouble(), in.acc[2][19]);
    }

    void convertTextUsesTheDeclaredUnitsAndRate()
    {
        QTemporaryDir dir;
        const std::string text = "0.0,0.0,1.0,90.0,0.0,0.0\n0.5,0.0,1.0,0.0,0.0,0.0\n";
        const Run r = cli({QStringLiteral("convert"), QStringLiteral("--protocol"), QStringLiteral("text"), QStringLiteral("--rate"),
                           QStringLiteral("50"), writeCapture(dir, text)});
        QCOMPARE(r.code, 0);
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 3);
        const QStringList second = lines.at(2).split(QLatin1Char(','));
        QCOMPARE(second.at(0).toDouble(), 0.02);                // counter 1 at 50 Hz
        QCOMPARE(second.at(1).toDouble(), 0.5 * 9.80665);       // g → m/s²
        QCOMPARE(lines.at(1).split(QLatin1Char(',')).at(4).toDouble(), 90 * 3.14159265358979323846 / 180); // °/s → rad/s
    }

    void wrongCommandLinesExitTwoWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("convert no protocol") << QStringList{"convert", "x.bin"};
        QTest::newRow("convert bad protocol") << QStringList{"convert", "--protocol", "nmea", "x.bin"};
        QTest::newRow("convert no file") << QStringList{"convert", "--protocol", "xsens"};
        QTest::newRow("convert bad unit") << QStringList{"convert", "--protocol", "text", "--acc-unit", "furlong", "x.bin"};
        QTest::newRow("convert bad column") << QStringList{"convert", "--protocol", "text", "--columns", "ax,foo", "x.bin"};
        QTest::newRow("emulate no link") << QStringList{"emulate", "--protocol", "xsens"};
        QTest::newRow("emulate both links") << QStringList{"emulate", "--protocol", "xsens", "--pty", "--port", "/dev/null"};
        QTest::newRow("emulate bad variant") << QStringList{"emulate", "--protocol", "xsens", "--pty", "--variant", "fp99"};
        QTest::newRow("emulate bad sim option") << QStringList{"emulate", "--protocol", "xsens", "--pty", "--preset", "tactical"};
        QTest::newRow("emulate bad baud") << QStringList{"emulate", "--protocol", "xsens", "--port", "/dev/null", "--baud", "x"};
    }
    void wrongCommandLinesExitTwoWithOneLine()
    {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        QVERIFY(r.out.isEmpty());
    }

    void convertOfAMissingFileFailsWithOneLine()
    {
        const Run r = cli({QStringLiteral("convert"), QStringLiteral("--protocol"), QStringLiteral("xsens"), QStringLiteral("/nonexistent/c.bin")});
        QCOMPARE(r.code, 1);
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    }

    void emulateOnAnExistingPortSendsEverySampleUnpaced()
    {
        // Our own pty stands in for a serial device: emulate writes its slave end, we read the master.
        const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        const QString slave = QString::fromLocal8Bit(ptsname(master));
        QProcess emu;
        emu.start(QStringLiteral(IMULAB_CLI_PATH), {"emulate", "--protocol", "mavlink", "--port", slave, "--baud", "460800",
                                                    "--rate", "200", "--duration", "2s", "--speed", "0"});
        QByteArray got;
        char buf[4096];
        const auto drain = [&] {
            for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;)
                got.append(buf, int(n));
        };
        while (emu.state() != QProcess::NotRunning) {
            drain();
            emu.waitForFinished(5);
        }
        drain();
        ::close(master);
        QCOMPARE(emu.exitCode(), 0);
        auto d = makeDecoder(Protocol::MavLink);
        SampleBlock b;
        d->feed(got.constData(), std::size_t(got.size()), b);
        QCOMPARE(b.size(), std::size_t(400));
        QCOMPARE(d->counters().checksumErrors, std::uint64_t(0));
        QCOMPARE(d->counters().missingSamples, std::uint64_t(0));
        QCOMPARE(d->counters().frames, std::uint64_t(400 + 2)); // and a HEARTBEAT per simulated second
    }

    void anEmulatedXsensAnswersGoToConfigAndGoToMeasurement()
    {
        QProcess emu;
        emu.start(QStringLiteral(IMULAB_CLI_PATH), {"emulate", "--protocol", "xsens", "--pty", "--rate", "100", "--duration", "0"});
        QVERIFY(emu.waitForReadyRead(10000));
        const QByteArray path = emu.readLine().trimmed();
        const int fd = ::open(path.constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY(fd >= 0);
        termios tio{};
        tcgetattr(fd, &tio);
        cfmakeraw(&tio);
        tcsetattr(fd, TCSANOW, &tio);
        QByteArray got;
        const auto readUntil = [&](const QByteArray &needle) {
            return waitFor([&] {
                char buf[4096];
                for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
                    got.append(buf, int(n));
                return got.contains(needle);
            }, 20000);
        };
        QVERIFY(readUntil(QByteArray::fromHex("FAFF36"))); // streaming MTData2
        QCOMPARE(::write(fd, "\xFA\xFF\x30\x00\xD1", 5), ssize_t(5)); // GoToConfig
        QVERIFY(readUntil(QByteArray::fromHex("FAFF3100D0")));
        got.clear();
        QCOMPARE(::write(fd, "\xFA\xFF\x10\x00\xF1", 5), ssize_t(5)); // GoToMeasurement
        QVERIFY(readUntil(QByteArray::fromHex("FAFF1100F0")));
        const auto ack = got.indexOf(QByteArray::fromHex("FAFF1100F0"));
        got = got.mid(ack);
        QVERIFY(readUntil(QByteArray::fromHex("FAFF36"))); // and streaming again
        ::close(fd);
        emu.terminate(); // SIGTERM: a clean stop with the summary
        QVERIFY(emu.waitForFinished(10000));
        QCOMPARE(emu.exitCode(), 0);
        QVERIFY(QString::fromUtf8(emu.readAllStandardError()).contains(QLatin1String("paused by the host")));
    }

    void emulateOnAPtyStreamsEveryProtocol_data()
    {
        QTest::addColumn<QString>("protocol");
        QTest::addColumn<QString>("variant");
        QTest::newRow("mavlink v2") << "mavlink" << "v2";
        QTest::newRow("mavlink v1") << "mavlink" << "v1";
        QTest::newRow("vectornav binary") << "vectornav" << "binary";
        QTest::newRow("vectornav ascii") << "vectornav" << "ascii-crc16";
        QTest::newRow("xsens fp1632") << "xsens" << "fp1632";
        QTest::newRow("text") << "text" << "checksum";
    }
    void emulateOnAPtyStreamsEveryProtocol()
    {
        QFETCH(QString, protocol);
        QFETCH(QString, variant);
        QProcess emu;
        emu.start(QStringLiteral(IMULAB_CLI_PATH), {"emulate", "--protocol", protocol, "--variant", variant, "--pty", "--rate", "200",
                                                    "--duration", "3s", "--speed", "3", "--preset", "consumer"});
        QVERIFY(emu.waitForReadyRead(10000));
        const QString path = QString::fromUtf8(emu.readLine()).trimmed();
        QVERIFY2(path.startsWith(QLatin1String("/dev/")), qPrintable(path));

        Protocol p;
        QVERIFY(parseProtocol(protocol, &p));
        SerialSettings s;
        s.portPath = path;
        SerialSource source(s, makeDecoder(p));
        MemorySink sink;
        connectSink(&source, &sink, this);
        source.start();
        QVERIFY(waitFor([&] { return emu.state() == QProcess::NotRunning; }));
        QVERIFY(waitFor([&] { return source.state() == ImuSource::State::Reconnecting; })); // the emulator hung up
        source.stop();
        QCOMPARE(emu.exitCode(), 0);
        QVERIFY(QString::fromUtf8(emu.readAllStandardError()).contains(QLatin1String("samples sent")));
        // We opened the port while it was already streaming: what we got must be contiguous and whole.
        const SampleBlock &got = sink.samples();
        QVERIFY2(got.size() >= 60, qPrintable(QString::number(got.size()))); // however late we opened on a loaded machine
        QVERIFY(got.size() <= 600);
        for (std::size_t i = 1; i < got.size(); ++i)
            QCOMPARE(got.counter[i], got.counter[i - 1] + 1);
        QVERIFY(sink.lastCounters().checksumErrors <= 1); // at most the frame cut by our opening
        for (std::size_t i = 0; i < got.size(); ++i)
            QVERIFY(std::abs(got.acc[2][i] - 9.806) < 0.5); // +z up
    }
};

QTEST_GUILESS_MAIN(TestCliIo)
#include "tst_cli_io.moc"
