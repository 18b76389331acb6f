// imulab-cli record, run as the real binary: the virtual IMU in real time stopped by SIGINT (the
// recording complete, its id the last stdout line), a serial device on a pty that hangs up and comes
// back mid-run, a missing port and a wrong command line as one-line errors.
#include "TestSupport.h"
#include "core/io/AcquisitionTestSupport.h"
#include "core/io/PtyDevice.h"

#include "io/ImuSource.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <thread>

using namespace imulab;
using namespace imulab::test;

namespace {
/// The recording `id` of the database at `path`, and its samples.
struct Stored
{
    store::Recording row;
    SampleBlock samples;
    std::vector<store::Segment> segments;
};

Stored readBack(const QString &path, qint64 id)
{
    QString e;
    store::OpenOptions o;
    o.create = false;
    auto c = store::Connection::open(path, o, &e);
    if (!c)
        return {};
    store::RecordingRepository repo(c->db(), QStringLiteral("test"));
    return {repo.byId(id).value_or(store::Recording{}),
            store::RecordingReader(c->db()).readAll(id, &e).value_or(SampleBlock{}), repo.segments(id)};
}

/// Started imulab-cli record; waits (with a failsafe) for what the test needs before acting on it.
class RecordProcess
{
public:
    explicit RecordProcess(const QStringList &args) { m_p.start(QStringLiteral(IMULAB_CLI_PATH), QStringList{QStringLiteral("record")} + args); }
    ~RecordProcess()
    {
        if (m_p.state() != QProcess::NotRunning) {
            m_p.kill();
            m_p.waitForFinished();
        }
    }
    /// Waits until standard error has shown `n` progress lines (about n seconds of recording).
    bool waitForProgress(int n)
    {
        return waitUntil([&] { return m_err.count(QStringLiteral("record: ")) >= n; });
    }
    /// Waits until a progress line after the last match contains `text`; the next search starts after it.
    bool waitForLine(const QString &text)
    {
        return waitUntil([&] {
            const qsizetype at = m_err.indexOf(text, m_mark);
            if (at < 0)
                return false;
            m_mark = at + text.size();
            return true;
        });
    }
    void signal(int sig) { ::kill(pid_t(m_p.processId()), sig); }
    CliRun finish()
    {
        if (!m_p.waitForFinished(60000))
            return {-1, {}, QStringLiteral("timed out")};
        m_err += QString::fromUtf8(m_p.readAllStandardError());
        return {m_p.exitStatus() == QProcess::NormalExit ? m_p.exitCode() : -2, QString::fromUtf8(m_p.readAllStandardOutput()), m_err};
    }

private:
    template <typename F>
    bool waitUntil(F seen)
    {
        bool found = false; // seen() moves the mark: call it until it succeeds, never again after
        waitFor([&] {
            m_err += QString::fromUtf8(m_p.readAllStandardError());
            found = found || seen();
            return found || m_p.state() == QProcess::NotRunning;
        }, 60000);
        if (!found || m_p.state() != QProcess::Running)
            qWarning().noquote() << "imulab-cli record said:" << m_err;
        return found && m_p.state() == QProcess::Running;
    }

    QProcess m_p;
    QString m_err;
    qsizetype m_mark = 0;
};
} // namespace

