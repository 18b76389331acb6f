// imulab-cli vibration event and status, as the real binary on a quick campaign: the events of a
// section over several runs (an undertest abort, an overtest that waits for a decision), refused
// events with clear errors and no row stored, the status JSON keys and credited times exact to the
// second, and the vibration step done when every section is credited.
#include "TestSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

using Run = imulab::test::CliRun;

class TestCliVibrationSchedule : public QObject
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
    /// `vibration event` on x at 08:00 UTC + `seconds`.
    Run event(const char *section, const char *type, int seconds, QStringList more = {})
    {
        const QString at = QDateTime(QDate(2026, 12, 21), QTime(8, 0), Qt::UTC).addSecs(seconds).toString(Qt::ISODate);
        QStringList args{"vibration", "event", "--session", m_session, "--axis", "x", "--section", section, "--type", type, "--at", at};
        return cli(args + more);
    }
    QJsonObject status()
    {
        const Run r = cli({"vibration", "status", "--session", m_session, "--format", "json"});
        if (r.code != 0)
            qWarning() << r.err;
        return QJsonDocument::fromJson(r.out.toUtf8()).object();
    }
    static QJsonObject section(const QJsonObject &status, int index)
    {
        return status.value(QStringLiteral("sections")).toArray()[index].toObject();
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_session = cli({"campaign", "new", "--unit", "SHAKE-1", "--template", "quick"}).lastLine();
        QVERIFY(!m_session.isEmpty());
        for (const char *n : {"1", "2", "3"})
            QCOMPARE(cli({"campaign", "step", m_session, n, "skip", "--reason", "done on the other bench"}).code, 0);
    }

    void aSectionOverSeveralRunsIsCreditedOnlyAtFullLevel()
    {
        QCOMPARE(event("functional-2", "pause", 0).code, 1); // the step has not started: its first event is a start
        QCOMPARE(event("functional-1", "start", 0).code, 0);
        QCOMPARE(event("functional-1", "complete", 60).code, 0);
        // Endurance: a ramp, an undertest (power loss) and a second run.
        QCOMPARE(event("endurance", "start", 120, {"--level-db", "-6"}).code, 0);
        QCOMPARE(event("endurance", "level", 130, {"--level-db", "0"}).code, 0);
        const Run cut = event("endurance", "abort", 230, {"--reason", "power-loss", "--text", "mains dropped"});
        QVERIFY2(cut.code == 0 && cut.err.contains(QStringLiteral("100 s credited")), qPrintable(cut.err));
        QJsonObject s = status();
        QCOMPARE(section(s, 1).value(QStringLiteral("credited_s")).toDouble(), 100.0);
        QCOMPARE(section(s, 1).value(QStringLiteral("status")).toString(), QStringLiteral("interrupted"));
        QCOMPARE(event("endurance", "start", 300).code, 0);
        // An overtest: everything waits for a decision.
        QCOMPARE(event("endurance", "abort", 350, {"--reason", "abort-limit", "--level-db", "6.5"}).code, 0);
        s = status();
        QCOMPARE(s.value(QStringLiteral("pending_decision")).toString(), QStringLiteral("x endurance"));
        const Run refused = event("endurance", "start", 400);
        QVERIFY2(refused.code == 1 && refused.err.contains(QStringLiteral("waits for a decision")), qPrintable(refused.err));
        QCOMPARE(event("endurance", "decision", 400, {"--text", "continue: inspected, no damage"}).code, 0);
        QVERIFY(status().value(QStringLiteral("pending_decision")).isNull());
        QCOMPARE(event("endurance", "start", 410).code, 0);
        // Out of order, unknown words: refused, nothing stored.
        const Run early = event("endurance", "pause", 100);
        QVERIFY2(early.code == 1 && early.err.contains(QStringLiteral("earlier than the last one")), qPrintable(early.err));
        QCOMPARE(event("endurance", "abort", 420, {"--reason", "gremlins"}).code, 2);
        QCOMPARE(cli({"vibration", "event", "--session", m_session, "--axis", "w", "--section", "endurance", "--type", "note"}).code, 2);
        QCOMPARE(event("endurance", "complete", 560).code, 0);
        s = status();
        const QJsonObject endurance = section(s, 1);
        QCOMPARE(endurance.value(QStringLiteral("axis")).toString(), QStringLiteral("x"));
        QCOMPARE(endurance.value(QStringLiteral("section")).toString(), QStringLiteral("endurance"));
        QCOMPARE(endurance.value(QStringLiteral("planned_s")).toDouble(), 300.0);
        QCOMPARE(endurance.value(QStringLiteral("credited_s")).toDouble(), 100.0 + 50.0 + 150.0);
        QCOMPARE(endurance.value(QStringLiteral("remaining_s")).toDouble(), 0.0);
        QCOMPARE(endurance.value(QStringLiteral("status")).toString(), QStringLiteral("complete"));
        QCOMPARE(endurance.value(QStringLiteral("runs")).toInt(), 3);
        QCOMPARE(s.value(QStringLiteral("credited_s")).toDouble(), 360.0);
        const QJsonArray axes = s.value(QStringLiteral("axes")).toArray();
        QCOMPARE(axes.size(), 3);
        QCOMPARE(axes[0].toObject().value(QStringLiteral("axis")).toString(), QStringLiteral("x"));
        QCOMPARE(axes[0].toObject().value(QStringLiteral("imu_axis")).toString(), QStringLiteral("+x"));
        QCOMPARE(axes[0].toObject().value(QStringLiteral("credited_s")).toDouble(), 360.0);
        QCOMPARE(axes[0].toObject().value(QStringLiteral("remaining_s")).toDouble(), 60.0);
        QCOMPARE(axes[1].toObject().value(QStringLiteral("credited_s")).toDouble(), 0.0);
        QCOMPARE(s.value(QStringLiteral("remaining_s")).toDouble(), 3 * (60.0 + 300.0 + 60.0) - 360.0);
        QVERIFY(s.value(QStringLiteral("eta")).isString());
        // The campaign sees the credited endurance.
        const Run list = cli({"campaign", "list"});
        QVERIFY2(list.out.contains(QStringLiteral("vibration x functional")), qPrintable(list.out));
    }

    void everySectionCreditedMakesTheStepDone()
    {
        int t = 600;
        for (const char *axis : {"x", "y", "z"})
            for (const auto &[sec, seconds] : {std::pair{"functional-1", 60}, {"endurance", 300}, {"functional-2", 60}}) {
                if (QLatin1String(axis) == QLatin1String("x") && QLatin1String(sec) != QLatin1String("functional-2"))
                    continue; // done above
                const QString at0 = QDateTime(QDate(2026, 12, 21), QTime(8, 0), Qt::UTC).addSecs(t).toString(Qt::ISODate);
                const QString at1 = QDateTime(QDate(2026, 12, 21), QTime(8, 0), Qt::UTC).addSecs(t + seconds).toString(Qt::ISODate);
                QCOMPARE(cli({"vibration", "event", "--session", m_session, "--axis", axis, "--section", sec, "--type", "start", "--at", at0}).code, 0);
                const Run done = cli({"vibration", "event", "--session", m_session, "--axis", axis, "--section", sec, "--type", "complete", "--at", at1});
                QVERIFY2(done.code == 0, qPrintable(done.err));
                t += seconds + 60;
            }
        const QJsonObject s = status();
        QCOMPARE(s.value(QStringLiteral("remaining_s")).toDouble(), 0.0);
        QVERIFY(s.value(QStringLiteral("eta")).isNull());
        const Run show = cli({"campaign", "show", m_session, "--format", "json"});
        const QJsonArray steps = QJsonDocument::fromJson(show.out.toUtf8()).object().value(QStringLiteral("steps")).toArray();
        QCOMPARE(steps[3].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("done"));
        QCOMPARE(steps[3].toObject().value(QStringLiteral("state")).toObject().value(QStringLiteral("credited_s")).toDouble(), 1260.0);
    }
};

QTEST_GUILESS_MAIN(TestCliVibrationSchedule)
#include "tst_cli_vibration_schedule.moc"
