// Runs the real imulab-cli executable: exit codes, stdout/stderr contracts, the simulate output.
#include "TestSupport.h"

#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using imulab::test::runCli;
using Run = imulab::test::CliRun;

namespace {
Run cli(const QStringList &args) { return runCli(args); }
int lineCount(const QString &s) { return int(s.count(QLatin1Char('\n'))); }
} // namespace

class TestCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void helpListsTheCommands()
    {
        const Run r = cli({QStringLiteral("help")});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains(QLatin1String("simulate")));
        QVERIFY(r.out.contains(QLatin1String("help")));
    }

    void helpDocumentsOneCommand()
    {
        const Run r = cli({QStringLiteral("help"), QStringLiteral("simulate")});
        QCOMPARE(r.code, 0);
        for (const char *word : {"--preset", "--sequence", "--seed", "--duration", "accel.N", "m/s²"})
            QVERIFY2(r.out.contains(QString::fromUtf8(word)), word);
    }

    void wrongCommandLinesExitTwoWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("unknown command") << QStringList{"frobnicate"};
        QTest::newRow("help unknown") << QStringList{"help", "frobnicate"};
        QTest::newRow("bad option") << QStringList{"simulate", "--no-such-option"};
        QTest::newRow("bad preset") << QStringList{"simulate", "--preset", "tactical"};
        QTest::newRow("bad duration") << QStringList{"simulate", "--duration", "soon"};
        QTest::newRow("bad position") << QStringList{"simulate", "--position", "up"};
        QTest::newRow("bad rate") << QStringList{"simulate", "--rate", "0"};
        QTest::newRow("bad override") << QStringList{"simulate", "--set", "accel.Z=1"};
        QTest::newRow("bad sequence") << QStringList{"simulate", "--sequence", "+x:1s,+w:1s"};
        QTest::newRow("stray argument") << QStringList{"simulate", "extra"};
    }
    void wrongCommandLinesExitTwoWithOneLine()
    {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QCOMPARE(lineCount(r.err), 1);
        QVERIFY(r.out.isEmpty());
    }

    void everyCommandRefusesAStrayArgumentByName()
    {
        // Each command with the positional arguments it takes, then one more.
        const QMap<QString, QStringList> takes{{"simulate", {}},        {"allan", {"in.csv"}}, {"calibrate", {"in.csv"}},
                                               {"db", {"info"}},        {"units", {}},         {"sessions", {}},
                                               {"recordings", {}},      {"export", {}},        {"import", {"in.csv"}},
                                               {"convert", {"in.bin"}}, {"emulate", {}},       {"record", {}},
                                               {"campaign", {"edit", "1", "add", "2", "static_allan"}},
                                               {"vibration", {"profile"}},                              {"sinefit", {"in.csv"}},
                                               {"compare", {}},         {"report", {}}};
        QStringList listed;
        for (const QString &line : cli({QStringLiteral("help")}).out.split(QLatin1Char('\n')))
            if (line.startsWith(QLatin1String("  ")) && !line.startsWith(QLatin1String("  help ")))
                listed << line.simplified().section(QLatin1Char(' '), 0, 0);
        QCOMPARE(listed.size(), takes.size()); // a new command is added to this table
        for (const QString &command : listed) {
            QVERIFY2(takes.contains(command), qPrintable(command));
            const Run r = cli(QStringList{command} + takes[command] + QStringList{QStringLiteral("stray")});
            QCOMPARE(r.code, 2);
            QCOMPARE(r.err, QStringLiteral("imulab-cli %1: unexpected argument 'stray'\n").arg(command));
            QVERIFY(r.out.isEmpty());
        }
    }

    void simulateWritesSiCsvForTheDuration()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("s.csv"));
        const Run r = cli({QStringLiteral("simulate"), QStringLiteral("--duration"), QStringLiteral("2s"),
                           QStringLiteral("--position"), QStringLiteral("-y"), QStringLiteral("-o"), path});
        QCOMPARE(r.code, 0);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z"));
        QCOMPARE(lines.size(), 1 + 200); // paper preset: 100 Hz
        double sumY = 0;
        for (int i = 1; i < lines.size(); ++i)
            sumY += lines[i].split(QLatin1Char(','))[2].toDouble();
        // −y up: acc_y ≈ −g (plus a few mg of bias), in m/s².
        QVERIFY2(std::abs(sumY / 200 + 9.80) < 0.1, qPrintable(QString::number(sumY / 200)));
    }

    void simulateIsDeterministicAndHonoursPresetAndSequence()
    {
        const QStringList args{QStringLiteral("simulate"), QStringLiteral("--preset"), QStringLiteral("consumer"),
                               QStringLiteral("--sequence"), QStringLiteral("+x:1s,-z:1s"),
                               QStringLiteral("--transition"), QStringLiteral("0.5s"), QStringLiteral("--seed"),
                               QStringLiteral("5")};
        const Run a = cli(args), b = cli(args);
        QCOMPARE(a.code, 0);
        QCOMPARE(a.out, b.out);
        const QStringList lines = a.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,temp"));
        QCOMPARE(lines.size(), 1 + 500); // consumer: 200 Hz × 2.5 s
        QVERIFY(lines.last().split(QLatin1Char(','))[3].toDouble() < -9.5); // ends −z up
        QVERIFY(a.err.contains(QLatin1String("500 samples")));
    }

    void simulateReportsAnUnwritableOutput()
    {
        const Run r = cli({QStringLiteral("simulate"), QStringLiteral("-o"), QStringLiteral("/nonexistent/dir/x.csv")});
        QCOMPARE(r.code, 1);
        QCOMPARE(lineCount(r.err), 1);
        QVERIFY(r.err.contains(QLatin1String("/nonexistent/dir/x.csv")));
    }

    void simulateReportsAFullDisk()
    {
        const Run r = cli({QStringLiteral("simulate"), QStringLiteral("--duration"), QStringLiteral("10min"),
                           QStringLiteral("-o"), QStringLiteral("/dev/full")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QLatin1String("No space")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
