// The six-position step in the database: positions are labelled segments of the run's recording,
// excluded spans stay out of the recomputed statistics, a redo withdraws a position across runs, and
// the result links the recordings its positions came from.
#include "analysis/calibration/CalibrationJson.h"
#include "analysis/calibration/SixPosition.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "procedure/SixPositionStepStore.h"
#include "store/UnitRepository.h"

#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using namespace imulab::store;

class TestSixPositionStepStore : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<Connection> m_c;
    qint64 m_unit = 0, m_session = 0, m_step = 0;

    /// 10 s of the unit in `face`, from `t0`; fills `pose` with what the procedure would report.
    SampleBlock record(procedure::SixPositionStepStore &s, sim::VirtualImu &imu, sim::Face face)
    {
        imu.setPose(sim::Pose{face});
        SampleBlock all;
        for (int k = 0; k < 20; ++k) {
            SampleBlock b = imu.generate(50);
            s.append(b);
            all.append(b);
        }
        return all;
    }

private Q_SLOTS:
    void init()
    {
        QString error;
        m_c = Connection::open(m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction())), {}, &error);
        QVERIFY2(m_c, qPrintable(error));
        Unit u;
        u.serial = QStringLiteral("U1");
        QVERIFY(UnitRepository(m_c->db(), defaultActor()).add(u, &error));
        Session s;
        s.unitId = m_unit = u.id;
        QVERIFY(SessionRepository(m_c->db(), defaultActor()).add(s, &error));
        m_session = s.id;
        m_step = s.steps.front().id;
        QCOMPARE(s.steps.front().kind, StepKind::SixPosition);
    }

    void excludedSpansStayOutAndRedoWithdraws()
    {
        auto m = *sim::preset(QStringLiteral("paper"));
        m.temperature.enabled = false;
        sim::VirtualImu imu(m, sim::Environment{}, 3);
        QString error;
        calibration::AcquiredPose zUp;
        {
            procedure::SixPositionStepStore s(m_c->db(), m_c->path(), m_unit, m_session, m_step);
            QVERIFY2(s.beginRecording(m.sampleRate, false, SourceKind::Virtual, {}, false, &error), qPrintable(error));
            const SampleBlock b = record(s, imu, sim::Face::ZUp);
            zUp.tStart = b.t.front();
            zUp.tEnd = b.t.back();
            zUp.disturbances.push_back({b.t[200], b.t[399], true}); // 2 s left out
            QVERIFY2(s.markPose(4, zUp, &error), qPrintable(error));
            const SampleBlock x = record(s, imu, sim::Face::XUp);
            QVERIFY(s.markPose(0, {{}, x.t.front(), x.t.back(), {}}, &error));
            QVERIFY(s.markWithdrawn(0, x.t.back() + 0.01, &error)); // redo +x
            QVERIFY2(s.finishRecording(&error), qPrintable(error));
        }
        procedure::SixPositionStepStore again(m_c->db(), m_c->path(), m_unit, m_session, m_step);
        const auto loaded = again.load(&error);
        QVERIFY(!loaded[0].has_value()); // withdrawn
        QVERIFY(loaded[4].has_value());
        QCOMPARE(loaded[4]->stats.n, std::size_t(800));
        QCOMPARE(loaded[4]->disturbances.size(), std::size_t(1));
        QVERIFY(loaded[4]->disturbances[0].excluded);
        QCOMPARE(loaded[4]->stats.label, QStringLiteral("+z"));
        QVERIFY(loaded[4]->stats.mean[2] > 9.7);
        for (int i : {1, 2, 3, 5})
            QVERIFY(!loaded[std::size_t(i)].has_value());
    }

    void resultLinksEveryRecordingUsed()
    {
        auto m = *sim::preset(QStringLiteral("paper"));
        m.temperature.enabled = false;
        sim::VirtualImu imu(m, sim::Environment{}, 4);
        QString error;
        std::vector<calibration::PositionStats> stats(6);
        for (int run = 0; run < 2; ++run) {
            procedure::SixPositionStepStore s(m_c->db(), m_c->path(), m_unit, m_session, m_step);
            QVERIFY(s.beginRecording(m.sampleRate, false, SourceKind::Virtual, {}, false, &error));
            for (int i = run * 3; i < run * 3 + 3; ++i) {
                const SampleBlock b = record(s, imu, sim::kAllFaces[std::size_t(i)]);
                QVERIFY(s.markPose(i, {{}, b.t.front(), b.t.back(), {}}, &error));
            }
            QVERIFY(s.finishRecording(&error));
        }
        procedure::SixPositionStepStore s(m_c->db(), m_c->path(), m_unit, m_session, m_step);
        const auto loaded = s.load(&error);
        for (int i = 0; i < 6; ++i) {
            QVERIFY(loaded[std::size_t(i)].has_value());
            stats[std::size_t(i)] = loaded[std::size_t(i)]->stats;
        }
        const auto r = calibration::sixPosition(stats, {}, &error);
        QVERIFY2(r, qPrintable(error));
        QVERIFY(!s.previousCalibration().has_value());
        const auto id = s.saveResult(*r, {}, &error);
        QVERIFY2(id, qPrintable(error));
        const auto back = ResultRepository(m_c->db(), defaultActor()).byId(*id);
        QCOMPARE(back->inputs.size(), std::size_t(2));
        QCOMPARE(back->coefficients, calibration::sixPositionResultToJson(*r));
        const auto session = SessionRepository(m_c->db(), defaultActor()).byId(m_session);
        QCOMPARE(session->steps.front().status, StepStatus::Done);
        // Another step of the unit sees it as the previous calibration.
        procedure::SixPositionStepStore after(m_c->db(), m_c->path(), m_unit, m_session, session->steps[4].id);
        QCOMPARE(after.previousCalibration()->id, *id);
    }
};

QTEST_GUILESS_MAIN(TestSixPositionStepStore)
#include "tst_sixpositionstepstore.moc"
