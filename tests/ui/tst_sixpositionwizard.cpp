// The six-position wizard end to end on the virtual IMU (offscreen): a known error model, a demo time
// factor, the virtual fixture turning the unit; the saved result equals the truth within the noise
// bound; quitting and reopening resumes; already-done, disturbance and comparison paths.
#include "calibration/FixtureControl.h"
#include "calibration/LiveReadout.h"
#include "calibration/PoseTile.h"
#include "calibration/SixPositionPositionsPage.h"
#include "calibration/SixPositionResultPage.h"
#include "calibration/SixPositionWizard.h"
#include "SixPositionTestSupport.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "sim/Presets.h"
#include "units/Units.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace imulab;
using namespace imulab::ui;

namespace {

constexpr int kWait = 120000; // ms: a bound for a hung run, not a timing requirement

using test::knownUnit;

struct Harness
{
    SixPositionWizard wizard;
    explicit Harness(const QString &db, store::StepKind step = store::StepKind::SixPosition, double speed = 20)
    {
        wizard.setVirtualModel(knownUnit());
        wizard.setSourceSpeed(speed); // paced: the virtual unit runs `speed` times faster than real time
        wizard.findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(db);
        wizard.findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("TEST-1"));
        wizard.findChild<QDoubleSpinBox *>(QStringLiteral("dwellMinutes"))->setValue(20);
        wizard.findChild<QDoubleSpinBox *>(QStringLiteral("timeFactor"))->setValue(100); // 12 s of data
        auto *stepBox = wizard.findChild<QComboBox *>(QStringLiteral("step"));
        stepBox->setCurrentIndex(stepBox->findData(int(step)));
        wizard.show();
        wizard.restart(); // refreshes the sessions for the database and unit set above
        stepBox->setCurrentIndex(stepBox->findData(int(step)));
    }
    SixPositionPositionsPage *page() const { return wizard.positionsPage(); }
    calibration::SixPositionProcedure *procedure() const { return wizard.run()->procedure(); }
    bool acquire(int index)
    {
        // The fixture turns the unit once the acquisition runs (after the store was read back).
        if (!QTest::qWaitFor([&] { return !wizard.run()->isLoading() && wizard.run()->source(); }, kWait))
            return false;
        page()->fixture()->turnTo(index);
        return QTest::qWaitFor([&] { return procedure()->acquired(index).has_value(); }, kWait);
    }
};

} // namespace

