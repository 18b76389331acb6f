// Runs the real imulab-cli against lab databases: db info/check/migrate, the listings, export and
// import (CSV and session files), simulate into the store, and the command-line contracts.
#include "TestSupport.h"
#include "core/store/SessionTestSupport.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QTemporaryDir>
#include <QTest>

using Run = imulab::test::CliRun;

namespace {
/// Every run gets a scratch data folder, so no test ever touches a real lab database, under CTest or not.
QString scratchDataHome()
{
    static QTemporaryDir home;
    return home.path();
}

Run cli(const QStringList &args)
{
    QProcessEnvironment env;
    env.insert(QStringLiteral("XDG_DATA_HOME"), scratchDataHome());
    return imulab::test::runCli(args, env);
}

QByteArray contents(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

class TestCliStore : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString db(const char *name) const { return m_dir.filePath(QLatin1String(name)); }

private Q_SLOTS:
    void helpListsTheStoreCommands()
    {
        const Run r = cli({QStringLiteral("help")});
        QCOMPARE(r.code, 0);
        for (const char *c : {"db", "units", "sessions", "recordings", "export", "import"})
            QVERIFY2(r.out.contains(QStringLiteral("\n  %1 ").arg(QLatin1String(c))), c);
        QVERIFY(cli({QStringLiteral("help"), QStringLiteral("import")}).out.contains(QLatin1String("--unit")));
    }

    void simulatePrintsTheNewRecordingsIdLastAndTheListingShowsIt()
    {
        const QString lab = db("sim.sqlite");
        const Run r = cli({"simulate", "--db", lab, "--unit", "AIS-0042", "--duration", "3s", "--rate", "200", "--seed", "5"});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.lastLine(), QStringLiteral("1"));
        const Run second = cli({"simulate", "--db", lab, "--unit", "AIS-0042", "--sequence", "+x:1s,-x:1s", "--transition", "0.5s"});
        QCOMPARE(second.code, 0);
        QCOMPARE(second.lastLine(), QStringLiteral("2"));

        const Run json = cli({"recordings", "--db", lab, "--format", "json"});
        QCOMPARE(json.code, 0);
        const QJsonArray list = QJsonDocument::fromJson(json.out.toUtf8()).array();
        QCOMPARE(list.size(), 2);
        const QJsonObject first = list[0].toObject();
        QCOMPARE(first.value(QStringLiteral("id")).toInt(), 1);
        QCOMPARE(first.value(QStringLiteral("unit")).toString(), QStringLiteral("AIS-0042"));
        QCOMPARE(first.value(QStringLiteral("rate")).toDouble(), 200.0);
        QCOMPARE(first.value(QStringLiteral("samples")).toInt(), 600);
        QCOMPARE(first.value(QStringLiteral("status")).toString(), QStringLiteral("complete"));
        QVERIFY(!first.value(QStringLiteral("start")).toString().isEmpty());

        const Run csv = cli({"recordings", "--db", lab, "--status", "complete"});
        QCOMPARE(csv.code, 0);
        const QStringList lines = csv.out.trimmed().split(QStringLiteral("\r\n"));
        QCOMPARE(lines.size(), 3);
        QVERIFY(lines[0].startsWith(QLatin1String("id,unit,session,step,start,end,rate,samples")));
        QVERIFY(lines[1].startsWith(QLatin1String("1,AIS-0042,")));
        QCOMPARE(cli({"recordings", "--db", lab, "--status", "interrupted"}).out.trimmed().count(QLatin1Char('\n')), 0);
        QCOMPARE(cli({"recordings", "--db", lab, "--unit", "NOPE"}).code, 1);

        // The sequence's positions are labelled for the six-position analysis: 1 s each, 0.5 s apart.
        {
            QString error;
            auto c = imulab::store::Connection::open(lab, {}, &error);
            QVERIFY2(c, qPrintable(error));
            const auto segments = imulab::store::RecordingRepository(c->db(), QStringLiteral("t")).segments(2);
            QCOMPARE(segments.size(), std::size_t(2));
            QCOMPARE(segments[0].label, QStringLiteral("+x"));
            QCOMPARE(segments[0].tStart, 0.0);
            QCOMPARE(segments[0].tEnd, 1.0);
            QCOMPARE(segments[1].label, QStringLiteral("-x"));
            QCOMPARE(segments[1].tStart, 1.5);
            QCOMPARE(segments[1].tEnd, 2.5);
        }
        const Run units = cli({"units", "--db", lab, "--format", "json"});
        QCOMPARE(QJsonDocument::fromJson(units.out.toUtf8()).array().size(), 1);
    }

