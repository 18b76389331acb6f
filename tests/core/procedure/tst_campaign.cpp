// The campaign as a state machine on the lab database: the paper's order (an after step before the
// vibration needs a reason), skips and failures with reasons, redo with superseded results, resume
// from another connection, and a cancelled recording that stays visible as interrupted until the
// technician continues it (joined, the gap stated) or restarts it (with a reason).
#include "procedure/Campaign.h"
#include "procedure/VirtualStepRunner.h"
#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using namespace imulab::procedure;
using store::StepStatus;

class TestCampaign : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<store::Connection> m_c;
    QString m_path;

    Campaign make(const QString &templateName)
    {
        QString error;
        const auto id = Campaign::create(*m_c, QStringLiteral("U1"), *campaignTemplate(templateName), QStringLiteral("tech"), &error);
        if (!id)
            qFatal("%s", qPrintable(error));
        return *Campaign::open(*m_c, *id, QStringLiteral("tech"), &error);
    }
    static VirtualRunOptions unpaced()
    {
        VirtualRunOptions o;
        o.timeFactor = 0;
        return o;
    }

private Q_SLOTS:
    void init()
    {
        QString error;
        m_path = m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction()));
        m_c = store::Connection::open(m_path, {}, &error);
        QVERIFY2(m_c, qPrintable(error));
        store::Unit u;
        u.serial = QStringLiteral("U1");
        QVERIFY(store::UnitRepository(*m_c, QStringLiteral("tech")).add(u, &error));
    }

    void thePaperTemplateHoldsThePapersDurations()
    {
        const auto t = campaignTemplate(QStringLiteral("paper"));
        QVERIFY(t);
        QCOMPARE(t->steps.size(), std::size_t(8));
        QCOMPARE(plannedSeconds(t->steps[0].kind, t->steps[0].parameters), 6 * 1200.0 + 5 * 30.0); // 20 min per face
        QCOMPARE(plannedSeconds(t->steps[1].kind, t->steps[1].parameters), 3600.0 + 12 * 3600.0); // 1 h warm-up, 12 h
        QCOMPARE(t->steps[1].parameters.value(QStringLiteral("rate_hz")).toDouble(), 100.0);
        QCOMPARE(t->steps[3].kind, store::StepKind::Vibration);
        QCOMPARE(plannedSeconds(t->steps[3].kind, t->steps[3].parameters), 18 * 3600.0); // 9 runs, 18 h
        QCOMPARE(t->steps[3].parameters.value(QStringLiteral("sections")).toArray().size(), 9);
        // §5.3 per axis: stability at 0.3 and 0.6 g, 6 and 8 Hz; 0.02 g at 1.5 and 2 Hz; the sweeps up
        // and down at 0.3 and 0.6 g: ten runs.
        QCOMPARE(t->steps[2].parameters.value(QStringLiteral("runs")).toArray().size(), 3 * 10);
        QCOMPARE(t->steps.back().kind, store::StepKind::Comparison);
        QVERIFY(!campaignTemplate(QStringLiteral("nonsense")));
    }

    void stepsStartInOrderOrWithAReason()
    {
        Campaign c = make(QStringLiteral("quick"));
        QCOMPARE(c.nextStep(), std::optional<int>(1));
        QString error;
        // The six-position test after vibration, before any vibration: the paper's warning.
        const auto check = c.checkStart(5);
        QCOMPARE(check.verdict, Campaign::StartCheck::Verdict::NeedsReason);
        QVERIFY2(check.why.contains(QStringLiteral("vibration")), qPrintable(check.why));
        QVERIFY(!c.start(5, {}, &error));
        QVERIFY2(error.contains(QStringLiteral("reason")), qPrintable(error));
        QCOMPARE(c.step(5)->status, StepStatus::Pending);
        QVERIFY2(c.start(5, QStringLiteral("fixture check before the shaker slot"), &error), qPrintable(error));
        QCOMPARE(c.step(5)->status, StepStatus::Running);
        QCOMPARE(c.step(5)->reason, QStringLiteral("fixture check before the shaker slot"));
        QCOMPARE(c.session().status, store::SessionStatus::Running);
        // One step at a time.
        QCOMPARE(c.checkStart(1).verdict, Campaign::StartCheck::Verdict::Refused);
        QVERIFY(!c.start(1, QStringLiteral("any"), &error));
        // The reason is in the audit log.
        const auto entries = store::AuditLog(m_c->db(), {}).entries(QStringLiteral("step"), c.step(5)->id);
        QVERIFY(std::any_of(entries.begin(), entries.end(), [](const store::AuditEntry &e) {
            return e.details.value(QStringLiteral("reason")).toString() == QLatin1String("fixture check before the shaker slot");
        }));
        // In order, no reason is asked.
        QVERIFY(c.fail(5, QStringLiteral("wrong fixture"), &error));
        QCOMPARE(c.checkStart(1).verdict, Campaign::StartCheck::Verdict::Allowed);
        QCOMPARE(c.checkStart(2).verdict, Campaign::StartCheck::Verdict::NeedsReason); // step 1 is not done
    }

    void skipsAndFailuresNeedAReason()
    {
        Campaign c = make(QStringLiteral("quick"));
        QString error;
        QVERIFY(!c.skip(3, QStringLiteral("  "), &error));
        QCOMPARE(c.step(3)->status, StepStatus::Pending);
        QVERIFY(c.skip(3, QStringLiteral("no shaker for signal tests this week"), &error));
        QCOMPARE(c.step(3)->status, StepStatus::Skipped);
        QVERIFY(!c.skip(3, QStringLiteral("again"), &error));
        QVERIFY(!c.finish(1, &error)); // not running
        QVERIFY(c.start(1, {}, &error));
        QVERIFY(!c.fail(1, {}, &error));
        QVERIFY(c.finish(1, &error));
        QVERIFY(!c.skip(1, QStringLiteral("changed my mind"), &error)); // a done step is redone, not skipped
        QVERIFY2(error.contains(QStringLiteral("redo")), qPrintable(error));
        QCOMPARE(c.progress().done, 2);
    }

    void aRedoKeepsTheOldResultSuperseded()
    {
        Campaign c = make(QStringLiteral("quick"));
        VirtualStepRunner runner(*m_c, c, unpaced());
        QString error;
        QVERIFY(c.start(1, {}, &error));
        QVERIFY2(runner.run(1, {}, &error), qPrintable(error));
        QCOMPARE(c.step(1)->status, StepStatus::Done);
        const auto first = c.currentResult(1, store::ResultKind::Calibration);
        QVERIFY(first);
        QCOMPARE(c.checkStart(1).verdict, Campaign::StartCheck::Verdict::NeedsReason);
        QVERIFY(!c.start(1, {}, &error));
        QVERIFY(c.start(1, QStringLiteral("the unit was remounted"), &error));
        QVERIFY(c.step(1)->endedAt.isEmpty()); // a new run: no end yet
        QVERIFY2(runner.run(1, {}, &error), qPrintable(error));
        const auto results = c.results(1);
        QCOMPARE(results.size(), std::size_t(2));
        QCOMPARE(results[1].supersedes, std::optional<qint64>(first->id));
        QCOMPARE(results[1].reason, QStringLiteral("the unit was remounted"));
        QCOMPARE(c.currentResult(1, store::ResultKind::Calibration)->id, results[1].id);
        QCOMPARE(c.recordings(1).size(), std::size_t(2)); // both runs' samples stay
    }

    void aReopenedCampaignResumesTheVibrationWhereItStood()
    {
        Campaign c = make(QStringLiteral("quick"));
        QString error;
        for (int p = 1; p <= 3; ++p)
            QVERIFY(c.skip(p, QStringLiteral("not this test"), &error));
        QVERIFY(c.start(4, {}, &error));
        VirtualStepRunner runner(*m_c, c, unpaced());
        // Stopped during the fourth section (y functional): three are credited.
        int calls = 0;
        QVERIFY(!runner.run(4, [&](double, const QString &what) { return !(what.startsWith(QStringLiteral("y")) && ++calls > 5); }, &error));
        QCOMPARE(c.step(4)->status, StepStatus::Running);
        QCOMPARE(currentVibrationSection(*c.step(4)), QStringLiteral("y functional"));
        QVERIFY2(c.summary().contains(QStringLiteral("vibration y functional")), qPrintable(c.summary()));
        // Another connection (the app restarted) finds it there and goes on.
        auto other = store::Connection::open(m_path, {}, &error);
        QVERIFY(other);
        auto reopened = Campaign::open(*other, c.session().id, QStringLiteral("tech"), &error);
        QVERIFY(reopened);
        QCOMPARE(reopened->runningStep(), std::optional<int>(4));
        // Three sections complete; the cancel stopped the fourth as an operator stop would (an undertest).
        const QJsonArray sections = reopened->step(4)->state.value(QStringLiteral("sections")).toArray();
        QCOMPARE(sections.size(), 9);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(sections[i].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("complete"));
        QCOMPARE(sections[3].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("interrupted"));
        QCOMPARE(sections[3].toObject().value(QStringLiteral("interruptions")).toInt(), 1);
        QVERIFY(reopened->enduranceCredited() > 0.3 && reopened->enduranceCredited() < 0.4); // x endurance of three
        VirtualStepRunner again(*other, *reopened, unpaced());
        QVERIFY2(again.run(4, {}, &error), qPrintable(error));
        QCOMPARE(reopened->step(4)->status, StepStatus::Done);
        QCOMPARE(reopened->step(4)->state.value(QStringLiteral("credited_s")).toDouble(), 3 * (60.0 + 300.0 + 60.0));
        QCOMPARE(reopened->enduranceCredited(), 1.0);
        QCOMPARE(reopened->step(4)->state.value(QStringLiteral("sections")).toArray()[3].toObject().value(QStringLiteral("runs")).toInt(), 2);
    }

    /// Quick campaign with step 2's static recording cut at about half of its time.
    Campaign withAnInterruptedRecording()
    {
        Campaign c = make(QStringLiteral("quick"));
        QString error;
        if (!c.skip(1, QStringLiteral("done last week"), &error) || !c.start(2, {}, &error))
            qFatal("%s", qPrintable(error));
        VirtualStepRunner runner(*m_c, c, unpaced());
        if (runner.run(2, [](double f, const QString &) { return f < 0.5; }, &error))
            qFatal("the run was not stopped");
        return c;
    }

    void aStoppedRecordingIsInterruptedAndWaitsForAChoice()
    {
        Campaign c = withAnInterruptedRecording();
        QString error;
        QCOMPARE(c.step(2)->status, StepStatus::Running);
        const auto recordings = c.recordings(2);
        QCOMPARE(recordings.size(), std::size_t(1));
        QCOMPARE(recordings[0].status, store::RecordingStatus::Interrupted);
        QVERIFY(recordings[0].sampleCount > 0);
        QVERIFY(!c.currentResult(2, store::ResultKind::Allan));
        // Reopened elsewhere (a restart of the app): shown as interrupted, with what was kept.
        auto again = Campaign::open(*m_c, c.session().id, QStringLiteral("tech"), &error);
        QVERIFY2(again, qPrintable(error));
        const auto i = again->interruption(2);
        QVERIFY(i);
        QCOMPARE(i->recording.id, recordings[0].id);
        const double planned = c.step(2)->parameters.value(QStringLiteral("duration_s")).toDouble();
        QCOMPARE(i->plannedSeconds, planned);
        QVERIFY(i->recordedSeconds > 0.3 * planned && i->recordedSeconds < 0.7 * planned);
        // Neither runs until the technician chooses.
        VirtualStepRunner runner(*m_c, *again, unpaced());
        QVERIFY(!runner.run(2, {}, &error));
        QVERIFY2(error.contains(QLatin1String("interrupted")) && error.contains(QLatin1String("continue")) &&
                     error.contains(QLatin1String("restart")),
                 qPrintable(error));
        QCOMPARE(again->recordings(2).size(), std::size_t(1));
        QVERIFY(!again->restartAfterInterruption(2, QStringLiteral("  "), &error)); // a restart needs a reason
        QVERIFY(!again->continueAfterInterruption(3, &error));
    }

    void aRestartRecordsTheWholeTimeAndAnalysesOnlyTheNewRecording()
    {
        Campaign c = withAnInterruptedRecording();
        QString error;
        QVERIFY2(c.restartAfterInterruption(2, QStringLiteral("power cut at 03:10"), &error), qPrintable(error));
        QVERIFY(!c.interruption(2));
        VirtualStepRunner runner(*m_c, c, unpaced());
        QVERIFY2(runner.run(2, {}, &error), qPrintable(error));
        const auto recordings = c.recordings(2);
        QCOMPARE(recordings.size(), std::size_t(2));
        QCOMPARE(recordings[1].status, store::RecordingStatus::Complete);
        const double planned = c.step(2)->parameters.value(QStringLiteral("duration_s")).toDouble();
        QCOMPARE(double(recordings[1].sampleCount), planned * recordings[1].sampleRate);
        const auto result = c.currentResult(2, store::ResultKind::Allan);
        QVERIFY(result);
        QCOMPARE(result->inputs.size(), std::size_t(1));
        QCOMPARE(result->inputs[0].recordingId, recordings[1].id); // the complete one, not the cut one
        QVERIFY(!result->parameters.contains(QStringLiteral("joined_recordings")));
        // The choice and its reason are in the audit log.
        const auto entries = store::AuditLog(m_c->db(), {}).entries(QStringLiteral("step"), c.step(2)->id);
        bool found = false;
        for (const auto &e : entries)
            found = found || (e.action == QLatin1String("state") &&
                              e.details.value(QStringLiteral("restart_reason")).toString() == QLatin1String("power cut at 03:10"));
        QVERIFY(found);
    }

    void aContinuedRecordingIsAnalysedJoinedWithTheGapStated()
    {
        Campaign c = withAnInterruptedRecording();
        QString error;
        const auto cut = c.interruption(2);
        QVERIFY(cut);
        QVERIFY2(c.continueAfterInterruption(2, &error), qPrintable(error));
        QVERIFY(!c.interruption(2));
        VirtualStepRunner runner(*m_c, c, unpaced());
        QVERIFY2(runner.run(2, {}, &error), qPrintable(error));
        QCOMPARE(c.step(2)->status, StepStatus::Done);
        const auto recordings = c.recordings(2);
        QCOMPARE(recordings.size(), std::size_t(2));
        // The second records only the time still missing: together they hold the planned time.
        const double planned = c.step(2)->parameters.value(QStringLiteral("duration_s")).toDouble();
        const double rate = recordings[1].sampleRate;
        QCOMPARE(double(recordings[0].sampleCount + recordings[1].sampleCount), planned * rate);
        const auto result = c.currentResult(2, store::ResultKind::Allan);
        QVERIFY(result);
        QCOMPARE(result->inputs.size(), std::size_t(2));
        const QJsonArray joined = result->parameters.value(QStringLiteral("joined_recordings")).toArray();
        QCOMPARE(joined.size(), 2);
        QCOMPARE(qint64(joined[0].toDouble()), recordings[0].id);
        QCOMPARE(qint64(joined[1].toDouble()), recordings[1].id);
        const QJsonArray gaps = result->parameters.value(QStringLiteral("join_gaps_s")).toArray();
        QCOMPARE(gaps.size(), 1);
        QVERIFY(gaps[0].toDouble() >= 0);
        // The curves cover the joined samples: the longest τ reaches past what either alone allows.
        const auto &curve = result->allanCurve;
        double tauMax = 0;
        for (const auto &p : curve)
            tauMax = std::max(tauMax, p.tau);
        QVERIFY(tauMax > 0.5 * planned * 0.1); // m up to N/10 (the 20-per-decade grid's stop ratio)
    }

    void aCustomCampaignChangesOnlyStepsThatHaveNotStarted()
    {
        Campaign c = make(QStringLiteral("quick"));
        store::SessionRepository sessions(*m_c, QStringLiteral("tech"));
        QString error;
        const qint64 id = c.session().id;
        // A second static recording after the vibration, then the signal tests moved before it.
        QVERIFY2(sessions.insertStep(id, 7, store::StepKind::StaticAllanAfter, defaultParameters(store::StepKind::StaticAllanAfter, QStringLiteral("quick")), &error),
                 qPrintable(error));
        QVERIFY2(sessions.moveStep(id, 8, 6, &error), qPrintable(error));
        QVERIFY2(sessions.removeStep(id, 3, &error), qPrintable(error)); // no signal tests before
        QVERIFY(c.reload(&error));
        QStringList kinds;
        for (const auto &st : c.steps())
            kinds << store::keyword(st.kind) + QLatin1Char('@') + QString::number(st.position);
        QCOMPARE(kinds, (QStringList{"six_position@1", "static_allan@2", "vibration@3", "six_position_after@4",
                                     "signal_tests_after@5", "static_allan_after@6", "static_allan_after@7", "comparison@8"}));
        // Parameters are editable until the step starts, then they are what it ran with.
        QJsonObject longer = c.step(2)->parameters;
        longer.insert(QStringLiteral("duration_s"), 3600.0);
        QVERIFY2(c.setParameters(2, longer, &error), qPrintable(error));
        QCOMPARE(c.step(2)->parameters.value(QStringLiteral("duration_s")).toDouble(), 3600.0);
        QVERIFY(c.start(1, {}, &error));
        QVERIFY(!c.setParameters(1, {}, &error));
        QVERIFY2(error.contains(QStringLiteral("started")), qPrintable(error));
        // A started step neither moves nor goes.
        QVERIFY(!sessions.removeStep(id, 1, &error));
        QVERIFY(!sessions.moveStep(id, 1, 3, &error));
        QVERIFY(!sessions.insertStep(id, 1, store::StepKind::SixPosition, {}, &error));
        QVERIFY(sessions.insertStep(id, 2, store::StepKind::SixPosition, {}, &error)); // after it: fine
        QVERIFY(c.reload(&error));
        QCOMPARE(c.steps().size(), std::size_t(9));
        QCOMPARE(c.step(1)->status, StepStatus::Running);
    }

    void aSessionOfASchemaVersionOneFileOpensAsACampaign()
    {
        // The first release's lab file: its session was made before campaigns existed.
        const QString path = m_dir.filePath(QStringLiteral("v1.sqlite"));
        QVERIFY(QFile::copy(QStringLiteral(IMULAB_STORE_FIXTURES "/v1.sqlite"), path));
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
        QString error;
        store::OpenReport report;
        auto db = store::Connection::open(path, {}, &error, &report);
        QVERIFY2(db, qPrintable(error));
        QCOMPARE(report.versionBefore, 1);
        QCOMPARE(db->schemaVersion(), store::currentSchemaVersion());
        auto c = Campaign::open(*db, 1, QStringLiteral("tech"), &error);
        QVERIFY2(c, qPrintable(error));
        QVERIFY(c->session().templateName.isEmpty()); // made before templates
        QVERIFY(!c->steps().empty());
        for (const auto &s : c->steps()) {
            QVERIFY(s.parameters.isEmpty());
            QVERIFY(s.reason.isEmpty());
            QVERIFY(s.state.isEmpty());
        }
        QVERIFY2(c->summary().contains(QStringLiteral("/%1 steps").arg(c->steps().size())), qPrintable(c->summary()));
        // Its recordings are still its steps' recordings, and it goes on as a campaign.
        std::size_t recordings = 0;
        for (const auto &s : c->steps())
            recordings += c->recordings(s.position).size();
        QVERIFY(recordings > 0);
        const auto next = c->nextStep();
        QVERIFY(next);
        QVERIFY2(c->start(*next, QStringLiteral("resumed after the upgrade"), &error), qPrintable(error));
        QCOMPARE(c->step(*next)->status, StepStatus::Running);
    }

    void theVirtualUnitIsDamagedByTheCreditedEndurance()
    {
        Campaign c = make(QStringLiteral("quick"));
        VirtualStepRunner runner(*m_c, c, unpaced());
        QString error;
        for (int p : {1, 4, 5}) {
            if (p == 4)
                QVERIFY(c.skip(2, QStringLiteral("later"), &error) && c.skip(3, QStringLiteral("later"), &error));
            QVERIFY2(c.start(p, {}, &error), qPrintable(error));
            QVERIFY2(runner.run(p, {}, &error), qPrintable(error));
        }
        const auto before = c.currentResult(1, store::ResultKind::Calibration);
        const auto after = c.currentResult(5, store::ResultKind::Calibration);
        QVERIFY(before && after);
        // The paper's damage moves the y bias by −3.9 mg: far above a 20 s dwell's noise.
        const auto bias = [](const store::Result &r, int axis) {
            return r.coefficients.value(QStringLiteral("bias")).toArray().at(axis).toDouble();
        };
        const double shift = bias(*after, 1) - bias(*before, 1);
        QVERIFY2(std::abs(shift + 3.9e-3 * 9.80665) < 0.5e-3 * 9.80665, qPrintable(QString::number(shift / 9.80665 * 1e3) + " mg"));
    }
};

QTEST_GUILESS_MAIN(TestCampaign)
#include "tst_campaign.moc"
