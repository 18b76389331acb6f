// Deleting recordings, sessions and units with everything they hold: every related row goes, in one
// transaction, with audit entries saying what went; anything a stored result refers to is refused and
// left exactly as it was.
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace imulab;
using namespace imulab::store;

namespace {
using Counts = std::map<QString, qint64>;
}

class TestDeletion : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<Connection> m_c;
    const QString m_actor = QStringLiteral("technician-d");

    // The fixture: unit A with session 1 (two recordings on its steps, one with segments, and one
    // attached to a step only), session 2 (one recording) and a loose recording; unit B with its own
    // session and recording, which no deletion of A may touch.
    qint64 m_unitA = 0, m_unitB = 0, m_s1 = 0, m_s2 = 0, m_sB = 0;
    std::vector<qint64> m_recS1, m_recS2, m_recLoose, m_recB;

    qint64 record(qint64 unit, std::optional<qint64> session, std::optional<qint64> step, double seconds)
    {
        Recording r;
        r.unitId = unit;
        r.sessionId = session;
        r.stepId = step;
        r.sampleRate = 100;
        r.notes = QStringLiteral("fixture recording");
        QString error;
        if (!RecordingRepository(m_c->db(), m_actor).create(r, &error))
            qFatal("%s", qPrintable(error));
        auto model = *sim::preset(QStringLiteral("paper"));
        model.sampleRate = 100;
        sim::VirtualImu imu(model, sim::Environment::torino(), 5);
        WriterOptions o;
        o.durable = false;
        RecordingWriter w(m_path, r.id, o);
        if (!w.start(&error))
            qFatal("%s", qPrintable(error));
        w.append(imu.generate(static_cast<std::size_t>(seconds * 100)));
        if (!w.finish(&error))
            qFatal("%s", qPrintable(error));
        return r.id;
    }

    qint64 session(qint64 unit)
    {
        Session s;
        s.unitId = unit;
        s.operatorName = QStringLiteral("M. Somà");
        s.notes = QStringLiteral("campaign notes");
        QString error;
        if (!SessionRepository(m_c->db(), m_actor).add(s, &error))
            qFatal("%s", qPrintable(error));
        return s.id;
    }

    qint64 stepOf(qint64 sessionId, int position)
    {
        return SessionRepository(m_c->db(), {}).byId(sessionId)->steps[static_cast<std::size_t>(position - 1)].id;
    }

    qint64 addResult(qint64 unit, std::optional<qint64> sessionId, std::vector<qint64> inputs)
    {
        Result r;
        r.kind = ResultKind::Allan;
        r.unitId = unit;
        r.sessionId = sessionId;
        r.coefficients = {{QStringLiteral("gyro_x.N"), 1.2e-4}};
        for (qint64 in : inputs)
            r.inputs.push_back({in, {}});
        r.allanCurve = {{QStringLiteral("gyro_x"), 0.01, 2.5e-3, {}, {}}};
        QString error;
        if (!ResultRepository(m_c->db(), m_actor).add(r, &error))
            qFatal("%s", qPrintable(error));
        return r.id;
    }

    qint64 scalar(const QString &sql)
    {
        Statement q(m_c->db(), sql);
        if (!q.exec() || !q.next())
            qFatal("%s: %s", qPrintable(sql), qPrintable(q.error()));
        return q.value(0).toLongLong();
    }

    /// Rows in every table of the database, found from the schema so a new table is not forgotten.
    Counts counts()
    {
        Counts out;
        Statement tables(m_c->db(), QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' AND "
                                                   "name NOT LIKE 'sqlite_%'"));
        if (!tables.exec())
            qFatal("%s", qPrintable(tables.error()));
        QStringList names;
        while (tables.next())
            names << tables.value(0).toString();
        for (const QString &t : names)
            out[t] = scalar(QStringLiteral("SELECT count(*) FROM %1").arg(t));
        return out;
    }

    static QString inList(const std::vector<qint64> &ids)
    {
        QStringList s;
        for (qint64 id : ids)
            s << QString::number(id);
        return s.join(QLatin1Char(','));
    }

    /// The rows that hang off `recordings`, per table.
    Counts heldBy(const std::vector<qint64> &recordings)
    {
        const QString in = inList(recordings);
        Counts c;
        for (const char *t : {"chunks", "overview", "segments", "recording_channels"})
            c[QLatin1String(t)] = scalar(QStringLiteral("SELECT count(*) FROM %1 WHERE recording_id IN (%2)").arg(QLatin1String(t), in));
        c[QStringLiteral("recordings")] = qint64(recordings.size());
        return c;
    }

    /// After a deletion: each table lost exactly `held` rows (none anywhere else), the audit log grew by `audits`.
    void expectRemoved(const Counts &before, const Counts &held, qint64 audits)
    {
        const Counts after = counts();
        QCOMPARE(after.size(), before.size());
        for (const auto &[table, n] : before) {
            const qint64 gone = held.count(table) ? held.at(table) : 0;
            if (table == QLatin1String("audit_log"))
                QCOMPARE(after.at(table), n + audits);
            else
                QVERIFY2(after.at(table) == n - gone,
                         qPrintable(QStringLiteral("%1: %2 rows, expected %3").arg(table).arg(after.at(table)).arg(n - gone)));
        }
    }

    std::vector<qint64> concat(std::initializer_list<std::vector<qint64>> parts)
    {
        std::vector<qint64> out;
        for (const auto &p : parts)
            out.insert(out.end(), p.begin(), p.end());
        return out;
    }

