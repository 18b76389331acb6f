// The vibration tracker page, offscreen: a quick campaign's schedule (functional 60 s, endurance
// 300 s, per axis) run on the virtual shaker at × 400 with one injected undertest finds every section
// credited exact to the second, the interrupted one over two runs, the step done and the log on the
// page; the operator's buttons log pause, resume, abort and note, an overtest waits for a decision
// that the Decision button then records; a refused press is said on the page, not in a dialog.
#include "lab/LabDatabase.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignTemplate.h"
#include "store/Database.h"
#include "store/UnitRepository.h"
#include "vibration/TrackerPage.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
namespace vib = imulab::procedure::vibration;

class TestTrackerPage : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_files = 0;

    /// A quick campaign with its first three steps skipped: the vibration step is next.
    qint64 makeCampaign(ui::LabDatabase &db, const QString &serial)
    {
        if (!db.open(m_dir.filePath(QStringLiteral("lab-%1.sqlite").arg(++m_files))))
            return 0;
        QString error;
        if (!store::UnitRepository(*db.connection(), QStringLiteral("test")).findOrAdd(serial, &error))
            return 0;
        const auto id = procedure::Campaign::create(*db.connection(), serial, *procedure::campaignTemplate(QStringLiteral("quick")),
                                                    QStringLiteral("test"), &error);
        auto c = procedure::Campaign::open(*db.connection(), id.value_or(0), QStringLiteral("test"), &error);
        if (!c)
            return 0;
        for (int n : {1, 2, 3})
            if (!c->skip(n, QStringLiteral("done on the other bench"), &error))
                return 0;
        return *id;
    }
    template <typename T> static T *child(const QWidget &w, const QString &name)
    {
        auto *c = w.findChild<T *>(name);
        if (!c)
            qFatal("no %s", qPrintable(name));
        return c;
    }

