// Round trips of every entity through a real database file, the audit trail, and the rules that
// results are corrected by new rows and never edited.
#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/ReportRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include "imulab/version.h"

#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab::store;

class TestRepositories : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<Connection> m_c;
    const QString m_actor = QStringLiteral("technician-a");

    Unit addUnit(const QString &serial)
    {
        Unit u;
        u.serial = serial;
        u.model = QStringLiteral("AIS402");
        u.manufacturer = QStringLiteral("AXIS");
        u.accelRange = 2 * 9.80665;
        u.gyroRange = 2.6179938779914944;
        u.notes = QStringLiteral("arrived 2026-12-01, with the fixture");
        QString error;
        if (!UnitRepository(m_c->db(), m_actor).add(u, &error))
            qFatal("%s", qPrintable(error));
        return u;
    }

    /// A closed recording with one fake chunk, so results can refer to it.
    qint64 closedRecording(qint64 unitId)
    {
        RecordingRepository repo(m_c->db(), m_actor);
        Recording r;
        r.unitId = unitId;
        r.sampleRate = 100;
        QString error;
        if (!repo.create(r, &error))
            qFatal("%s", qPrintable(error));
        if (!repo.seal(r.id, RecordingStatus::Complete, {}, QStringLiteral("complete"), &error))
            qFatal("%s", qPrintable(error));
        return r.id;
    }

