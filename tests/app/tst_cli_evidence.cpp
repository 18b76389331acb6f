// imulab-cli treats the lab database as evidence and every output as all-or-nothing (issue 13):
// no output onto the open database under any spelling; outputs under a file-size limit, onto a full
// device, onto a full standard output and after SIGTERM leave no partial file and exit 1; "-" is
// standard output; an output that cannot fit is refused before it starts; listings never create a
// database; a failed import leaves nothing; `record` refuses what is not a serial port.
#include "TestSupport.h"

#include "core/store/SessionTestSupport.h"

#include <QCryptographicHash>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTest>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

using namespace imulab::test;

namespace {

QByteArray fileHash(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(&f);
    return h.result();
}

/// A run of imulab-cli with stdout going to `stdoutFile` and, if > 0, a file-size limit in bytes.
CliRun runLimited(const QStringList &args, const QString &stdoutFile, rlim_t sizeLimit, const QString &workDir)
{
    QProcess p;
    p.setWorkingDirectory(workDir);
    if (!stdoutFile.isEmpty())
        p.setStandardOutputFile(stdoutFile, QIODevice::Append);
    p.setChildProcessModifier([sizeLimit] {
        if (sizeLimit > 0) {
            const rlimit l{sizeLimit, sizeLimit};
            setrlimit(RLIMIT_FSIZE, &l);
        }
    });
    p.start(QStringLiteral(IMULAB_CLI_PATH), args);
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, QStringLiteral("timed out")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

/// Files in `dir` whose name says they are a partial output.
QStringList partials(const QString &dir)
{
    return QDir(dir).entryList({QStringLiteral("*partial*")}, QDir::Files | QDir::Hidden);
}

bool isCharDevice(const QString &path)
{
    struct stat st{};
    return ::lstat(QFile::encodeName(path).constData(), &st) == 0 && S_ISCHR(st.st_mode);
}

} // namespace

class TestCliEvidence : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_lab, m_csv, m_six;

    QString path(const QString &name) const { return m_dir.filePath(name); }
    /// A full device of our own: /dev/full's numbers, in the test's folder (the system's stays untouched).
    QString fullDevice(const QString &name)
    {
        const QString p = path(name);
        QFile::remove(p);
        if (::mknod(QFile::encodeName(p).constData(), S_IFCHR | 0666, makedev(1, 7)) != 0)
            return {};
        return p;
    }

    /// Every command that writes an output file, with "OUT" where the target goes.
    QList<QStringList> writingCommands() const
    {
        return {
            {"simulate", "--preset", "paper", "--duration", "60s", "-o", "OUT"},
            {"convert", "--protocol", "text", m_csv, "-o", "OUT"},
            {"allan", m_csv, "--ci", "--taus", "all", "-o", "OUT"},
            {"calibrate", m_six, "--rate", "100", "--format", "json", "-o", "OUT"},
            {"export", "--recording", "1", "--db", m_lab, "-o", "OUT"},
            {"allan", "--db", m_lab, "--recording", "1", "--taus", "all", "-o", "OUT"},
            {"export", "--session", "1", "--db", m_lab, "-o", "OUT"},
            {"sinefit", m_csv, "--column", "acc_z", "--freq", "10", "--window", "0.2", "--overlap", "0.9", "--format", "csv", "-o", "OUT"},
            {"sinefit", "--db", m_lab, "--recording", "1", "--column", "acc_x", "--freq", "10", "--window", "0.2", "--overlap", "0.9",
             "-o", "OUT"},
        };
    }
    static QStringList withTarget(QStringList args, const QString &target)
    {
        args.replaceInStrings(QRegularExpression(QStringLiteral("^OUT$")), target);
        return args;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_lab = path(QStringLiteral("lab.sqlite"));
        m_csv = path(QStringLiteral("static.csv"));
        m_six = path(QStringLiteral("six.csv"));
        const auto sim = runCli({"simulate", "--preset", "paper", "--duration", "120s", "--seed", "3", "-o", m_csv});
        QCOMPARE(sim.code, 0);
        const auto six = runCli({"simulate", "--preset", "paper", "--sequence", "+x:20s,-x:20s,+y:20s,-y:20s,+z:20s,-z:20s",
                                 "--transition", "2s", "-o", m_six});
        QCOMPARE(six.code, 0);
        const auto rec = runCli({"simulate", "--preset", "paper", "--duration", "120s", "--unit", "EV-1", "--db", m_lab});
        QCOMPARE(rec.code, 0);
        QVERIFY2(rec.err.contains(QLatin1String("created new lab database")), qPrintable(rec.err));
        const auto sixStored = runCli({"simulate", "--preset", "paper", "--sequence", "+x:20s,-x:20s,+y:20s,-y:20s,+z:20s,-z:20s",
                                       "--transition", "2s", "--unit", "EV-1", "--db", m_lab});
        QCOMPARE(sixStored.lastLine(), QStringLiteral("2"));
        // A session holding the recordings, for `export --session`.
        QString error;
        QVERIFY2(putRecordingsInNewSession(m_lab, QStringLiteral("EV-1"), &error), qPrintable(error));
    }

