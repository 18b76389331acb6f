// imulab-cli vibration import, as the real binary on a quick campaign (functional 60 s, endurance
// 300 s per axis): a controller's log with bad rows is refused whole, each bad row named by its line,
// and nothing is stored; a good one (quoted text, an axis alone, an undertest abort, a ramp) becomes
// the same events the event command logs, credited exact to the second; a log that contradicts what
// is already logged is refused.
#include "TestSupport.h"

#include "store/Database.h"
#include "store/VibrationEventRepository.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

using Run = imulab::test::CliRun;

class TestCliVibrationImport : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_session;

    Run cli(QStringList args)
    {
        QProcessEnvironment env;
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("home")));
        args << QStringLiteral("--db") << m_dir.filePath(QStringLiteral("lab.sqlite"));
        return imulab::test::runCli(args, env);
    }
    Run import(const QByteArray &csv)
    {
        const QString path = m_dir.filePath(QStringLiteral("log.csv"));
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(csv) != csv.size())
            qFatal("cannot write the log");
        f.close();
        return cli({"vibration", "import", "--session", m_session, path, "--operator", "bench-2"});
    }
    QJsonObject status()
    {
        const Run r = cli({"vibration", "status", "--session", m_session, "--format", "json"});
        return QJsonDocument::fromJson(r.out.toUtf8()).object();
    }
    QJsonObject section(int index) { return status().value(QStringLiteral("sections")).toArray()[index].toObject(); }
    /// Every vibration event stored in the lab file, read with the store itself.
    std::vector<imulab::store::VibrationEventRow> stored()
    {
        QString e;
        imulab::store::OpenOptions o;
        o.create = false;
        const auto c = imulab::store::Connection::open(m_dir.filePath(QStringLiteral("lab.sqlite")), o, &e);
        if (!c)
            return {};
        std::vector<imulab::store::VibrationEventRow> all;
        for (qint64 step = 1; step <= 16; ++step)
            for (auto &row : imulab::store::VibrationEventRepository(*c, QStringLiteral("test")).forStep(step))
                all.push_back(row);
        return all;
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_session = cli({"campaign", "new", "--unit", "SHAKE-2", "--template", "quick"}).lastLine();
        QVERIFY(!m_session.isEmpty());
        for (const char *n : {"1", "2", "3"})
            QCOMPARE(cli({"campaign", "step", m_session, n, "skip", "--reason", "done on the other bench"}).code, 0);
    }

    /// `vibration profile --session`'s sections: name, g rms and section duration per profile.
    QJsonArray stepProfiles()
    {
        const Run r = cli({"vibration", "profile", "--session", m_session, "--format", "json"});
        return QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("profiles")).toArray();
    }

    void aStepKeepsItsOwnProfileUntilItsFirstEvent()
    {
        // The quick template names the paper's preset: its two profiles, sweeps per section from the plan.
        QJsonArray profiles = stepProfiles();
        QCOMPARE(profiles.size(), 2);
        QCOMPARE(profiles[0].toObject().value(QStringLiteral("profile")).toString(), QStringLiteral("paper-functional"));
        QCOMPARE(profiles[0].toObject().value(QStringLiteral("section_duration_s")).toDouble(), 60.0);
        QCOMPARE(profiles[1].toObject().value(QStringLiteral("profile")).toString(), QStringLiteral("paper-endurance"));
        QCOMPARE(profiles[1].toObject().value(QStringLiteral("section_duration_s")).toDouble(), 300.0);
        // The lab's own endurance profile, kept in the step.
        const char *asd = "20:0.01,80:0.04,350:0.04,2000:0.007";
        const Run alone = cli({"vibration", "profile", "--asd", asd, "--format", "json"});
        const double grms = QJsonDocument::fromJson(alone.out.toUtf8()).object().value(QStringLiteral("grms")).toDouble();
        QVERIFY(grms > 1);
        QCOMPARE(cli({"vibration", "profile", "--session", m_session, "--store", "--asd", asd}).code, 2); // no --section
        QCOMPARE(cli({"vibration", "profile", "--store", "--section", "endurance", "--asd", asd}).code, 2); // no --session
        const Run kept = cli({"vibration", "profile", "--session", m_session, "--store", "--section", "endurance", "--asd", asd});
        QVERIFY2(kept.code == 0, qPrintable(kept.err));
        profiles = stepProfiles();
        QCOMPARE(profiles[1].toObject().value(QStringLiteral("grms")).toDouble(), grms);
        QCOMPARE(profiles[1].toObject().value(QStringLiteral("section_duration_s")).toDouble(), 300.0);
        QCOMPARE(profiles[0].toObject().value(QStringLiteral("profile")).toString(), QStringLiteral("paper-functional"));
        const Run show = cli({"campaign", "show", m_session, "--format", "json"});
        const QJsonObject step = QJsonDocument::fromJson(show.out.toUtf8()).object().value(QStringLiteral("steps")).toArray()[3].toObject();
        QVERIFY2(step.value(QStringLiteral("parameters")).toObject().value(QStringLiteral("profiles")).toObject().contains(QStringLiteral("endurance")),
                 qPrintable(show.out));
        // Back to the paper's endurance profile for the rest of this test.
        QCOMPARE(cli({"vibration", "profile", "--session", m_session, "--store", "--section", "endurance", "--preset", "paper-endurance"}).code, 0);
        QCOMPARE(stepProfiles()[1].toObject().value(QStringLiteral("profile")).toString(), QStringLiteral("paper-endurance"));
    }

    void aLogWithBadRowsIsRefusedWholeWithTheirLines()
    {
        const Run r = import("# controller export\n"
                             "utc,event,section,level_db,reason,text\n"
                             "2026-12-21T08:00:00Z,start,x functional-1,0,,\n"     // 3: good
                             "yesterday,note,x,,,\n"                                // 4: time
                             "2026-12-21T08:00:10Z,wobble,x,,,\n"                   // 5: event
                             "2026-12-21T08:00:20Z,abort,x,,gremlins,\n"            // 6: reason
                             "2026-12-21T08:00:30Z,note,w endurance,,,\n"           // 7: section
                             "2026-12-21T08:00:40Z,level,x,loud,,\n"                // 8: level
                             "2026-12-21T08:00:50Z,note,x,,,\"unclosed\n"           // 9: quote
                             "2026-12-21T08:01:00Z,complete,x functional-1,,,\n"    // 10: good
                             "2026-12-21T07:59:00Z,note,x functional-1,,,early\n"); // 11: before the last
        QCOMPARE(r.code, 1);
        for (int line : {4, 5, 6, 7, 8, 9, 11})
            QVERIFY2(r.err.contains(QStringLiteral("line %1:").arg(line)), qPrintable(QStringLiteral("line %1 in\n%2").arg(line).arg(r.err)));
        for (int line : {3, 10})
            QVERIFY2(!r.err.contains(QStringLiteral("line %1:").arg(line)), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("earlier than the last one")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("nothing was imported")), qPrintable(r.err));
        // Nothing stored: the step has not even started.
        QCOMPARE(section(0).value(QStringLiteral("runs")).toInt(), 0);
        QVERIFY(stored().empty());
        const Run show = cli({"campaign", "show", m_session, "--format", "json"});
        const QJsonArray steps = QJsonDocument::fromJson(show.out.toUtf8()).object().value(QStringLiteral("steps")).toArray();
        QCOMPARE(steps[3].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("pending"));

        const Run noHeader = import("2026-12-21T08:00:00Z,start,x functional-1,0,,\n");
        QCOMPARE(noHeader.code, 1);
        QVERIFY2(noHeader.err.contains(QStringLiteral("line 1: the header must name the columns")), qPrintable(noHeader.err));
        QCOMPARE(import("utc,event,section\n").code, 1); // no events
        QCOMPARE(cli({"vibration", "import", "--session", m_session, m_dir.filePath(QStringLiteral("none.csv"))}).code, 1);
        QCOMPARE(cli({"vibration", "import", "--session", m_session}).code, 2);
    }

    void aGoodLogIsTheSameEventsCreditedToTheSecond()
    {
        // Columns in another order, an operator column, CRLF line ends, quoted text with a comma.
        const Run r = import("event,utc,axis,reason,level_db,text,operator\r\n"
                             "start,2026-12-21T08:00:00Z,x functional-1,,0,,anna\r\n"
                             "complete,2026-12-21T08:01:00Z,x,,,,anna\r\n"
                             "start,2026-12-21T08:02:00Z,x,,-6,ramp,anna\r\n" // x's next section: endurance
                             "level,2026-12-21T08:02:10Z,x,,0,,anna\r\n"
                             "abort,2026-12-21T08:03:50Z,x,control-loss,,\"cable, accelerometer 2\",anna\r\n"
                             "start,2026-12-21T08:10:00Z,x endurance,,,second run,\r\n"
                             "complete,2026-12-21T08:13:20Z,x endurance,,,,\r\n");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("7 event(s) imported")), qPrintable(r.err));
        const QJsonObject f1 = section(0), endurance = section(1);
        QCOMPARE(f1.value(QStringLiteral("credited_s")).toDouble(), 60.0);
        QCOMPARE(f1.value(QStringLiteral("status")).toString(), QStringLiteral("complete"));
        QCOMPARE(endurance.value(QStringLiteral("credited_s")).toDouble(), 100.0 + 200.0); // the ramp is not credited
        QCOMPARE(endurance.value(QStringLiteral("status")).toString(), QStringLiteral("complete"));
        QCOMPARE(endurance.value(QStringLiteral("runs")).toInt(), 2);
        QCOMPARE(endurance.value(QStringLiteral("interruptions")).toInt(), 1);
        const auto rows = stored();
        QCOMPARE(rows.size(), std::size_t(7));
        QCOMPARE(rows[4].type, QStringLiteral("abort"));
        QCOMPARE(rows[4].section, QStringLiteral("endurance")); // "x" alone: the open run's section
        QCOMPARE(rows[4].reason, QStringLiteral("control-loss"));
        QCOMPARE(rows[4].text, QStringLiteral("cable, accelerometer 2"));
        QCOMPARE(rows[4].operatorName, QStringLiteral("anna"));
        QCOMPARE(rows[5].operatorName, QStringLiteral("bench-2")); // an empty operator cell: --operator
        QCOMPARE(rows[2].levelDb.value_or(99), -6.0);
        // The credited time ran on the profile the step has: it is no longer changed.
        const Run late = cli({"vibration", "profile", "--session", m_session, "--store", "--section", "functional", "--preset", "paper-endurance"});
        QVERIFY2(late.code == 1 && late.err.contains(QStringLiteral("no longer changed")), qPrintable(late.err));
    }

    void aLogThatContradictsTheStoredOneIsRefused()
    {
        // x endurance is complete; a log that restarts it, or goes back before its last event, is refused.
        const Run r = import("utc,event,section\n"
                             "2026-12-21T08:20:00Z,start,x functional-2\n"
                             "2026-12-21T08:05:00Z,note,x endurance\n");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("line 3:")) && !r.err.contains(QStringLiteral("line 2:")), qPrintable(r.err));
        QCOMPARE(stored().size(), std::size_t(7));
        QCOMPARE(section(2).value(QStringLiteral("runs")).toInt(), 0); // the good first row was not stored either
    }
};

QTEST_GUILESS_MAIN(TestCliVibrationImport)
#include "tst_cli_vibration_import.moc"