private Q_SLOTS:
    void initTestCase() { QSettings().clear(); }

    void theVirtualShakerRunsThePlanCreditedToTheSecond()
    {
        ui::LabDatabase db;
        const qint64 session = makeCampaign(db, QStringLiteral("SHAKER-1"));
        QVERIFY(session > 0);
        ui::TrackerPage page(&db);
        page.resize(1280, 860);
        page.show();
        QVERIFY(page.openSession(session));
        vib::Injection cut;
        cut.section = 1; // x endurance
        cut.atCreditedSeconds = 100;
        cut.reason = vib::Reason::Interlock;
        cut.downSeconds = 120;
        cut.text = QStringLiteral("amplifier interlock");
        page.runVirtualShaker(400, {cut});
        QVERIFY(page.shakerRunning());
        QVERIFY(child<QLabel>(page, QStringLiteral("trackerDemo"))->isVisible());
        QVERIFY(!child<QPushButton>(page, QStringLiteral("trackerStart"))->isEnabled()); // the shaker drives
        // 1260 s of plan and 120 s down at × 400: about 3.5 s.
        QTRY_VERIFY_WITH_TIMEOUT(!page.shakerRunning(), 60000);
        const auto s = page.state();
        QCOMPARE(s.remainingSeconds, 0.0);
        QCOMPARE(s.creditedSeconds, 1260.0);
        for (const auto &sec : s.sections) {
            QCOMPARE(sec.status, vib::SectionStatus::Complete);
            QCOMPARE(sec.creditedSeconds, sec.section.plannedSeconds);
        }
        QCOMPARE(s.sections[1].runs, 2);
        QCOMPARE(s.sections[1].interruptions, 1);
        // The events: a start and a complete per section, and the abort and its restart; exact times.
        const auto &log = page.events();
        QCOMPARE(int(log.size()), 20);
        QCOMPARE(log[3].type, vib::EventType::Abort);
        QCOMPARE(log[2].utc.msecsTo(log[3].utc), qint64(100000));
        QCOMPARE(log[3].utc.msecsTo(log[4].utc), qint64(120000));
        QCOMPARE(log[4].utc.msecsTo(log[5].utc), qint64(200000));
        QCOMPARE(child<QTableWidget>(page, QStringLiteral("trackerLog"))->rowCount(), 20);
        QCOMPARE(child<QTableWidget>(page, QStringLiteral("trackerLog"))->item(3, 5)->text(), QStringLiteral("amplifier interlock"));
        QCOMPARE(child<QProgressBar>(page, QStringLiteral("trackerBarx1"))->value(), 1000);
        QVERIFY(child<QProgressBar>(page, QStringLiteral("trackerBarx1"))->text().contains(QStringLiteral("complete")));
        // The campaign's step is done, with the credited time in its state.
        QString error;
        auto c = procedure::Campaign::open(*db.connection(), session, QStringLiteral("test"), &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->step(4)->status, store::StepStatus::Done);
        QCOMPARE(c->step(4)->state.value(QStringLiteral("credited_s")).toDouble(), 1260.0);
        QCOMPARE(c->enduranceCredited(), 1.0);
        // A page opened later on the same file shows the same schedule, its clock still ahead.
        ui::TrackerPage again(&db);
        QVERIFY(again.openSession(session));
        QCOMPARE(again.state().creditedSeconds, 1260.0);
        QVERIFY(!child<QPushButton>(again, QStringLiteral("trackerStart"))->isEnabled());
    }

    void theOperatorsButtonsLogTheirEvents()
    {
        ui::LabDatabase db;
        const qint64 session = makeCampaign(db, QStringLiteral("SHAKER-2"));
        ui::TrackerPage page(&db);
        page.show();
        QVERIFY(page.openSession(session));
        auto *start = child<QPushButton>(page, QStringLiteral("trackerStart"));
        auto *pause = child<QPushButton>(page, QStringLiteral("trackerPause"));
        auto *resume = child<QPushButton>(page, QStringLiteral("trackerResume"));
        QVERIFY(start->isEnabled() && !pause->isEnabled() && !resume->isEnabled());
        QVERIFY(!page.pause()); // nothing runs: refused, said on the page
        QVERIFY(!page.lastMessage().isEmpty());
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(page.state().sections[0].status, vib::SectionStatus::Running);
        QVERIFY(pause->isEnabled() && !start->isEnabled());
        QTest::mouseClick(pause, Qt::LeftButton);
        QCOMPARE(page.state().sections[0].status, vib::SectionStatus::Paused);
        QVERIFY(resume->isEnabled());
        QTest::mouseClick(resume, Qt::LeftButton);
        QCOMPARE(page.state().sections[0].status, vib::SectionStatus::Running);
        QVERIFY(page.note(QStringLiteral("fixture re-torqued")));
        // An overtest: everything waits for a decision, which the Decision button records.
        QVERIFY(page.abort(vib::Reason::AbortLimit, 6.2, QStringLiteral("notch at 1450 Hz")));
        QCOMPARE(page.state().pendingDecision.value_or(-1), 0);
        QVERIFY(!start->isEnabled());
        QVERIFY(child<QPushButton>(page, QStringLiteral("trackerDecision"))->isEnabled());
        QVERIFY(!page.start());
        QVERIFY2(page.lastMessage().contains(QStringLiteral("waits for a decision")), qPrintable(page.lastMessage()));
        QVERIFY(page.decide(QStringLiteral("continue: control accelerometer re-glued")));
        QVERIFY(!page.state().pendingDecision);
        QVERIFY(start->isEnabled());
        // An undertest: the next start goes on with the same section.
        QVERIFY(page.start());
        QVERIFY(page.abort(vib::Reason::PowerLoss, std::nullopt, QStringLiteral("mains")));
        QCOMPARE(page.state().sections[0].interruptions, 1);
        QCOMPARE(page.state().sections[0].runs, 2);
        QCOMPARE(int(page.events().size()), 8); // start, pause, resume, note, abort, decision, start, abort
        QCOMPARE(child<QTableWidget>(page, QStringLiteral("trackerLog"))->rowCount(), 8);
        for (const auto &e : page.events())
            QCOMPARE(e.operatorName, store::defaultActor());
    }
};

QTEST_MAIN(TestTrackerPage)
#include "tst_trackerpage.moc"
