// A whole session exported to a standalone file and imported into another lab database: the unit,
// steps, recordings (bit for bit, same content hashes), segments, results with their curves.
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/SessionTransfer.h"
#include "store/UnitRepository.h"
#include "store/VibrationEventRepository.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace imulab;
using namespace imulab::store;

class TestSessionTransfer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aSessionTravelsToAnotherLabIntact()
    {
        QTemporaryDir dir;
        const QString labA = dir.filePath(QStringLiteral("a.sqlite")), labB = dir.filePath(QStringLiteral("b.sqlite"));
        const QString carrier = dir.filePath(QStringLiteral("session.imulab"));
        QString error;
        qint64 sessionId = 0, resultId = 0;
        QString hash;
        SampleBlock samples;
        auto a = Connection::open(labA, {}, &error);
        QVERIFY2(a, qPrintable(error));
        {
            Unit u;
            u.serial = QStringLiteral("AIS-7");
            u.model = QStringLiteral("AIS402");
            QVERIFY(UnitRepository(a->db(), QStringLiteral("t")).add(u, &error));
            Session s;
            s.unitId = u.id;
            s.operatorName = QStringLiteral("A. De Pasquale");
            QVERIFY(SessionRepository(a->db(), QStringLiteral("t")).add(s, &error));
            sessionId = s.id;
            Recording r;
            r.unitId = u.id;
            r.sessionId = s.id;
            r.stepId = s.steps[0].id;
            r.sampleRate = 100;
            QVERIFY(RecordingRepository(a->db(), QStringLiteral("t")).create(r, &error));
            RecordingWriter w(labA, r.id, {});
            QVERIFY(w.start(&error));
            sim::VirtualImu imu(*sim::preset(QStringLiteral("paper")), sim::Environment::torino(), 4);
            samples = imu.generate(2345);
            w.append(samples);
            QVERIFY(w.finish(&error));
            Segment seg{0, r.id, 0, 10, QStringLiteral("+x"), SegmentKind::Position};
            QVERIFY(RecordingRepository(a->db(), QStringLiteral("t")).addSegment(seg, &error));
            hash = RecordingRepository(a->db(), QStringLiteral("t")).byId(r.id)->contentHash;
            Result res;
            res.kind = ResultKind::Allan;
            res.unitId = u.id;
            res.sessionId = s.id;
            res.stepId = s.steps[1].id;
            res.parameters = {{QStringLiteral("overlap"), true}};
            res.inputs = {{r.id, {}}};
            res.allanCurve = {{QStringLiteral("acc_x"), 1, 1e-4, {}, 100}};
            QVERIFY(ResultRepository(a->db(), QStringLiteral("t")).add(res, &error));
            Result fix = res;
            fix.allanCurve = {{QStringLiteral("acc_x"), 1, 1.1e-4, {}, 100}};
            QVERIFY(ResultRepository(a->db(), QStringLiteral("t")).correct(res.id, fix, QStringLiteral("tau grid"), &error));
            resultId = fix.id;
            // The vibration log of step 4: an event and the correction of it.
            VibrationEventRow start;
            start.stepId = s.steps[3].id;
            start.utc = QStringLiteral("2026-12-21T08:00:00.000Z");
            start.operatorName = QStringLiteral("tech");
            start.axis = QStringLiteral("x");
            start.section = QStringLiteral("endurance");
            start.type = QStringLiteral("start");
            QVERIFY2(VibrationEventRepository(a->db(), QStringLiteral("t")).append(start, &error), qPrintable(error));
            VibrationEventRow fixed = start;
            fixed.utc = QStringLiteral("2026-12-21T08:05:00.000Z");
            fixed.corrects = start.id;
            fixed.text = QStringLiteral("logged late");
            QVERIFY2(VibrationEventRepository(a->db(), QStringLiteral("t")).append(fixed, &error), qPrintable(error));
        }
        const auto exported = SessionTransfer::exportSession(*a, sessionId, carrier, &error);
        QVERIFY2(exported, qPrintable(error));
        QVERIFY(!QFile::exists(carrier + QStringLiteral("-wal")) || QFile(carrier + QStringLiteral("-wal")).size() == 0);
        QVERIFY(!SessionTransfer::exportSession(*a, sessionId, carrier, &error)); // never overwrites
        QVERIFY(error.contains(QLatin1String("already exists")));

        auto b = Connection::open(labB, {}, &error);
        QVERIFY(b);
        Unit other;
        other.serial = QStringLiteral("OTHER");
        QVERIFY(UnitRepository(b->db(), QStringLiteral("t")).add(other, &error)); // so ids differ between labs
        const auto imported = SessionTransfer::importSessions(*b, carrier, &error);
        QVERIFY2(imported, qPrintable(error));
        QCOMPARE(imported->size(), std::size_t(1));
        const TransferReport &rep = imported->front();
        QCOMPARE(rep.results, qint64(2));

        const auto s = SessionRepository(b->db(), QStringLiteral("t")).byId(rep.sessionId);
        QVERIFY(s);
        QCOMPARE(s->operatorName, QStringLiteral("A. De Pasquale"));
        QCOMPARE(s->steps.size(), std::size_t(8));
        const auto unit = UnitRepository(b->db(), QStringLiteral("t")).byId(s->unitId);
        QCOMPARE(unit->serial, QStringLiteral("AIS-7"));
        QCOMPARE(unit->model, QStringLiteral("AIS402"));
        QCOMPARE(rep.recordingIds.size(), std::size_t(1));
        const auto r = RecordingRepository(b->db(), QStringLiteral("t")).byId(rep.recordingIds[0]);
        QCOMPARE(r->contentHash, hash);
        QCOMPARE(*r->stepId, s->steps[0].id);
        QVERIFY(RecordingReader(b->db()).verify(r->id, &error));
        const auto back = RecordingReader(b->db()).readAll(r->id, &error);
        QCOMPARE(back->size(), samples.size());
        QVERIFY(std::memcmp(back->gyro[1].data(), samples.gyro[1].data(), samples.size() * 8) == 0);
        QCOMPARE(RecordingRepository(b->db(), QStringLiteral("t")).segments(r->id).size(), std::size_t(1));
        const auto results = ResultRepository(b->db(), QStringLiteral("t")).forUnit(unit->id, true);
        QCOMPARE(results.size(), std::size_t(1)); // the correction, superseding the copied original
        QCOMPARE(results[0].allanCurve[0].adev, 1.1e-4);
        QCOMPARE(results[0].inputs[0].recordingId, r->id);
        QCOMPARE(results[0].inputsHash, ResultRepository(a->db(), QStringLiteral("t")).byId(resultId)->inputsHash);
        QVERIFY(results[0].supersedes);
        QCOMPARE(AuditLog(b->db(), QStringLiteral("t")).entries(QStringLiteral("session"), rep.sessionId).back().action,
                 QStringLiteral("import"));
        // The vibration log came along, its correction still naming the event it corrects.
        const auto events = VibrationEventRepository(b->db(), QStringLiteral("t")).forStep(s->steps[3].id);
        QCOMPARE(events.size(), std::size_t(2));
        QCOMPARE(events[0].utc, QStringLiteral("2026-12-21T08:00:00.000Z"));
        QCOMPARE(events[1].corrects, std::optional<qint64>(events[0].id));
        QCOMPARE(events[1].text, QStringLiteral("logged late"));

        // Importing the same file again is refused, naming the recording already there; nothing is added.
        QVERIFY(!SessionTransfer::importSessions(*b, carrier, &error));
        QVERIFY2(error.contains(QStringLiteral("already there as recording %1").arg(r->id)), qPrintable(error));
        QCOMPARE(SessionRepository(b->db(), QStringLiteral("t")).list({}).size(), std::size_t(1));

        // Another session of the same unit, into a lab that knows the unit, reuses it.
        Session next;
        next.unitId = UnitRepository(a->db(), QStringLiteral("t")).bySerial(QStringLiteral("AIS-7"))->id;
        QVERIFY(SessionRepository(a->db(), QStringLiteral("t")).add(next, &error));
        const QString second = dir.filePath(QStringLiteral("next.imulab"));
        QVERIFY2(SessionTransfer::exportSession(*a, next.id, second, &error), qPrintable(error));
        QVERIFY2(SessionTransfer::importSessions(*b, second, &error), qPrintable(error));
        QCOMPARE(UnitRepository(b->db(), QStringLiteral("t")).all().size(), std::size_t(2));
        QCOMPARE(SessionRepository(b->db(), QStringLiteral("t")).list({}).size(), std::size_t(2));
    }

    void aSessionWithARecordingStillBeingWrittenIsNotExported()
    {
        QTemporaryDir dir;
        QString error;
        auto a = Connection::open(dir.filePath(QStringLiteral("a.sqlite")), {}, &error);
        const auto u = UnitRepository(a->db(), QStringLiteral("t")).findOrAdd(QStringLiteral("U"), &error);
        Session s;
        s.unitId = u->id;
        QVERIFY(SessionRepository(a->db(), QStringLiteral("t")).add(s, &error));
        Recording r;
        r.unitId = u->id;
        r.sessionId = s.id;
        r.sampleRate = 10;
        QVERIFY(RecordingRepository(a->db(), QStringLiteral("t")).create(r, &error));
        const QString carrier = dir.filePath(QStringLiteral("s.imulab"));
        QVERIFY(!SessionTransfer::exportSession(*a, s.id, carrier, &error));
        QVERIFY2(error.contains(QLatin1String("still being written")), qPrintable(error));
        QVERIFY(!QFile::exists(carrier));
    }
};

QTEST_GUILESS_MAIN(TestSessionTransfer)
#include "tst_sessiontransfer.moc"