    void outputOntoTheLabDatabaseIsRefused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("target");
        QDir().mkpath(path(QStringLiteral("sub")));
        QFile::link(m_lab, path(QStringLiteral("link.sqlite")));
        ::link(QFile::encodeName(m_lab).constData(), QFile::encodeName(path(QStringLiteral("hard.sqlite"))).constData());
        const QStringList spellings{m_lab, QStringLiteral("lab.sqlite"), QStringLiteral("./sub/../lab.sqlite"),
                                    path(QStringLiteral("link.sqlite")), path(QStringLiteral("hard.sqlite")),
                                    m_lab + QStringLiteral("-wal"), m_lab + QStringLiteral("-shm")};
        const QList<QStringList> commands{
            {"export", "--recording", "1", "--db", "lab.sqlite", "-o", "OUT"},
            {"allan", "--db", "lab.sqlite", "--recording", "1", "-o", "OUT"},
            {"calibrate", "--db", "lab.sqlite", "--recording", "2", "-o", "OUT"},
            {"sinefit", "--db", "lab.sqlite", "--recording", "1", "--column", "acc_x", "--freq", "2", "-o", "OUT"},
        };
        for (const auto &c : commands)
            for (const auto &s : spellings)
                QTest::addRow("%s onto %s", qPrintable(c.first()), qPrintable(QFileInfo(s).fileName())) << withTarget(c, s) << s;
    }
    void outputOntoTheLabDatabaseIsRefused()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, target);
        const QByteArray before = fileHash(m_lab);
        QProcess p;
        p.setWorkingDirectory(m_dir.path());
        p.start(QStringLiteral(IMULAB_CLI_PATH), args);
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains(QLatin1String("lab database")), qPrintable(err));
        QCOMPARE(fileHash(m_lab), before);
        const auto check = runCli({"db", "check", "--db", m_lab});
        QVERIFY2(check.code == 0 && check.out.contains(QLatin1String("ok")), qPrintable(check.out + check.err));
    }

    void everyWritingCommandUnderASizeLimitLeavesNothing_data()
    {
        QTest::addColumn<QStringList>("args");
        for (const auto &c : writingCommands())
            QTest::addRow("%s", qPrintable(c.join(QLatin1Char(' ')))) << c;
    }
    void everyWritingCommandUnderASizeLimitLeavesNothing()
    {
        QFETCH(QStringList, args);
        const QString target = path(QStringLiteral("limited.out"));
        QFile::remove(target);
        // Below each output's size, above the 32 KiB the database's shared-memory file takes.
        const rlim_t limit = args.first() == QLatin1String("calibrate") ? 4096 : 65536;
        const auto r = runLimited(withTarget(args, target), {}, limit, m_dir.path());
        QCOMPARE(r.code, 1);
        // Straight from write(2), or for SQLite's file (which says "disk I/O error") from the limit itself.
        QVERIFY2(r.err.contains(QLatin1String("File too large")) || r.err.contains(QLatin1String("file-size limit")),
                 qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("Unknown error")), qPrintable(r.err));
        QVERIFY2(!QFileInfo::exists(target), "a partial output is left at the target");
        QCOMPARE(partials(m_dir.path()), QStringList());
    }

    void everyWritingCommandOntoAFullDeviceFails_data() { everyWritingCommandUnderASizeLimitLeavesNothing_data(); }
    void everyWritingCommandOntoAFullDeviceFails()
    {
        QFETCH(QStringList, args);
        const QString node = fullDevice(QStringLiteral("full"));
        QVERIFY2(!node.isEmpty(), "mknod failed: the test needs root, as CI runs");
        const auto r = runCli(withTarget(args, node));
        const bool session = args.contains(QLatin1String("--session"));
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(session ? QLatin1String("not a regular file") : QLatin1String("No space left on device")),
                 qPrintable(r.err));
        QVERIFY2(isCharDevice(node), "the device node was replaced by a file");
    }

    void everyCommandFailsOnAFullStandardOutput_data()
    {
        QTest::addColumn<QStringList>("args");
        for (const auto &c : writingCommands())
            if (!c.contains(QLatin1String("--session")))
                QTest::addRow("%s to stdout", qPrintable(c.join(QLatin1Char(' ')))) << withTarget(c, QStringLiteral("-"));
        QTest::addRow("units") << QStringList{"units", "--db", m_lab};
        QTest::addRow("recordings") << QStringList{"recordings", "--db", m_lab};
        QTest::addRow("sessions") << QStringList{"sessions", "--db", m_lab};
        QTest::addRow("db info") << QStringList{"db", "info", "--db", m_lab};
        QTest::addRow("help") << QStringList{"help", "allan"};
    }
    void everyCommandFailsOnAFullStandardOutput()
    {
        QFETCH(QStringList, args);
        const QString node = fullDevice(QStringLiteral("full-stdout"));
        QVERIFY(!node.isEmpty());
        const auto r = runLimited(args, node, 0, m_dir.path());
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QLatin1String("No space left on device")), qPrintable(r.err));
        QVERIFY(isCharDevice(node));
    }

    void dashIsStandardOutput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("firstLine");
        QTest::addRow("simulate") << QStringList{"simulate", "--duration", "2s", "-o", "-"} << "t,acc_x";
        QTest::addRow("export") << QStringList{"export", "--recording", "1", "--db", m_lab, "-o", "-"} << "t [s],acc_x";
        QTest::addRow("allan") << QStringList{"allan", m_csv, "-o", "-"} << "column";
    }
    void dashIsStandardOutput()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, firstLine);
        QProcess p;
        p.setWorkingDirectory(m_dir.path());
        p.start(QStringLiteral(IMULAB_CLI_PATH), args);
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(out.startsWith(firstLine), qPrintable(out.left(200)));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("-"))));
    }

    void anOutputThatCannotFitIsRefusedBeforeItStarts()
    {
        const QString target = path(QStringLiteral("huge.csv"));
        const auto r = runCli({"simulate", "--duration", "100000d", "-o", target});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QLatin1String("would need about")) && r.err.contains(QLatin1String("free")), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(target));
        QCOMPARE(partials(m_dir.path()), QStringList());
    }

    void sigtermLeavesNoPartialOutput()
    {
        const QString target = path(QStringLiteral("killed.csv"));
        QProcess p;
        p.start(QStringLiteral(IMULAB_CLI_PATH), {"simulate", "--duration", "30d", "-o", target});
        QVERIFY(p.waitForStarted());
        // Wait until the temporary output exists and has data, then terminate.
        QTRY_VERIFY_WITH_TIMEOUT(!partials(m_dir.path()).isEmpty() &&
                                     QFileInfo(m_dir.filePath(partials(m_dir.path()).first())).size() > 100000,
                                 30000);
        ::kill(pid_t(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::CrashExit); // killed by the signal, as a killed program is
        QVERIFY(!QFileInfo::exists(target));
        QCOMPARE(partials(m_dir.path()), QStringList());
    }

    void aReplacedOutputKeepsNoOldBytesAndItsPermissions()
    {
        const QString target = path(QStringLiteral("again.csv"));
        writeFile(m_dir, QStringLiteral("again.csv"), QByteArray(1 << 20, 'x'));
        QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup);
        QCOMPARE(runCli({"simulate", "--duration", "1s", "-o", target}).code, 0);
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll().startsWith("t,acc_x"));
        struct stat st{};
        QCOMPARE(::stat(QFile::encodeName(target).constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, mode_t(0640));
    }

    void listingsNeverCreateADatabase_data()
    {
        QTest::addColumn<QString>("command");
        for (const char *c : {"units", "sessions", "recordings"})
            QTest::newRow(c) << QString::fromLatin1(c);
    }
    void listingsNeverCreateADatabase()
    {
        QFETCH(QString, command);
        const QString missing = path(QStringLiteral("typo/folder/lab.sqlite"));
        const auto r = runCli({command, "--db", missing});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QLatin1String("no such database")), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("typo"))));

        const QString empty = writeFile(m_dir, QStringLiteral("empty.sqlite"), {});
        const auto e = runCli({command, "--db", empty});
        QCOMPARE(e.code, 1);
        QVERIFY2(e.err.contains(QLatin1String("empty file")), qPrintable(e.err));
        QCOMPARE(QFileInfo(empty).size(), 0);
    }

    void aFailedImportLeavesNothing()
    {
        // Time goes backwards in row 3: refused; into a new file, the file goes too.
        const QString bad = writeFile(m_dir, QStringLiteral("bad.csv"),
                                      "t,acc_x,acc_y,acc_z\n0,0,0,9.8\n0.01,0,0,9.8\n0.005,0,0,9.8\n");
        const QString fresh = path(QStringLiteral("fresh.sqlite"));
        const auto r = runCli({"import", "--unit", "NEW-1", bad, "--db", fresh});
        QCOMPARE(r.code, 1);
        QVERIFY(!QFileInfo::exists(fresh));
        QVERIFY(!QFileInfo::exists(fresh + QStringLiteral("-wal")));

        // Into the existing lab: no unit NEW-1, nothing in the audit trail.
        const auto before = runCli({"units", "--db", m_lab, "--format", "json"});
        const auto r2 = runCli({"import", "--unit", "NEW-1", bad, "--db", m_lab});
        QCOMPARE(r2.code, 1);
        const auto after = runCli({"units", "--db", m_lab, "--format", "json"});
        QCOMPARE(after.out, before.out);
        QVERIFY(!after.out.contains(QLatin1String("NEW-1")));

        // A good import says it created the database.
        const QString good = writeFile(m_dir, QStringLiteral("good.csv"), "t,acc_x,acc_y,acc_z\n0,0,0,9.8\n0.01,0,0,9.8\n");
        const auto ok = runCli({"import", "--unit", "NEW-1", good, "--db", fresh});
        QCOMPARE(ok.code, 0);
        QVERIFY2(ok.err.contains(QLatin1String("created new lab database")), qPrintable(ok.err));
    }

    void oneSampleIsOneSample()
    {
        const auto r = runCli({"simulate", "--duration", "0.01s", "-o", path(QStringLiteral("one.csv"))});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains(QLatin1String("simulate: 1 sample (")) && !r.err.contains(QLatin1String("1 samples")),
                 qPrintable(r.err));
    }

    void optionsThatWouldBeIgnoredAreRefused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("--duration with --sequence")
            << QStringList{"simulate", "--sequence", "+x:2s,-x:2s", "--duration", "12h", "-o", "-"};
        QTest::newRow("--transition without --sequence") << QStringList{"simulate", "--transition", "3s", "-o", "-"};
    }
    void optionsThatWouldBeIgnoredAreRefused()
    {
        QFETCH(QStringList, args);
        const auto r = runCli(args);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.errLines(), 1);
        QVERIFY(r.out.isEmpty());
    }

    void recordRefusesWhatIsNotASerialPort_data()
    {
        QTest::addColumn<QString>("port");
        QTest::addColumn<QString>("says");
        QTest::newRow("regular file") << writeFile(m_dir, QStringLiteral("capture.bin"), "xyz") << "is a file";
        QTest::newRow("/dev/null") << "/dev/null" << "not a terminal or serial port";
        QTest::newRow("folder") << m_dir.path() << "is a folder";
    }
    void recordRefusesWhatIsNotASerialPort()
    {
        QFETCH(QString, port);
        QFETCH(QString, says);
        const QString db = path(QStringLiteral("record.sqlite"));
        // --duration 600: a refusal comes at once; waiting the duration would time the test out.
        const auto r = runCli({"record", "--port", port, "--protocol", "mavlink", "--unit", "R-1", "--db", db, "--duration", "600"},
                              {}, 30000);
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(says), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(db));
    }
};

QTEST_GUILESS_MAIN(TestCliEvidence)
#include "tst_cli_evidence.moc"