private Q_SLOTS:
    void init()
    {
        m_path = m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction()));
        QString error;
        m_c = Connection::open(m_path, {}, &error);
        QVERIFY2(m_c, qPrintable(error));
        UnitRepository units(m_c->db(), m_actor);
        m_unitA = units.findOrAdd(QStringLiteral("A-1"), &error)->id;
        m_unitB = units.findOrAdd(QStringLiteral("B-1"), &error)->id;
        m_s1 = session(m_unitA);
        m_s2 = session(m_unitA);
        m_sB = session(m_unitB);
        m_recS1 = {record(m_unitA, m_s1, stepOf(m_s1, 1), 3.0), record(m_unitA, m_s1, stepOf(m_s1, 2), 2.0),
                   record(m_unitA, {}, stepOf(m_s1, 3), 1.0)}; // on a step of session 1, no session of its own
        Segment seg;
        seg.recordingId = m_recS1[0];
        seg.tStart = 0.5;
        seg.tEnd = 1.5;
        seg.label = QStringLiteral("+x");
        QVERIFY(RecordingRepository(m_c->db(), m_actor).addSegment(seg, &error));
        m_recS2 = {record(m_unitA, m_s2, stepOf(m_s2, 2), 1.0)};
        m_recLoose = {record(m_unitA, {}, {}, 1.0)};
        m_recB = {record(m_unitB, m_sB, stepOf(m_sB, 1), 1.0)};
        // the fixture must really hold rows of every kind, or "nothing left" proves nothing
        const Counts held = heldBy(m_recS1);
        for (const auto &[table, n] : held)
            QVERIFY2(n > 0, qPrintable(table));
    }
    void cleanup() { m_c.reset(); }

    void deletingARecordingRemovesItsRowsAndIsAudited()
    {
        const qint64 id = m_recS1[0];
        const auto rec = RecordingRepository(m_c->db(), {}).byId(id);
        const Counts before = counts();
        const Counts held = heldBy({id});
        QString error;
        QVERIFY2(RecordingRepository(m_c->db(), m_actor).remove(id, &error), qPrintable(error));
        expectRemoved(before, held, 1);
        QVERIFY(!RecordingRepository(m_c->db(), {}).byId(id));
        const auto log = AuditLog(m_c->db(), {}).entries(QStringLiteral("recording"), id);
        QCOMPARE(log.back().action, QStringLiteral("delete"));
        QCOMPARE(log.back().actor, m_actor);
        QCOMPARE(log.back().details.value(QStringLiteral("samples")).toInteger(), 300);
        QCOMPARE(log.back().details.value(QStringLiteral("content_hash")).toString(), rec->contentHash);
        QCOMPARE(log.back().details.value(QStringLiteral("session_id")).toInteger(), m_s1);
        QCOMPARE(log.back().details.value(QStringLiteral("notes")).toString(), QStringLiteral("fixture recording"));
    }

    void aRecordingAResultWasComputedFromIsKept()
    {
        const qint64 result = addResult(m_unitA, {}, {m_recS2[0]});
        const Counts before = counts();
        QString error;
        QVERIFY(!RecordingRepository(m_c->db(), m_actor).remove(m_recS2[0], &error));
        QCOMPARE(error, QStringLiteral("recording %1 is an input of 1 stored result(s) (#%2); results and their inputs are kept")
                            .arg(m_recS2[0])
                            .arg(result));
        QCOMPARE(counts(), before);
    }

    void aRecordingStillBeingWrittenIsRefused()
    {
        Recording r;
        r.unitId = m_unitA;
        r.sampleRate = 100;
        QString error;
        QVERIFY(RecordingRepository(m_c->db(), m_actor).create(r, &error));
        const Counts before = counts();
        QVERIFY(!RecordingRepository(m_c->db(), m_actor).remove(r.id, &error));
        QCOMPARE(error, QStringLiteral("recording %1 is still being written").arg(r.id));
        QCOMPARE(counts(), before);
        // and so is the session or unit that holds it
        QVERIFY(!UnitRepository(m_c->db(), m_actor).remove(m_unitA, &error));
        QVERIFY2(error.contains(QStringLiteral("still being written (#%1)").arg(r.id)), qPrintable(error));
        QCOMPARE(counts(), before);
    }

    void deletingASessionRemovesItsStepsAndRecordings()
    {
        const Counts before = counts();
        Counts held = heldBy(m_recS1);
        held[QStringLiteral("sessions")] = 1;
        held[QStringLiteral("steps")] = 8;
        const qint64 samples = scalar(QStringLiteral("SELECT sum(sample_count) FROM recordings WHERE id IN (%1)").arg(inList(m_recS1)));
        QCOMPARE(samples, qint64(600));
        QString error;
        QVERIFY2(SessionRepository(m_c->db(), m_actor).remove(m_s1, &error), qPrintable(error));
        // one entry for the session, one for each of its three recordings
        expectRemoved(before, held, 4);
        QVERIFY(!SessionRepository(m_c->db(), {}).byId(m_s1));
        QVERIFY(SessionRepository(m_c->db(), {}).byId(m_s2));
        QCOMPARE(RecordingRepository(m_c->db(), {}).list({m_unitA, {}, {}}).size(), std::size_t(2)); // session 2's and the loose one

        const auto log = AuditLog(m_c->db(), {}).entries(QStringLiteral("session"), m_s1);
        const QJsonObject d = log.back().details;
        QCOMPARE(log.back().action, QStringLiteral("delete"));
        QCOMPARE(d.value(QStringLiteral("samples")).toInteger(), samples);
        QCOMPARE(d.value(QStringLiteral("recordings")).toArray().size(), 3);
        QCOMPARE(d.value(QStringLiteral("steps")).toArray().size(), 8);
        QCOMPARE(d.value(QStringLiteral("notes")).toString(), QStringLiteral("campaign notes"));
        QCOMPARE(d.value(QStringLiteral("operator")).toString(), QStringLiteral("M. Somà"));
        for (qint64 rec : m_recS1) {
            const auto r = AuditLog(m_c->db(), {}).entries(QStringLiteral("recording"), rec);
            QCOMPARE(r.back().action, QStringLiteral("delete"));
            QCOMPARE(r.back().details.value(QStringLiteral("deleted_with")).toObject().value(QStringLiteral("id")).toInteger(), m_s1);
        }
    }

    void aSessionAResultReferstoIsRefusedAndLeftIntact_data()
    {
        QTest::addColumn<bool>("ofTheSession");
        QTest::addColumn<bool>("fromItsRecording");
        QTest::newRow("a result of the session") << true << false;
        QTest::newRow("a result of another session computed from one of its recordings") << false << true;
        QTest::newRow("both") << true << true;
    }

    void aSessionAResultReferstoIsRefusedAndLeftIntact()
    {
        QFETCH(bool, ofTheSession);
        QFETCH(bool, fromItsRecording);
        const qint64 result = addResult(m_unitA, ofTheSession ? std::optional<qint64>(m_s1) : std::optional<qint64>(m_s2),
                                        fromItsRecording ? std::vector<qint64>{m_recS1[1]} : std::vector<qint64>{});
        const Counts before = counts();
        QString error;
        QVERIFY(!SessionRepository(m_c->db(), m_actor).remove(m_s1, &error));
        QCOMPARE(error, QStringLiteral("session %1 holds 1 stored result(s) (#%2); results are never deleted, so the "
                                       "session stays: mark it aborted instead")
                            .arg(m_s1)
                            .arg(result));
        QCOMPARE(counts(), before);
        QCOMPARE(SessionRepository(m_c->db(), {}).byId(m_s1)->steps.size(), std::size_t(8));
    }

    void deletingAUnitRemovesEverythingItHeld()
    {
        const Counts before = counts();
        const auto all = concat({m_recS1, m_recS2, m_recLoose});
        Counts held = heldBy(all);
        held[QStringLiteral("units")] = 1;
        held[QStringLiteral("sessions")] = 2;
        held[QStringLiteral("steps")] = 16;
        QString error;
        QVERIFY2(UnitRepository(m_c->db(), m_actor).remove(m_unitA, &error), qPrintable(error));
        expectRemoved(before, held, 1 + 2 + qint64(all.size()));
        QVERIFY(!UnitRepository(m_c->db(), {}).byId(m_unitA));
        // unit B is untouched
        QCOMPARE(SessionRepository(m_c->db(), {}).list({m_unitB, {}}).size(), std::size_t(1));
        QCOMPARE(RecordingRepository(m_c->db(), {}).byId(m_recB[0])->sampleCount, qint64(100));

        const auto log = AuditLog(m_c->db(), {}).entries(QStringLiteral("unit"), m_unitA);
        const QJsonObject d = log.back().details;
        QCOMPARE(log.back().action, QStringLiteral("delete"));
        QCOMPARE(d.value(QStringLiteral("serial")).toString(), QStringLiteral("A-1"));
        QCOMPARE(d.value(QStringLiteral("sessions")).toArray().size(), 2);
        QCOMPARE(d.value(QStringLiteral("recordings")).toArray().size(), 5);
        QCOMPARE(d.value(QStringLiteral("samples")).toInteger(), 800);
        const auto s2 = AuditLog(m_c->db(), {}).entries(QStringLiteral("session"), m_s2);
        QCOMPARE(s2.back().action, QStringLiteral("delete"));
        QCOMPARE(s2.back().details.value(QStringLiteral("deleted_with")).toObject().value(QStringLiteral("entity")).toString(),
                 QStringLiteral("unit"));
        QVERIFY2(RecordingRepository(m_c->db(), {}).list({}).size() == 1, "only unit B's recording is left");
        QCOMPARE(m_c->integrityCheck(), QStringLiteral("ok"));
        QCOMPARE(scalar(QStringLiteral("SELECT count(*) FROM pragma_foreign_key_check")), qint64(0));
    }

    void aUnitAResultRefersToIsRefusedAndLeftIntact()
    {
        // a result that names the unit only: no session, no inputs
        const qint64 result = addResult(m_unitA, {}, {});
        const Counts before = counts();
        QString error;
        QVERIFY(!UnitRepository(m_c->db(), m_actor).remove(m_unitA, &error));
        QCOMPARE(error, QStringLiteral("unit A-1 has 1 stored result(s) (#%1); results are never deleted, so the unit and "
                                       "its sessions stay")
                            .arg(result));
        QCOMPARE(counts(), before);
        // B has no result and goes
        QVERIFY2(UnitRepository(m_c->db(), m_actor).remove(m_unitB, &error), qPrintable(error));
    }

    void aDeletionThatFailsHalfwayLeavesEverything()
    {
        // the session row is deleted last, after its recordings' samples: make that step fail
        Statement trigger(m_c->db(), QStringLiteral("CREATE TEMP TRIGGER no_session_delete BEFORE DELETE ON sessions "
                                                    "BEGIN SELECT RAISE(ABORT, 'disk on fire'); END"));
        QVERIFY2(trigger.exec(), qPrintable(trigger.error()));
        const Counts before = counts();
        QString error;
        QVERIFY(!SessionRepository(m_c->db(), m_actor).remove(m_s1, &error));
        QCOMPARE(error, QStringLiteral("disk on fire"));
        QCOMPARE(counts(), before);
    }

    void unknownIdsAreRefusedByName()
    {
        const Counts before = counts();
        QString error;
        QVERIFY(!RecordingRepository(m_c->db(), m_actor).remove(9999, &error));
        QCOMPARE(error, QStringLiteral("no recording with id 9999"));
        QVERIFY(!SessionRepository(m_c->db(), m_actor).remove(9999, &error));
        QCOMPARE(error, QStringLiteral("no session with id 9999"));
        QVERIFY(!UnitRepository(m_c->db(), m_actor).remove(9999, &error));
        QCOMPARE(error, QStringLiteral("no unit with id 9999"));
        QCOMPARE(counts(), before);
    }
};

QTEST_MAIN(TestDeletion)
#include "tst_deletion.moc"