class TestCliRecord : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void simulatedUnitStoppedBySigintIsComplete_data()
    {
        QTest::addColumn<int>("sig");
        QTest::newRow("SIGINT") << int(SIGINT);
        QTest::newRow("SIGTERM") << int(SIGTERM);
    }
    void simulatedUnitStoppedBySigintIsComplete()
    {
        QFETCH(int, sig);
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        RecordProcess rec({QStringLiteral("--sim"), QStringLiteral("consumer"), QStringLiteral("--rate"), QStringLiteral("200"),
                           QStringLiteral("--unit"), QStringLiteral("SIM-1"), QStringLiteral("--db"), db});
        QVERIFY(rec.waitForProgress(3));
        rec.signal(sig);
        const CliRun r = rec.finish();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        bool ok = false;
        const qint64 id = r.lastLine().toLongLong(&ok);
        QVERIFY(ok && id > 0);
        const Stored s = readBack(db, id);
        QCOMPARE(s.row.status, store::RecordingStatus::Complete);
        QCOMPARE(s.row.sourceKind, store::SourceKind::Virtual);
        QCOMPARE(s.row.sampleRate, 200.0);
        QVERIFY(s.row.sampleCount >= 400); // at least the two seconds before the third progress line
        QCOMPARE(qint64(s.samples.size()), s.row.sampleCount);
        QVERIFY(contiguous(s.samples, 0, s.samples.size()));
        QCOMPARE(s.samples.counter.front(), std::uint64_t(0));
        QCOMPARE(s.row.counters.missingSamples, quint64(0));
        QVERIFY(r.err.contains(QStringLiteral("stored as recording %1").arg(id)));
    }

    void simulatedUnitForADurationHasExactlyThatManySamples()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        const CliRun r = runCli({QStringLiteral("record"), QStringLiteral("--sim"), QStringLiteral("paper"), QStringLiteral("--rate"),
                                 QStringLiteral("100"), QStringLiteral("--duration"), QStringLiteral("2s"), QStringLiteral("--unit"),
                                 QStringLiteral("SIM-2"), QStringLiteral("--db"), db});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Stored s = readBack(db, r.lastLine().toLongLong());
        QCOMPARE(s.row.status, store::RecordingStatus::Complete);
        QCOMPARE(s.row.sampleCount, qint64(200));
        QCOMPARE(s.samples.size(), std::size_t(200));
    }

    void aSerialDeviceThatHangsUpIsWaitedForAndReconnected()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        RecordProcess rec({QStringLiteral("--port"), pty.linkPath(), QStringLiteral("--protocol"), QStringLiteral("xsens"),
                           QStringLiteral("--rate"), QStringLiteral("1000"), QStringLiteral("--unit"), QStringLiteral("PTY-1"),
                           QStringLiteral("--db"), db, QStringLiteral("--raw"), dir.filePath(QStringLiteral("raw.bin"))});
        const QString running = QStringLiteral("(%1)").arg(io::ImuSource::stateName(io::ImuSource::State::Running));
        const QString waiting = QStringLiteral("(%1)").arg(io::ImuSource::stateName(io::ImuSource::State::Reconnecting));
        QVERIFY(rec.waitForLine(running)); // the port is open
        Device dev(io::protocol::Protocol::Xsens, 1000);
        const std::size_t before = 1000, lost = 250, after = 800;
        QVERIFY(pty.write(dev.next(before)));
        QVERIFY(rec.waitForLine(QStringLiteral(" %1 samples (").arg(before)));
        pty.hangUp();
        QVERIFY(rec.waitForLine(waiting)); // the device went away: waited for
        dev.next(lost);
        QVERIFY(pty.plugIn());
        QVERIFY(rec.waitForLine(running)); // and reopened
        QVERIFY(pty.write(dev.next(after)));
        QVERIFY(rec.waitForLine(QStringLiteral(" %1 samples (").arg(before + after)));
        rec.signal(SIGINT);
        const CliRun r = rec.finish();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Stored s = readBack(db, r.lastLine().toLongLong());
        QCOMPARE(s.row.status, store::RecordingStatus::Complete);
        QCOMPARE(s.row.sourceKind, store::SourceKind::Serial);
        QCOMPARE(s.row.sampleCount, qint64(before + after));
        QCOMPARE(s.row.counters.missingSamples, quint64(lost));
        QCOMPARE(s.row.counters.gaps, quint64(1));
        QCOMPARE(s.row.counters.reconnections, quint64(1));
        QCOMPARE(s.samples.counter[before], s.samples.counter[before - 1] + lost + 1);
        QCOMPARE(s.segments.size(), std::size_t(1));
        QCOMPARE(s.segments[0].kind, store::SegmentKind::Gap);
        QCOMPARE(s.segments[0].label, QString::number(lost));
        QVERIFY(s.segments[0].tEnd > s.segments[0].tStart);
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("raw.bin"))).size() > 0);
    }

    void aBurstBufferedBeforeTheRecordingKeepsTheDeviceClockSpacing()
    {
        // 1.5 s of 100 Hz MAVLink waits in the port before record opens it (issue 13: they were all
        // stamped with the first read's arrival).
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        Device dev(io::protocol::Protocol::MavLink, 100);
        const std::size_t buffered = 151, live = 100;
        QVERIFY(pty.write(dev.next(buffered)));
        RecordProcess rec({QStringLiteral("--port"), pty.linkPath(), QStringLiteral("--protocol"), QStringLiteral("mavlink"),
                           QStringLiteral("--rate"), QStringLiteral("100"), QStringLiteral("--unit"), QStringLiteral("BURST-1"),
                           QStringLiteral("--db"), db});
        QVERIFY(rec.waitForLine(QStringLiteral(" %1 samples (").arg(buffered)));
        QVERIFY(pty.write(dev.next(live)));
        QVERIFY(rec.waitForLine(QStringLiteral(" %1 samples (").arg(buffered + live)));
        rec.signal(SIGINT);
        const CliRun r = rec.finish();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Stored s = readBack(db, r.lastLine().toLongLong());
        QCOMPARE(s.samples.size(), buffered + live);
        for (std::size_t i = 1; i < buffered; ++i)
            QVERIFY2(std::abs(s.samples.t[i] - s.samples.t[i - 1] - 0.01) < 1e-6,
                     qPrintable(QStringLiteral("sample %1: %2 s after the one before").arg(i).arg(s.samples.t[i] - s.samples.t[i - 1])));
    }

    void aBurstWithoutADeviceClockIsSpreadAtTheNominalRateAndNoted()
    {
        // Text lines with no time column: the 150 lines the port held arrive in one read, stamped with
        // one instant; the recording spreads them at the rate given and notes a burst segment.
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        std::string lines;
        for (int i = 0; i < 150; ++i)
            lines += "0.01,0.02,9.80,0.001,0.002,0.003\n";
        QVERIFY(pty.write(lines));
        RecordProcess rec({QStringLiteral("--port"), pty.linkPath(), QStringLiteral("--protocol"), QStringLiteral("text"),
                           QStringLiteral("--columns"), QStringLiteral("ax,ay,az,gx,gy,gz"), QStringLiteral("--rate"),
                           QStringLiteral("100"), QStringLiteral("--unit"), QStringLiteral("TEXT-1"), QStringLiteral("--db"), db});
        QVERIFY(rec.waitForLine(QStringLiteral(" 150 samples (")));
        rec.signal(SIGINT);
        const CliRun r = rec.finish();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Stored s = readBack(db, r.lastLine().toLongLong());
        QCOMPARE(s.samples.size(), std::size_t(150));
        for (std::size_t i = 1; i < s.samples.size(); ++i)
            QVERIFY2(std::abs(s.samples.t[i] - s.samples.t[i - 1] - 0.01) < 1e-9,
                     qPrintable(QStringLiteral("sample %1: %2 s after the one before").arg(i).arg(s.samples.t[i] - s.samples.t[i - 1])));
        QCOMPARE(s.segments.size(), std::size_t(1));
        QCOMPARE(s.segments[0].kind, store::SegmentKind::Burst);
        QVERIFY2(s.segments[0].label.startsWith(QLatin1String("150 samples")), qPrintable(s.segments[0].label));
    }

    void aDeviceLostUntilTheStopIsAGapToTheEnd()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
        QVERIFY(pty.plugIn());
        RecordProcess rec({QStringLiteral("--port"), pty.linkPath(), QStringLiteral("--protocol"), QStringLiteral("xsens"),
                           QStringLiteral("--rate"), QStringLiteral("1000"), QStringLiteral("--unit"), QStringLiteral("LOST-1"),
                           QStringLiteral("--db"), db});
        const QString running = QStringLiteral("(%1)").arg(io::ImuSource::stateName(io::ImuSource::State::Running));
        const QString waiting = QStringLiteral("(%1)").arg(io::ImuSource::stateName(io::ImuSource::State::Reconnecting));
        QVERIFY(rec.waitForLine(running));
        Device dev(io::protocol::Protocol::Xsens, 1000);
        QVERIFY(pty.write(dev.next(1000)));
        QVERIFY(rec.waitForLine(QStringLiteral(" 1000 samples (")));
        pty.hangUp();
        QVERIFY(rec.waitForLine(waiting));
        QVERIFY(rec.waitForProgress(2)); // a while without the device
        rec.signal(SIGINT);
        const CliRun r = rec.finish();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Stored s = readBack(db, r.lastLine().toLongLong());
        QCOMPARE(s.row.status, store::RecordingStatus::Interrupted);
        QVERIFY2(s.row.error.contains(QLatin1String("lost")), qPrintable(s.row.error));
        QCOMPARE(s.row.counters.gaps, quint64(1));
        QVERIFY2(s.row.counters.missingSamples > 500, qPrintable(QString::number(s.row.counters.missingSamples)));
        QCOMPARE(s.segments.size(), std::size_t(1));
        QCOMPARE(s.segments[0].kind, store::SegmentKind::Gap);
        QVERIFY(s.segments[0].tEnd > s.samples.t.back() + 0.5);
    }

    void aMissingPortIsOneClearLine()
    {
        QTemporaryDir dir;
        const QString port = dir.filePath(QStringLiteral("ttyNOTHERE"));
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        const CliRun r = runCli({QStringLiteral("record"), QStringLiteral("--port"), port, QStringLiteral("--protocol"),
                                 QStringLiteral("mavlink"), QStringLiteral("--unit"), QStringLiteral("U-1"), QStringLiteral("--db"), db});
        QCOMPARE(r.code, 1);
        QCOMPARE(r.errLines(), 1);
        QVERIFY(r.err.contains(port));
        QVERIFY(r.out.isEmpty());
        QVERIFY(!QFileInfo::exists(db)); // nothing recorded, not even an empty recording
    }

    void wrongCommandLinesAreUsageErrors_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("no source") << QStringList{QStringLiteral("--unit"), QStringLiteral("U")};
        QTest::newRow("both sources") << QStringList{QStringLiteral("--sim"), QStringLiteral("paper"), QStringLiteral("--port"),
                                                     QStringLiteral("/dev/null"), QStringLiteral("--unit"), QStringLiteral("U")};
        QTest::newRow("no unit") << QStringList{QStringLiteral("--sim"), QStringLiteral("paper")};
        QTest::newRow("no protocol") << QStringList{QStringLiteral("--port"), QStringLiteral("/dev/null"), QStringLiteral("--unit"), QStringLiteral("U")};
        QTest::newRow("bad parity") << QStringList{QStringLiteral("--port"), QStringLiteral("/dev/null"), QStringLiteral("--protocol"),
                                                   QStringLiteral("xsens"), QStringLiteral("--parity"), QStringLiteral("purple"),
                                                   QStringLiteral("--unit"), QStringLiteral("U")};
    }
    void wrongCommandLinesAreUsageErrors()
    {
        QFETCH(QStringList, args);
        QTemporaryDir dir;
        const CliRun r = runCli(QStringList{QStringLiteral("record"), QStringLiteral("--db"), dir.filePath(QStringLiteral("x.sqlite"))} + args);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.errLines(), 1);
    }
};

QTEST_GUILESS_MAIN(TestCliRecord)
#include "tst_cli_record.moc"
