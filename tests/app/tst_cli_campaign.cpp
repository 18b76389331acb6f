// imulab-cli campaign, as the real binary: new prints the session id last, show lists the steps in
// CSV and JSON, step moves them with the rules (reasons), run takes a quick campaign through every
// step on the virtual IMU and then the comparison, which gives the damaged unit's verdict.
#include "TestSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

using Run = imulab::test::CliRun;

class TestCliCampaign : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    Run cli(QStringList args, const char *db = "lab.sqlite")
    {
        QProcessEnvironment env;
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("home")));
        args << QStringLiteral("--db") << m_dir.filePath(QLatin1String(db));
        return imulab::test::runCli(args, env);
    }
    QJsonObject show(const QString &id, const char *db = "lab.sqlite")
    {
        const Run r = cli({"campaign", "show", id, "--format", "json"}, db);
        if (r.code != 0)
            qWarning() << r.err;
        return QJsonDocument::fromJson(r.out.toUtf8()).object();
    }

private Q_SLOTS:
    void newMakesTheUnitAndTheCampaignAndPrintsItsId()
    {
        const Run r = cli({"campaign", "new", "--unit", "AIS-7", "--template", "paper"}, "new.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(r.lastLine(), QStringLiteral("1"));
        QVERIFY2(r.err.contains(QStringLiteral("added unit AIS-7")), qPrintable(r.err));
        const QJsonObject o = show(QStringLiteral("1"), "new.sqlite");
        QCOMPARE(o.value(QStringLiteral("unit")).toString(), QStringLiteral("AIS-7"));
        QCOMPARE(o.value(QStringLiteral("template")).toString(), QStringLiteral("paper"));
        const QJsonArray steps = o.value(QStringLiteral("steps")).toArray();
        QCOMPARE(steps.size(), 8);
        QCOMPARE(steps[3].toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("vibration"));
        QCOMPARE(steps[3].toObject().value(QStringLiteral("planned_s")).toDouble(), 18 * 3600.0);
        QCOMPARE(o.value(QStringLiteral("next_step")).toInt(), 1);
        // A second campaign of the same unit does not add it again.
        const Run again = cli({"campaign", "new", "--unit", "AIS-7", "--template", "quick"}, "new.sqlite");
        QCOMPARE(again.code, 0);
        QCOMPARE(again.lastLine(), QStringLiteral("2"));
        QVERIFY(!again.err.contains(QStringLiteral("added unit")));
        const Run list = cli({"campaign", "list", "--unit", "AIS-7"}, "new.sqlite");
        QCOMPARE(list.code, 0);
        QCOMPARE(list.out.trimmed().split(QLatin1Char('\n')).size(), 3); // header and two campaigns
        QVERIFY(list.out.contains(QStringLiteral("0/8 steps")));
    }

    void stepFollowsTheRules()
    {
        const QString id = cli({"campaign", "new", "--unit", "U2", "--template", "quick"}, "rules.sqlite").lastLine();
        Run r = cli({"campaign", "step", id, "3", "skip"}, "rules.sqlite");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("reason")), qPrintable(r.err));
        r = cli({"campaign", "step", id, "5", "start"}, "rules.sqlite");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("vibration")), qPrintable(r.err));
        r = cli({"campaign", "step", id, "3", "skip", "--reason", "no shaker this week"}, "rules.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"campaign", "step", id, "1", "start"}, "rules.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"campaign", "step", id, "1", "done"}, "rules.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("2/8 steps")), qPrintable(r.err));
        QCOMPARE(cli({"campaign", "step", id, "1", "explode"}, "rules.sqlite").code, 2);
        QCOMPARE(cli({"campaign", "step", id, "x", "start"}, "rules.sqlite").code, 2);
        QCOMPARE(cli({"campaign", "fly"}, "rules.sqlite").code, 2);
        const QJsonArray steps = show(id, "rules.sqlite").value(QStringLiteral("steps")).toArray();
        QCOMPARE(steps[2].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("skipped"));
        QCOMPARE(steps[2].toObject().value(QStringLiteral("reason")).toString(), QStringLiteral("no shaker this week"));
        QCOMPARE(steps[0].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("done"));
    }

    void aCustomCampaignIsEditedBeforeItsStepsStart()
    {
        const QString id = cli({"campaign", "new", "--unit", "U3", "--template", "quick"}, "custom.sqlite").lastLine();
        Run r = cli({"campaign", "edit", id, "add", "7", "static_allan_after"}, "custom.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("9 steps")), qPrintable(r.err));
        r = cli({"campaign", "edit", id, "move", "3", "1"}, "custom.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"campaign", "edit", id, "remove", "9"}, "custom.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(cli({"campaign", "edit", id, "add", "2", "coffee"}, "custom.sqlite").code, 2);
        // A typo or a value out of range is refused with what is wrong, and nothing is stored.
        r = cli({"campaign", "step", id, "3", "set", "--param", "duration=3600"}, "custom.sqlite");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("no parameter 'duration'")), qPrintable(r.err));
        r = cli({"campaign", "step", id, "3", "set", "--param", "rate_hz=0", "--param", "face=up"}, "custom.sqlite");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("rate_hz = 0 Hz")) && r.err.contains(QStringLiteral("face = 'up'")), qPrintable(r.err));
        r = cli({"campaign", "step", id, "3", "set", "--param", "duration_s=3600", "--param", "face=\"-z\""}, "custom.sqlite");
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("1 h 1 min")), qPrintable(r.err)); // 1 min warm-up + 1 h
        QJsonArray steps = show(id, "custom.sqlite").value(QStringLiteral("steps")).toArray();
        QStringList kinds;
        for (const auto &v : steps)
            kinds << v.toObject().value(QStringLiteral("kind")).toString();
        QCOMPARE(kinds, (QStringList{"signal_tests", "six_position", "static_allan", "vibration", "six_position_after",
                                     "static_allan_after", "static_allan_after", "signal_tests_after"}));
        const QJsonObject plan = steps[2].toObject().value(QStringLiteral("parameters")).toObject();
        QCOMPARE(plan.value(QStringLiteral("duration_s")).toDouble(), 3600.0);
        QCOMPARE(plan.value(QStringLiteral("face")).toString(), QStringLiteral("-z"));
        // Once a step has started it neither moves nor changes.
        QCOMPARE(cli({"campaign", "step", id, "1", "start"}, "custom.sqlite").code, 0);
        QCOMPARE(cli({"campaign", "edit", id, "move", "1", "2"}, "custom.sqlite").code, 1);
        r = cli({"campaign", "step", id, "1", "set", "--param", "duration_s=1"}, "custom.sqlite");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("started")), qPrintable(r.err));
    }

    void runTakesAQuickCampaignThroughEveryStep()
    {
        const QString id = cli({"campaign", "new", "--unit", "VIRT-1", "--template", "quick"}).lastLine();
        const Run r = cli({"campaign", "run", id, "--sim", "paper", "--seed", "3", "--time-factor", "0"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(r.lastLine(), id);
        QVERIFY2(r.err.contains(QStringLiteral("verdict: degraded: bias spread")), qPrintable(r.err));
        const QJsonObject o = show(id);
        const QJsonArray steps = o.value(QStringLiteral("steps")).toArray();
        QCOMPARE(steps.size(), 8);
        for (int i = 0; i < 8; ++i) {
            const QJsonObject s = steps[i].toObject();
            QVERIFY2(s.value(QStringLiteral("status")).toString() == QLatin1String("done"), qPrintable(s.value(QStringLiteral("kind")).toString()));
            const QString kind = s.value(QStringLiteral("kind")).toString();
            if (kind != QLatin1String("vibration") && kind != QLatin1String("comparison"))
                QVERIFY2(!s.value(QStringLiteral("recordings")).toArray().isEmpty(), qPrintable(kind));
            if (kind.startsWith(QLatin1String("six_position")) || kind.startsWith(QLatin1String("static_allan")))
                QVERIFY2(s.value(QStringLiteral("results")).toArray().size() == 1, qPrintable(kind));
        }
        // 3 runs × 3 axes, each with the reference accelerometer's record beside the unit's.
        QCOMPARE(steps[2].toObject().value(QStringLiteral("recordings")).toArray().size(), 18);
        QCOMPARE(steps[2].toObject().value(QStringLiteral("state")).toObject().value(QStringLiteral("run_references")).toObject().size(), 9);
        // Each signal-test run is measured: one signal_test result per run, before and after.
        for (int i : {2, 6}) {
            const QJsonArray results = steps[i].toObject().value(QStringLiteral("results")).toArray();
            QCOMPARE(results.size(), 9);
            for (const auto &v : results)
                QCOMPARE(v.toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("signal_test"));
        }
        QCOMPARE(steps[3].toObject().value(QStringLiteral("state")).toObject().value(QStringLiteral("credited_s")).toDouble(),
                 3 * (60.0 + 300.0 + 60.0));
        const QJsonArray verdict = steps[7].toObject().value(QStringLiteral("results")).toArray();
        QCOMPARE(verdict.size(), 1);
        QCOMPARE(verdict[0].toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("comparison"));
        // Run again: nothing left to run, the same answer.
        const Run again = cli({"campaign", "run", id, "--sim", "paper", "--time-factor", "0"});
        QCOMPARE(again.code, 0);
        QCOMPARE(again.lastLine(), id);
        QVERIFY(!again.err.contains(QStringLiteral("step 1:")));
        QCOMPARE(cli({"campaign", "run", id}).code, 2); // no --sim
        QCOMPARE(cli({"campaign", "run", id, "--sim", "paper", "--time-factor", "-1"}).code, 2);
        QCOMPARE(cli({"campaign", "show", "999"}).code, 1);
    }

    void anInterruptedStaticRecordingWaitsForContinueOrRestart()
    {
        // A run stopped (SIGTERM, as a shutdown does) in the middle of the static recording.
        const QString id = cli({"campaign", "new", "--unit", "VIRT-2", "--template", "quick"}).lastLine();
        QVERIFY(cli({"campaign", "step", id, "1", "skip", "--reason", "calibrated last week"}).code == 0);
        QProcess run;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("home")));
        run.setProcessEnvironment(env);
        run.start(QStringLiteral(IMULAB_CLI_PATH), {"campaign", "run", id, "--sim", "paper", "--time-factor", "40", "--db",
                                                    m_dir.filePath(QStringLiteral("lab.sqlite"))});
        QString err;
        QTRY_VERIFY_WITH_TIMEOUT((err += QString::fromUtf8(run.readAllStandardError())).contains(QLatin1String("static recording")),
                                 60000);
        QTest::qWait(3000); // some of the recording is kept
        run.terminate();
        QVERIFY(run.waitForFinished(30000));
        QCOMPARE(show(id).value(QStringLiteral("steps")).toArray()[1].toObject().value(QStringLiteral("status")).toString(),
                 QStringLiteral("running"));

        // Nothing runs on until the choice is made; the message names both commands.
        const Run refused = cli({"campaign", "run", id, "--sim", "paper", "--time-factor", "0"});
        QCOMPARE(refused.code, 1);
        QVERIFY2(refused.err.contains(QStringLiteral("interrupted")) &&
                     refused.err.contains(QStringLiteral("campaign step %1 2 continue").arg(id)) &&
                     refused.err.contains(QStringLiteral("restart --reason")),
                 qPrintable(refused.err));
        QCOMPARE(cli({"campaign", "step", id, "2", "restart"}).code, 1); // a restart needs a reason
        const Run chosen = cli({"campaign", "step", id, "2", "continue"});
        QVERIFY2(chosen.code == 0 && chosen.err.contains(QStringLiteral("still to record")), qPrintable(chosen.err));
        QCOMPARE(cli({"campaign", "step", id, "2", "continue"}).code, 1); // nothing left to choose

        const Run done = cli({"campaign", "run", id, "--sim", "paper", "--time-factor", "0"});
        QVERIFY2(done.code == 0, qPrintable(done.err));
        const QJsonObject step = show(id).value(QStringLiteral("steps")).toArray()[1].toObject();
        QCOMPARE(step.value(QStringLiteral("status")).toString(), QStringLiteral("done"));
        QCOMPARE(step.value(QStringLiteral("recordings")).toArray().size(), 2);
        QCOMPARE(step.value(QStringLiteral("results")).toArray().size(), 1);
    }
};

QTEST_GUILESS_MAIN(TestCliCampaign)
#include "tst_cli_campaign.moc"