    void exportThenImportGivesTheSameCsvByteForByte()
    {
        const QString lab = db("round.sqlite");
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "U-1", "--preset", "consumer", "--duration", "4s"}).code, 0);
        const QString a = m_dir.filePath(QStringLiteral("a.csv")), b = m_dir.filePath(QStringLiteral("b.csv"));
        const Run exported = cli({"export", "--db", lab, "--recording", "1", "-o", a});
        QCOMPARE(exported.code, 0);
        const Run imported = cli({"import", "--db", lab, "--unit", "U-2", a});
        QCOMPARE(imported.code, 0);
        QCOMPARE(imported.lastLine(), QStringLiteral("2"));
        QCOMPARE(cli({"export", "--db", lab, "--recording", "2", "-o", b}).code, 0);
        QCOMPARE(contents(a), contents(b));
        QVERIFY(contents(a).startsWith("t [s],acc_x [m/s^2]"));
    }

    void aPlainSimulateCsvImportsWithoutUnits()
    {
        const QString lab = db("plain.sqlite");
        const QString csv = m_dir.filePath(QStringLiteral("plain.csv"));
        QCOMPARE(cli({"simulate", "--duration", "2s", "-o", csv}).code, 0);
        const Run r = cli({"import", "--db", lab, "--unit", "U-9", csv});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.lastLine(), QStringLiteral("1"));
        const QJsonObject rec = QJsonDocument::fromJson(cli({"recordings", "--db", lab, "--format", "json"}).out.toUtf8())
                                    .array()[0].toObject();
        QCOMPARE(rec.value(QStringLiteral("samples")).toInt(), 200);
        QCOMPARE(rec.value(QStringLiteral("rate")).toDouble(), 100.0);
        QCOMPARE(rec.value(QStringLiteral("source")).toString(), QStringLiteral("import"));
    }

    void everyListedColumnIsInTheHelpAndTheReverse()
    {
        const QString lab = db("columns.sqlite");
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "C-1", "--duration", "1s"}).code, 0);
        {
            QString error;
            QVERIFY2(imulab::test::putRecordingsInNewSession(lab, QStringLiteral("C-1"), &error), qPrintable(error));
        }
        for (const char *listing : {"units", "sessions", "recordings"}) {
            // "Columns: id, rate (Hz), steps (CSV: ...; JSON: ...)." names each column once, with notes in brackets.
            const QString help = cli({"help", listing}).out;
            const qsizetype at = help.indexOf(QLatin1String("\nColumns: "));
            QVERIFY2(at >= 0, listing);
            QString line = help.mid(at + 10, help.indexOf(QLatin1Char('\n'), at + 1) - at - 10);
            QVERIFY2(line.endsWith(QLatin1Char('.')), qPrintable(line));
            line.chop(1);
            line.remove(QRegularExpression(QStringLiteral(R"( \([^)]*\))")));
            const QStringList named = line.split(QStringLiteral(", "));

            const Run csv = cli({listing, "--db", lab});
            QCOMPARE(csv.code, 0);
            QCOMPARE(csv.out.section(QStringLiteral("\r\n"), 0, 0).split(QLatin1Char(',')), named);
            const Run json = cli({listing, "--db", lab, "--format", "json"});
            const QJsonArray rows = QJsonDocument::fromJson(json.out.toUtf8()).array();
            QCOMPARE(rows.size(), 1);
            QStringList keys = rows[0].toObject().keys(), sorted = named;
            sorted.sort();
            QCOMPARE(keys, sorted);
        }
    }

    void aSessionExportedFromOneLabImportsIntoAnother()
    {
        const QString labA = db("lab-a.sqlite"), labB = db("lab-b.sqlite");
        QCOMPARE(cli({"simulate", "--db", labA, "--unit", "S-1", "--duration", "2s"}).code, 0);
        {
            QString error;
            QVERIFY2(imulab::test::putRecordingsInNewSession(labA, QStringLiteral("S-1"), &error), qPrintable(error));
        }
        QCOMPARE(cli({"simulate", "--db", labB, "--unit", "OTHER", "--duration", "1s"}).code, 0);
        const QString carrier = m_dir.filePath(QStringLiteral("s.imulab"));
        const Run exported = cli({"export", "--db", labA, "--session", "1", "-o", carrier});
        QCOMPARE(exported.code, 0);
        const Run imported = cli({"import", "--db", labB, carrier});
        QVERIFY2(imported.code == 0, qPrintable(imported.err));
        QCOMPARE(imported.lastLine(), QStringLiteral("2")); // lab B already had recording 1
        const Run sessions = cli({"sessions", "--db", labB, "--unit", "S-1", "--format", "json"});
        const QJsonArray list = QJsonDocument::fromJson(sessions.out.toUtf8()).array();
        QCOMPARE(list.size(), 1);
        QCOMPARE(list[0].toObject().value(QStringLiteral("steps")).toArray().size(), 8);
        const QJsonArray a = QJsonDocument::fromJson(cli({"recordings", "--db", labA, "--format", "json"}).out.toUtf8()).array();
        const QJsonArray b = QJsonDocument::fromJson(cli({"recordings", "--db", labB, "--format", "json"}).out.toUtf8()).array();
        QCOMPARE(b[1].toObject().value(QStringLiteral("content_hash")), a[0].toObject().value(QStringLiteral("content_hash")));
    }

    void recordingsWithSomeOfTheChannelsWorkOnEveryPath()
    {
        // The paper analyses accelerometer outputs only: an accelerometer-only six-position file goes
        // in, is listed with its channels, analysed, calibrated, exported and carried to another lab
        // as it is, with no invented gyro columns.
        const QString lab = db("partial.sqlite"), six = m_dir.filePath(QStringLiteral("six.csv"));
        QCOMPARE(cli({"simulate", "--sequence", "+x:20s,-x:20s,+y:20s,-y:20s,+z:20s,-z:20s", "--transition", "5s", "-o", six}).code, 0);
        const QList<QByteArray> lines = contents(six).split('\n');
        const QList<QByteArray> head = lines[0].split(',');
        const int cols[] = {int(head.indexOf("t")), int(head.indexOf("acc_x")), int(head.indexOf("acc_y")), int(head.indexOf("acc_z"))};
        QByteArray accOnly;
        for (const QByteArray &line : lines) {
            if (line.isEmpty())
                continue;
            const QList<QByteArray> f = line.split(',');
            accOnly += f[cols[0]] + ',' + f[cols[1]] + ',' + f[cols[2]] + ',' + f[cols[3]] + '\n';
        }
        const QString accCsv = m_dir.filePath(QStringLiteral("six-acc.csv"));
        QFile out(accCsv);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(accOnly);
        out.close();

        const Run imported = cli({"import", "--db", lab, "--unit", "ACC-1", accCsv});
        QVERIFY2(imported.code == 0, qPrintable(imported.err));
        const QString id = imported.lastLine();
        const QJsonObject rec = QJsonDocument::fromJson(cli({"recordings", "--db", lab, "--format", "json"}).out.toUtf8())
                                    .array()[0].toObject();
        QCOMPARE(rec.value(QStringLiteral("channels")).toString(), QStringLiteral("acc_x acc_y acc_z"));

        const Run allan = cli({"allan", "--db", lab, "--recording", id, "--taus", "octave"});
        QVERIFY2(allan.code == 0, qPrintable(allan.err));
        QVERIFY(allan.out.contains(QLatin1String("\nacc_z,")) && !allan.out.contains(QLatin1String("gyro")));
        const Run gyro = cli({"allan", "--db", lab, "--recording", id, "--columns", "gyro_x"});
        QCOMPARE(gyro.code, 1);
        QVERIFY2(gyro.err.contains(QLatin1String("gyro_x")) && gyro.errLines() == 1, qPrintable(gyro.err));

        const Run cal = cli({"calibrate", "--db", lab, "--recording", id, "--format", "json"});
        QVERIFY2(cal.code == 0, qPrintable(cal.err));
        QVERIFY(QJsonDocument::fromJson(cal.out.toUtf8()).object().contains(QStringLiteral("bias")));

        const QString csv = m_dir.filePath(QStringLiteral("partial-out.csv"));
        QCOMPARE(cli({"export", "--db", lab, "--recording", id, "-o", csv}).code, 0);
        QCOMPARE(contents(csv).split('\n')[0].trimmed(), QByteArray("t [s],acc_x [m/s^2],acc_y [m/s^2],acc_z [m/s^2],counter"));

        // Carried to another lab in a session file: the same channels and content.
        {
            QString error;
            QVERIFY2(imulab::test::putRecordingsInNewSession(lab, QStringLiteral("ACC-1"), &error), qPrintable(error));
        }
        const QString carrier = m_dir.filePath(QStringLiteral("partial.imulab")), other = db("partial-b.sqlite");
        QCOMPARE(cli({"export", "--db", lab, "--session", "1", "-o", carrier}).code, 0);
        QCOMPARE(cli({"import", "--db", other, carrier}).code, 0);
        const QJsonObject moved = QJsonDocument::fromJson(cli({"recordings", "--db", other, "--format", "json"}).out.toUtf8())
                                      .array()[0].toObject();
        QCOMPARE(moved.value(QStringLiteral("channels")).toString(), QStringLiteral("acc_x acc_y acc_z"));
        QCOMPARE(moved.value(QStringLiteral("content_hash")), rec.value(QStringLiteral("content_hash")));
    }

    void dbInfoCheckAndMigrateReportOnTheFile()
    {
        const QString lab = db("info.sqlite");
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "I-1", "--duration", "2s"}).code, 0);
        const Run info = cli({"db", "info", "--db", lab, "--format", "json"});
        QCOMPARE(info.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).array()[0].toObject();
        QCOMPARE(o.value(QStringLiteral("schema_version")).toInt(), imulab::store::currentSchemaVersion());
        QCOMPARE(o.value(QStringLiteral("recordings")).toInt(), 1);
        QCOMPARE(o.value(QStringLiteral("chunks")).toInt(), 2);
        QVERIFY(o.value(QStringLiteral("bytes")).toDouble() > 0);
        const Run check = cli({"db", "check", "--db", lab});
        QCOMPARE(check.code, 0);
        QVERIFY(check.out.contains(QLatin1String("integrity ok")));
        const Run migrate = cli({"db", "migrate", "--db", lab});
        QCOMPARE(migrate.code, 0);
        QVERIFY(migrate.err.contains(QLatin1String("already at schema version")));

        // Damage one chunk behind the store's back: check finds it and says which.
        {
            auto raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("raw"));
            raw.setDatabaseName(lab);
            QVERIFY(raw.open());
            imulab::store::Statement drop(raw, QStringLiteral("DROP TRIGGER chunks_immutable"));
            QVERIFY(drop.exec());
            imulab::store::Statement flip(raw, QStringLiteral("UPDATE chunks SET data = zeroblob(length(data)) WHERE seq = 1"));
            QVERIFY(flip.exec());
            raw.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw"));
        const Run damaged = cli({"db", "check", "--db", lab});
        QCOMPARE(damaged.code, 1);
        QCOMPARE(damaged.err.count(QLatin1Char('\n')), 1);
        QVERIFY2(damaged.err.contains(QLatin1String("(chunk 1) do not match")), qPrintable(damaged.err));
    }

    void aNewerFileIsRefusedByEveryCommand()
    {
        const QString lab = db("newer.sqlite");
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "N-1", "--duration", "1s"}).code, 0);
        {
            auto raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("raw2"));
            raw.setDatabaseName(lab);
            QVERIFY(raw.open());
            imulab::store::Statement bump(raw, QStringLiteral("PRAGMA user_version = 99"));
            QVERIFY(bump.exec());
            raw.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw2"));
        for (const QStringList &args : {QStringList{"db", "migrate", "--db", lab}, QStringList{"recordings", "--db", lab},
                                        QStringList{"simulate", "--db", lab, "--unit", "N-1"}}) {
            const Run r = cli(args);
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.contains(QLatin1String("newer imulab")), qPrintable(r.err));
            QVERIFY(r.out.isEmpty());
        }
    }

    void withoutDbTheAppsDatabaseIsUsed()
    {
        const QString expected = scratchDataHome() + QStringLiteral("/imulab/imulab/imulab.sqlite");
        QVERIFY(!QFile::exists(expected));
        QCOMPARE(cli({"simulate", "--unit", "D-1", "--duration", "1s"}).code, 0);
        QVERIFY2(QFile::exists(expected), qPrintable(expected));
        QCOMPARE(cli({"recordings"}).out.trimmed().split(QStringLiteral("\r\n")).size(), 2);
    }

    void wrongCommandLinesExitTwoWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("db without action") << QStringList{"db"};
        QTest::newRow("db bad action") << QStringList{"db", "frobnicate"};
        QTest::newRow("bad format") << QStringList{"units", "--format", "xml"};
        QTest::newRow("bad status") << QStringList{"recordings", "--status", "done"};
        QTest::newRow("bad session id") << QStringList{"recordings", "--session", "x"};
        QTest::newRow("export without target") << QStringList{"export", "-o", "x.csv"};
        QTest::newRow("export without -o") << QStringList{"export", "--recording", "1"};
        QTest::newRow("export both") << QStringList{"export", "--recording", "1", "--session", "1", "-o", "x"};
        QTest::newRow("import nothing") << QStringList{"import", "--unit", "X"};
        QTest::newRow("simulate db without unit") << QStringList{"simulate", "--db", "x.sqlite"};
        QTest::newRow("simulate unit and -o") << QStringList{"simulate", "--unit", "X", "-o", "x.csv"};
    }
    void wrongCommandLinesExitTwoWithOneLine()
    {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        QVERIFY(r.out.isEmpty());
    }

    void failuresExitOneWithOneLine()
    {
        const QString lab = db("fail.sqlite");
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "F-1", "--duration", "1s"}).code, 0);
        const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("t,acc_x\n0,1\n");
        }
        for (const QStringList &args : {QStringList{"export", "--db", lab, "--recording", "7", "-o", m_dir.filePath("x.csv")},
                                        QStringList{"import", "--db", lab, "--unit", "F-1", bad},
                                        QStringList{"import", "--db", lab, "--unit", "F-1", m_dir.filePath("missing.csv")},
                                        QStringList{"db", "info", "--db", m_dir.filePath("missing.sqlite")}}) {
            const Run r = cli(args);
            QCOMPARE(r.code, 1);
            QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
            QVERIFY(r.out.isEmpty());
        }
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("missing.sqlite"))));
    }
};

QTEST_GUILESS_MAIN(TestCliStore)
#include "tst_cli_store.moc"