private Q_SLOTS:
    void init()
    {
        QString error;
        m_c = Connection::open(m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction())), {}, &error);
        QVERIFY2(m_c, qPrintable(error));
    }
    void cleanup() { m_c.reset(); }

    void aUnitRoundTripsWithEveryField()
    {
        const Unit u = addUnit(QStringLiteral("SN-001"));
        const auto back = UnitRepository(m_c->db(), m_actor).bySerial(QStringLiteral("SN-001"));
        QVERIFY(back);
        QCOMPARE(back->id, u.id);
        QCOMPARE(back->model, u.model);
        QCOMPARE(back->manufacturer, u.manufacturer);
        QCOMPARE(*back->accelRange, *u.accelRange);
        QCOMPARE(*back->gyroRange, *u.gyroRange);
        QCOMPARE(back->notes, u.notes);
        QCOMPARE(back->createdAt, u.createdAt);
        QVERIFY(!back->createdAt.isEmpty());
    }

    void aDuplicateSerialIsRefusedByName()
    {
        addUnit(QStringLiteral("SN-002"));
        Unit again;
        again.serial = QStringLiteral("SN-002");
        QString error;
        QVERIFY(!UnitRepository(m_c->db(), m_actor).add(again, &error));
        QCOMPARE(error, QStringLiteral("a unit with serial 'SN-002' already exists"));
        QCOMPARE(UnitRepository(m_c->db(), m_actor).all().size(), std::size_t(1));
    }

    void aUnitEditIsAuditedWithBeforeAndAfter()
    {
        Unit u = addUnit(QStringLiteral("SN-003"));
        u.notes = QStringLiteral("connector replaced");
        u.gyroRange.reset();
        QString error;
        QVERIFY2(UnitRepository(m_c->db(), QStringLiteral("technician-b")).update(u, &error), qPrintable(error));
        const auto back = UnitRepository(m_c->db(), m_actor).byId(u.id);
        QCOMPARE(back->notes, QStringLiteral("connector replaced"));
        QVERIFY(!back->gyroRange);
        const auto log = AuditLog(m_c->db(), m_actor).entries(QStringLiteral("unit"), u.id);
        QCOMPARE(log.size(), std::size_t(2));
        QCOMPARE(log[0].action, QStringLiteral("create"));
        QCOMPARE(log[0].actor, m_actor);
        QCOMPARE(log[1].action, QStringLiteral("update"));
        QCOMPARE(log[1].actor, QStringLiteral("technician-b"));
        QCOMPARE(log[1].details.value(QStringLiteral("before")).toObject().value(QStringLiteral("notes")).toString(),
                 QStringLiteral("arrived 2026-12-01, with the fixture"));
        QCOMPARE(log[1].details.value(QStringLiteral("after")).toObject().value(QStringLiteral("notes")).toString(),
                 QStringLiteral("connector replaced"));
        QVERIFY(!log[1].at.isEmpty());
    }

    void aSessionRoundTripsWithThePapersOrderedSteps()
    {
        const Unit u = addUnit(QStringLiteral("SN-004"));
        SessionRepository repo(m_c->db(), m_actor);
        Session s;
        s.unitId = u.id;
        s.operatorName = QStringLiteral("M. Somà");
        s.notes = QStringLiteral("night shift");
        QString error;
        QVERIFY2(repo.add(s, &error), qPrintable(error));
        const auto back = repo.byId(s.id);
        QVERIFY(back);
        QCOMPARE(back->operatorName, s.operatorName);
        QCOMPARE(back->procedure, QStringLiteral("de-pasquale-soma-2010"));
        QCOMPARE(back->status, SessionStatus::Planned);
        QCOMPARE(back->notes, s.notes);
        QCOMPARE(back->steps.size(), std::size_t(8));
        QStringList kinds;
        for (const auto &st : back->steps)
            kinds << keyword(st.kind);
        QCOMPARE(kinds, (QStringList{"six_position", "static_allan", "signal_tests", "vibration", "six_position_after",
                                     "static_allan_after", "signal_tests_after", "comparison"}));
        QCOMPARE(back->steps[3].position, 4);
    }

    void statusChangesStampTimesAndAreAudited()
    {
        const Unit u = addUnit(QStringLiteral("SN-005"));
        SessionRepository repo(m_c->db(), m_actor);
        Session s;
        s.unitId = u.id;
        QString error;
        QVERIFY(repo.add(s, &error));
        QVERIFY(repo.setStatus(s.id, SessionStatus::Running, &error));
        QVERIFY(repo.setStepStatus(s.steps[0].id, StepStatus::Running, &error));
        QVERIFY(repo.setStepStatus(s.steps[0].id, StepStatus::Done, &error));
        auto back = repo.byId(s.id);
        QVERIFY(!back->startedAt.isEmpty());
        QVERIFY(back->endedAt.isEmpty());
        QCOMPARE(back->steps[0].status, StepStatus::Done);
        QVERIFY(!back->steps[0].startedAt.isEmpty());
        QVERIFY(!back->steps[0].endedAt.isEmpty());
        QVERIFY(repo.setStatus(s.id, SessionStatus::Complete, &error));
        QVERIFY(!repo.byId(s.id)->endedAt.isEmpty());
        QVERIFY(!repo.setStatus(9999, SessionStatus::Running, &error));
        QCOMPARE(error, QStringLiteral("no session with id 9999"));
        QCOMPARE(AuditLog(m_c->db(), m_actor).entries(QStringLiteral("session"), s.id).size(), std::size_t(3));
        QCOMPARE(AuditLog(m_c->db(), m_actor).entries(QStringLiteral("step"), s.steps[0].id).size(), std::size_t(2));
        QCOMPARE(repo.list({u.id, SessionStatus::Complete}).size(), std::size_t(1));
        QCOMPARE(repo.list({u.id, SessionStatus::Running}).size(), std::size_t(0));
    }

    void sessionAndStepNotesAreAuditedWithBeforeAndAfter()
    {
        const Unit u = addUnit(QStringLiteral("SN-009"));
        Session s;
        s.unitId = u.id;
        s.notes = QStringLiteral("planned for the week of 14 December");
        QString error;
        QVERIFY(SessionRepository(m_c->db(), m_actor).add(s, &error));
        SessionRepository repo(m_c->db(), QStringLiteral("technician-b"));
        QVERIFY2(repo.setNotes(s.id, QStringLiteral("shaker at 5 g rms\nfixture re-torqued"), &error), qPrintable(error));
        const qint64 step = s.steps[3].id;
        QVERIFY2(repo.setStepNotes(step, QStringLiteral("vibration 2 h"), &error), qPrintable(error));
        const auto back = repo.byId(s.id);
        QCOMPARE(back->notes, QStringLiteral("shaker at 5 g rms\nfixture re-torqued"));
        QCOMPARE(back->steps[3].notes, QStringLiteral("vibration 2 h"));
        QCOMPARE(back->steps[2].notes, QString()); // only that step

        const auto sessionLog = AuditLog(m_c->db(), {}).entries(QStringLiteral("session"), s.id);
        QCOMPARE(sessionLog.size(), std::size_t(2)); // create, update
        QCOMPARE(sessionLog[1].action, QStringLiteral("update"));
        QCOMPARE(sessionLog[1].actor, QStringLiteral("technician-b"));
        QCOMPARE(sessionLog[1].details.value(QStringLiteral("before")).toObject().value(QStringLiteral("notes")).toString(),
                 QStringLiteral("planned for the week of 14 December"));
        QCOMPARE(sessionLog[1].details.value(QStringLiteral("after")).toObject().value(QStringLiteral("notes")).toString(),
                 QStringLiteral("shaker at 5 g rms\nfixture re-torqued"));
        const auto stepLog = AuditLog(m_c->db(), {}).entries(QStringLiteral("step"), step);
        QCOMPARE(stepLog.size(), std::size_t(1));
        QCOMPARE(stepLog[0].details.value(QStringLiteral("before")).toObject().value(QStringLiteral("notes")).toString(), QString());
        QCOMPARE(stepLog[0].details.value(QStringLiteral("after")).toObject().value(QStringLiteral("notes")).toString(),
                 QStringLiteral("vibration 2 h"));

        // the same text again is no change, and leaves no entry
        QVERIFY(repo.setStepNotes(step, QStringLiteral("vibration 2 h"), &error));
        QCOMPARE(AuditLog(m_c->db(), {}).entries(QStringLiteral("step"), step).size(), std::size_t(1));
    }

    void notesOfAnUnknownSessionOrStepAreRefused()
    {
        SessionRepository repo(m_c->db(), m_actor);
        QString error;
        QVERIFY(!repo.setNotes(9999, QStringLiteral("x"), &error));
        QCOMPARE(error, QStringLiteral("no session with id 9999"));
        QVERIFY(!repo.setStepNotes(9999, QStringLiteral("x"), &error));
        QCOMPARE(error, QStringLiteral("no step with id 9999"));
        QVERIFY(AuditLog(m_c->db(), {}).entries().empty());
    }

    void aKindThisBuildDoesNotKnowIsAnErrorNamingItNotADefault()
    {
        // steps.kind and segments.kind have no CHECK list: a newer imulab may write kinds this one lacks.
        const Unit u = addUnit(QStringLiteral("SN-KIND"));
        SessionRepository sessions(*m_c, m_actor);
        Session s;
        s.unitId = u.id;
        QString error;
        QVERIFY(sessions.add(s, &error));
        const qint64 rec = closedRecording(u.id);
        RecordingRepository recordings(*m_c, m_actor);
        Segment seg;
        seg.recordingId = rec;
        seg.label = QStringLiteral("+x");
        QVERIFY(recordings.addSegment(seg, &error));
        Statement step(m_c->db(), QStringLiteral("UPDATE steps SET kind = 'shaker_sweep' WHERE id = ?"));
        QVERIFY(step.exec({s.steps[2].id}));
        Statement segment(m_c->db(), QStringLiteral("UPDATE segments SET kind = 'wobble' WHERE id = ?"));
        QVERIFY(segment.exec({seg.id}));

        QVERIFY(!sessions.byId(s.id, &error));
        QCOMPARE(error, QStringLiteral("the kind of step %1 is 'shaker_sweep', which this imulab does not know (it knows "
                                       "six_position, static_allan, signal_tests, vibration, six_position_after, "
                                       "static_allan_after, signal_tests_after, comparison)").arg(s.steps[2].id));
        error.clear();
        QVERIFY(sessions.list({u.id, {}}, &error).empty());
        QVERIFY2(error.contains(QLatin1String("'shaker_sweep'")), qPrintable(error));
        error.clear();
        QVERIFY(recordings.segments(rec, &error).empty());
        QVERIFY2(error.startsWith(QStringLiteral("the kind of segment %1 is 'wobble'").arg(seg.id)), qPrintable(error));
    }

    void aSessionForAMissingUnitIsRefused()
    {
        Session s;
        s.unitId = 42;
        QString error;
        QVERIFY(!SessionRepository(m_c->db(), m_actor).add(s, &error));
        QCOMPARE(error, QStringLiteral("no unit with id 42"));
    }

    void aRecordingRoundTripsWithChannelsCountersAndSegments()
    {
        const Unit u = addUnit(QStringLiteral("SN-006"));
        Session s;
        s.unitId = u.id;
        QString error;
        QVERIFY(SessionRepository(m_c->db(), m_actor).add(s, &error));
        RecordingRepository repo(m_c->db(), m_actor);
        Recording r;
        r.unitId = u.id;
        r.sessionId = s.id;
        r.stepId = s.steps[0].id;
        r.sourceKind = SourceKind::Serial;
        r.source = {{QStringLiteral("port"), QStringLiteral("/dev/ttyUSB0")},
                    {QStringLiteral("protocol"), QStringLiteral("vectornav")},
                    {QStringLiteral("baud"), 921600}};
        r.sampleRate = 400;
        r.hasTemperature = true;
        r.notes = QStringLiteral("fixture levelled");
        QVERIFY2(repo.create(r, &error), qPrintable(error));
        const auto back = repo.byId(r.id);
        QVERIFY(back);
        QCOMPARE(back->sessionId, r.sessionId);
        QCOMPARE(back->stepId, r.stepId);
        QCOMPARE(back->sourceKind, r.sourceKind);
        QCOMPARE(back->source, r.source);
        QCOMPARE(back->sampleRate, 400.0);
        QVERIFY(back->hasTemperature);
        QCOMPARE(back->status, RecordingStatus::Recording);
        QCOMPARE(back->notes, r.notes);
        QCOMPARE(back->channels.size(), std::size_t(8));
        QCOMPARE(back->channels[4].name, QStringLiteral("gyro_x"));
        QCOMPARE(back->channels[4].unit, QStringLiteral("rad/s"));
        QCOMPARE(back->channels[7].unit, QStringLiteral("degC"));

        for (const char *face : {"+x", "-x", "+y"}) {
            Segment seg;
            seg.recordingId = r.id;
            seg.tStart = 10.0 * static_cast<double>(repo.segments(r.id).size());
            seg.tEnd = seg.tStart + 9.5;
            seg.label = QLatin1String(face);
            QVERIFY(repo.addSegment(seg, &error));
        }
        const auto segs = repo.segments(r.id);
        QCOMPARE(segs.size(), std::size_t(3));
        QCOMPARE(segs[1].label, QStringLiteral("-x"));
        QCOMPARE(segs[1].tStart, 10.0);
        QCOMPARE(segs[1].tEnd, 19.5);
        QCOMPARE(segs[1].kind, SegmentKind::Position);

        QVERIFY(repo.seal(r.id, RecordingStatus::Complete, {}, QStringLiteral("complete"), &error));
        const auto sealed = repo.byId(r.id);
        QCOMPARE(sealed->status, RecordingStatus::Complete);
        QCOMPARE(sealed->contentHash.size(), 64); // SHA-256 of no chunks, still a hash
        QCOMPARE(repo.list({u.id, {}, RecordingStatus::Complete}).size(), std::size_t(1));
        QCOMPARE(repo.list({u.id, {}, RecordingStatus::Interrupted}).size(), std::size_t(0));
    }

    void aResultRoundTripsWithParametersInputsAndItsAllanCurve()
    {
        const Unit u = addUnit(QStringLiteral("SN-007"));
        const qint64 rec = closedRecording(u.id);
        ResultRepository repo(m_c->db(), m_actor);
        Result r;
        r.kind = ResultKind::Allan;
        r.unitId = u.id;
        r.parameters = {{QStringLiteral("taus_per_decade"), 10}, {QStringLiteral("overlap"), true}};
        r.coefficients = {{QStringLiteral("gyro_x.N"), 1.25e-4}, {QStringLiteral("gyro_x.B"), 3.0e-6}};
        r.inputs = {{rec, {}}};
        r.allanCurve = {{QStringLiteral("gyro_x"), 0.01, 2.5e-3, 1e-5, 4000}, {QStringLiteral("gyro_x"), 0.1, 8e-4, {}, {}}};
        QString error;
        QVERIFY2(repo.add(r, &error), qPrintable(error));
        const auto back = repo.byId(r.id);
        QVERIFY(back);
        QCOMPARE(back->kind, r.kind);
        QCOMPARE(back->parameters, r.parameters);
        QCOMPARE(back->coefficients, r.coefficients);
        QCOMPARE(back->softwareVersion, QLatin1String(imulab::kVersion));
        QCOMPARE(back->createdBy, m_actor);
        QCOMPARE(back->inputs.size(), std::size_t(1));
        QCOMPARE(back->inputs[0].contentHash, RecordingRepository(m_c->db(), m_actor).byId(rec)->contentHash);
        QCOMPARE(back->inputsHash.size(), 64);
        QCOMPARE(back->allanCurve.size(), std::size_t(2));
        QCOMPARE(back->allanCurve[0].adev, 2.5e-3);
        QCOMPARE(*back->allanCurve[0].adevError, 1e-5);
        QCOMPARE(*back->allanCurve[0].clusters, qint64(4000));
        QVERIFY(!back->allanCurve[1].adevError);
    }

    void aCorrectionIsANewRowAndTheOldOneCannotBeEdited()
    {
        const Unit u = addUnit(QStringLiteral("SN-008"));
        const qint64 rec = closedRecording(u.id);
        ResultRepository repo(m_c->db(), m_actor);
        Result first;
        first.kind = ResultKind::Calibration;
        first.unitId = u.id;
        first.coefficients = {{QStringLiteral("acc_x.bias"), 0.012}};
        first.inputs = {{rec, {}}};
        QString error;
        QVERIFY(repo.add(first, &error));
        Result fixed = first;
        fixed.coefficients = {{QStringLiteral("acc_x.bias"), 0.011}};
        QVERIFY(!repo.correct(first.id, fixed, QString(), &error)); // a reason is required
        QVERIFY2(repo.correct(first.id, fixed, QStringLiteral("wrong face order in position 3"), &error), qPrintable(error));
        QVERIFY(fixed.id != first.id);
        QCOMPARE(*repo.byId(fixed.id)->supersedes, first.id);
        QCOMPARE(repo.byId(first.id)->coefficients, first.coefficients); // the original is untouched
        const auto current = repo.forUnit(u.id, true);
        QCOMPARE(current.size(), std::size_t(1));
        QCOMPARE(current[0].id, fixed.id);
        QCOMPARE(repo.forUnit(u.id, false).size(), std::size_t(2));

        Statement edit(m_c->db(), QStringLiteral("UPDATE results SET coefficients = '{}' WHERE id = ?"));
        QVERIFY(!edit.exec({first.id}));
        QVERIFY2(edit.error().contains(QLatin1String("never edited")), qPrintable(edit.error()));
        Statement remove(m_c->db(), QStringLiteral("DELETE FROM results WHERE id = ?"));
        QVERIFY(!remove.exec({first.id}));
        const auto log = AuditLog(m_c->db(), m_actor).entries(QStringLiteral("result"), fixed.id);
        QCOMPARE(log.size(), std::size_t(1));
        QCOMPARE(log[0].action, QStringLiteral("correct"));
        QCOMPARE(log[0].details.value(QStringLiteral("reason")).toString(), QStringLiteral("wrong face order in position 3"));
    }

    void aResultOnARecordingStillBeingWrittenIsRefused()
    {
        const Unit u = addUnit(QStringLiteral("SN-009"));
        Recording r;
        r.unitId = u.id;
        r.sampleRate = 100;
        QString error;
        QVERIFY(RecordingRepository(m_c->db(), m_actor).create(r, &error));
        Result res;
        res.kind = ResultKind::Allan;
        res.unitId = u.id;
        res.inputs = {{r.id, {}}};
        QVERIFY(!ResultRepository(m_c->db(), m_actor).add(res, &error));
        QVERIFY2(error.contains(QLatin1String("still being written")), qPrintable(error));
        Statement count(m_c->db(), QStringLiteral("SELECT count(*) FROM results"));
        QVERIFY(count.exec() && count.next());
        QCOMPARE(count.value(0).toInt(), 0); // nothing half-stored
    }

    void theAuditLogIsAppendOnly()
    {
        addUnit(QStringLiteral("SN-010"));
        Statement remove(m_c->db(), QStringLiteral("DELETE FROM audit_log"));
        QVERIFY(!remove.exec());
        Statement edit(m_c->db(), QStringLiteral("UPDATE audit_log SET actor = 'nobody'"));
        QVERIFY(!edit.exec());
        QCOMPARE(AuditLog(m_c->db(), m_actor).entries().size(), std::size_t(1));
    }

    void anIssuedReportIsKeptFoundByItsHashAndNeverEditedOrDeleted()
    {
        const Unit u = addUnit(QStringLiteral("SN-REP"));
        Session session;
        session.unitId = u.id;
        QString error;
        QVERIFY2(SessionRepository(m_c->db(), m_actor).add(session, &error), qPrintable(error));
        IssuedReport r;
        r.sessionId = session.id;
        r.sha256 = QString(64, QLatin1Char('a'));
        r.bytes = 1234;
        r.pages = 19;
        r.paper = QStringLiteral("a4");
        r.fileName = QStringLiteral("/lab/reports/SN-REP.pdf");
        r.softwareVersion = QLatin1String(imulab::kVersion);
        const ReportRepository reports(*m_c, m_actor);
        QVERIFY2(reports.add(r, &error), qPrintable(error));
        QVERIFY(r.id > 0);
        const auto back = reports.forSession(session.id);
        QCOMPARE(back.size(), std::size_t(1));
        QCOMPARE(back[0].createdBy, m_actor);
        QCOMPARE(back[0].pages, 19);
        QCOMPARE(back[0].fileName, r.fileName);
        QCOMPARE(reports.withHash(QString(64, QLatin1Char('A'))).size(), std::size_t(1));
        QVERIFY(reports.withHash(QString(64, QLatin1Char('b'))).empty());
        // The database refuses to change or drop what was issued, and the session it belongs to stays.
        QSqlQuery q(m_c->db());
        QVERIFY(!q.exec(QStringLiteral("UPDATE reports SET pages = 1")));
        QVERIFY(!q.exec(QStringLiteral("DELETE FROM reports")));
        QVERIFY(!SessionRepository(m_c->db(), m_actor).remove(session.id, &error));
        QVERIFY2(error.contains(QLatin1String("issued reports")), qPrintable(error));
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM audit_log WHERE entity = 'report' AND action = 'create'")) && q.next());
        QCOMPARE(q.value(0).toInt(), 1);
    }
};

QTEST_GUILESS_MAIN(TestRepositories)
#include "tst_repositories.moc"