class TestSixPositionWizard : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void endToEndResultEqualsTheTruth()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        Harness h(db);
        QCOMPARE(h.wizard.currentId(), int(SixPositionWizard::SetupPage));
        h.wizard.next();
        QCOMPARE(h.wizard.currentId(), int(SixPositionWizard::PositionsPage));
        auto *page = h.page();
        page->fixture()->setMaxTiltDeg(0.02); // a levelled plate
        QVERIFY(page->findChild<QLabel *>(QStringLiteral("demoBanner"))->isVisible());
        QVERIFY(page->findChild<QLabel *>(QStringLiteral("demoBanner"))->text().contains(QStringLiteral("×100")));
        QVERIFY(!page->isComplete());
        // Any order.
        for (int i : {4, 1, 2, 5, 0, 3}) {
            QVERIFY(h.acquire(i));
            QCOMPARE(page->tile(i)->state(), calibration::PoseState::Done);
        }
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), kWait);
        QVERIFY(page->readout()->updates() > 0);
        // The readout is refreshed by a timer of at most 100 ms (≥ 10 Hz), independent of the data rate.
        bool tenHertz = false;
        for (auto *t : page->findChildren<QTimer *>(QString(), Qt::FindDirectChildrenOnly))
            tenHertz = tenHertz || (t->isActive() && t->interval() <= 100);
        QVERIFY(tenHertz);
        QVERIFY(page->readout()->tiltText().contains(QStringLiteral("°")));
        h.wizard.next();
        QCOMPARE(h.wizard.currentId(), int(SixPositionWizard::ResultPage));
        const auto id = h.wizard.resultPage()->savedResultId();
        QVERIFY(id.has_value());
        // A demo result says so where it is read, and in what is copied.
        auto *banner = h.wizard.resultPage()->findChild<QLabel *>(QStringLiteral("demoBanner"));
        QVERIFY(banner && banner->isVisible() && banner->text().contains(QStringLiteral("×100")));
        const QString table = h.wizard.resultPage()->tableText();
        QVERIFY(table.contains(QStringLiteral("Demo time factor (1 = real dwell)\t100\t")));
        QVERIFY(table.contains(QStringLiteral("Tilt from the vertical, −x −y −z up")));

        // The stored result against the truth.
        QString error;
        auto c = store::Connection::open(db, store::OpenOptions{}, &error);
        QVERIFY2(c, qPrintable(error));
        const auto r = store::ResultRepository(c->db(), store::defaultActor()).byId(*id, &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->kind, store::ResultKind::Calibration);
        QCOMPARE(r->stepId, std::optional<qint64>(h.wizard.run()->stepId()));
        // 12 s at 100 Hz per position; placement tilt ≤ 0.02°·√2.
        const QString off = test::differenceFromTruth(*r, knownUnit(), 1200, 0.03);
        QVERIFY2(off.isEmpty(), qPrintable(off));
        QCOMPARE(r->coefficients.value(QStringLiteral("input_units")).toObject().value(QStringLiteral("acc")).toString(),
                 QStringLiteral("m/s^2"));
        // The raw recording is linked, with a labelled segment per position.
        QCOMPARE(r->inputs.size(), std::size_t(1));
        store::RecordingRepository recordings(c->db(), store::defaultActor());
        int positions = 0;
        for (const auto &s : recordings.segments(r->inputs[0].recordingId))
            positions += s.kind == store::SegmentKind::Position;
        QCOMPARE(positions, 6);
        QCOMPARE(recordings.byId(r->inputs[0].recordingId)->status, store::RecordingStatus::Complete);

        // Copy to the clipboard.
        h.wizard.findChild<QPushButton *>(QStringLiteral("copyButton"))->click();
        const QString copied = QApplication::clipboard()->text();
        QVERIFY(copied.contains(QStringLiteral("Scale factor")));
        QVERIFY(copied.contains(QStringLiteral("Read-back")));
        QVERIFY(copied.contains(QLatin1Char('\t')));
    }

    void quittingAndReopeningResumes()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        calibration::PositionStats live;
        {
            Harness first(db);
            first.wizard.next();
            for (int i : {0, 3, 4})
                QVERIFY(first.acquire(i));
            live = first.procedure()->acquired(3)->stats;
            first.wizard.reject(); // quit half-way
            QVERIFY(!first.wizard.run()->source());
        }
        Harness second(db);
        second.wizard.next();
        QCOMPARE(second.wizard.currentId(), int(SixPositionWizard::PositionsPage));
        // Read back on a worker: the acquisition waits for it, so no stored face is acquired again.
        QTRY_VERIFY_WITH_TIMEOUT(!second.wizard.run()->isLoading(), kWait);
        QCOMPARE(second.wizard.run()->resumedPoses(), 3);
        QVERIFY(second.page()->findChild<QLabel *>(QStringLiteral("message"))->text().contains(QStringLiteral("Resumed")));
        // Recomputed from the stored samples: the same statistics as acquired live.
        const auto resumed = second.procedure()->acquired(3)->stats;
        QCOMPARE(resumed.n, live.n);
        QVERIFY((resumed.mean - live.mean).norm() < 1e-9);
        for (int i : {0, 3, 4})
            QCOMPARE(second.page()->tile(i)->state(), calibration::PoseState::Done);
        QCOMPARE(second.page()->tile(1)->state(), calibration::PoseState::ToDo);
        // A done face is said so, not re-acquired.
        second.page()->fixture()->turnTo(3);
        QTRY_VERIFY_WITH_TIMEOUT(second.page()->statusText().contains(QStringLiteral("already done")), kWait);
        for (int i : {1, 2, 5})
            QVERIFY(second.acquire(i));
        QTRY_VERIFY_WITH_TIMEOUT(second.page()->isComplete(), kWait);
        second.wizard.next();
        const auto id = second.wizard.resultPage()->savedResultId();
        QVERIFY(id.has_value());
        QString error;
        auto c = store::Connection::open(db, store::OpenOptions{}, &error);
        const auto r = store::ResultRepository(c->db(), store::defaultActor()).byId(*id, &error);
        QCOMPARE(r->inputs.size(), std::size_t(2)); // both runs' recordings

        // The after-vibration step of the same session compares with this one.
        Harness after(db, store::StepKind::SixPositionAfter);
        after.wizard.next();
        QCOMPARE(after.wizard.run()->sessionId(), second.wizard.run()->sessionId());
        QTRY_VERIFY_WITH_TIMEOUT(!after.wizard.run()->isLoading(), kWait);
        QCOMPARE(after.wizard.run()->resumedPoses(), 0);
        for (int i = 0; i < 6; ++i)
            QVERIFY(after.acquire(i));
        QTRY_VERIFY_WITH_TIMEOUT(after.page()->isComplete(), kWait);
        after.wizard.next();
        QVERIFY(after.wizard.resultPage()->tableText().contains(QStringLiteral("Change in bias")));
    }

    void motionDuringTheDwellIsMarkedAndCanBeExcluded()
    {
        QTemporaryDir dir;
        Harness h(dir.filePath(QStringLiteral("lab.sqlite")), store::StepKind::SixPosition, 4);
        h.wizard.next();
        auto *p = h.procedure();
        h.page()->fixture()->turnTo(4);
        QTRY_VERIFY_WITH_TIMEOUT(p->phase() == calibration::SixPositionProcedure::Phase::Acquiring, kWait);
        QTRY_VERIFY_WITH_TIMEOUT(p->status().acquiredSeconds > 3.0, kWait);
        h.page()->fixture()->bump();
        QTRY_VERIFY_WITH_TIMEOUT(p->phase() == calibration::SixPositionProcedure::Phase::Disturbed, kWait);
        auto *exclude = h.page()->findChild<QPushButton *>(QStringLiteral("excludeButton"));
        QVERIFY(!exclude->isHidden());
        QVERIFY(!h.page()->findChild<QLabel *>(QStringLiteral("disturbance"))->text().isEmpty());
        QCOMPARE(h.page()->tile(4)->state(), calibration::PoseState::Acquiring);
        QTRY_VERIFY_WITH_TIMEOUT(p->status().stillStatistic < p->config().stillThreshold, kWait);
        exclude->click();
        QTRY_VERIFY_WITH_TIMEOUT(p->acquired(4).has_value(), kWait);
        QCOMPARE(p->acquired(4)->disturbances.size(), std::size_t(1));
        QVERIFY(p->acquired(4)->disturbances[0].excluded);
        QVERIFY(exclude->isHidden());
        // Redo from the tile: the position is dropped and, still up, acquired again cleanly.
        h.page()->tile(4)->findChild<QPushButton *>(QStringLiteral("redo"))->click();
        QVERIFY(!p->acquired(4).has_value());
        QTRY_VERIFY_WITH_TIMEOUT(p->acquired(4).has_value(), kWait);
        QVERIFY(p->acquired(4)->disturbances.empty());
    }
};

QTEST_MAIN(TestSixPositionWizard)
#include "tst_sixpositionwizard.moc"
