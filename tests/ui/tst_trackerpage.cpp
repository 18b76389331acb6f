// The vibration tracker page, offscreen: a quick campaign's schedule (functional 60 s, endurance
// 300 s, per axis) run on the virtual shaker at × 400 with one injected undertest finds every section
// credited exact to the second, the interrupted one over two runs, the step done and the log on the
// page; the operator's buttons log pause, resume, abort and note, an overtest waits for a decision
// that the Decision button then records; a refused press is said on the page, not in a dialog.
#include "acquisition/Recorder.h"
#include "devices/DevicePanel.h"
#include "devices/DeviceSettings.h"
#include "devices/RecordPanel.h"
#include "lab/LabDatabase.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignTemplate.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"
#include "vibration/AsdPlot.h"
#include "vibration/TrackerPage.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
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

    void stoppingTheVirtualShakerAbortsItsRunAndItGoesOnFromThere()
    {
        ui::LabDatabase db;
        const qint64 session = makeCampaign(db, QStringLiteral("SHAKER-3"));
        ui::TrackerPage page(&db);
        QVERIFY(page.openSession(session));
        page.runVirtualShaker(200);
        QTRY_VERIFY_WITH_TIMEOUT(page.state().sections[1].creditedSeconds > 30, 20000); // into x endurance
        page.setTimeFactor(1);
        const double before = page.state().sections[1].creditedSeconds;
        QTest::qWait(300);
        QVERIFY(page.state().sections[1].creditedSeconds - before < 5); // at real time now
        QTest::mouseClick(child<QPushButton>(page, QStringLiteral("trackerVirtual")), Qt::LeftButton); // stop
        QVERIFY(!page.shakerRunning());
        const auto &stop = page.events().back();
        QCOMPARE(stop.type, vib::EventType::Abort);
        QCOMPARE(stop.reason, vib::Reason::Operator);
        QCOMPARE(page.state().sections[1].status, vib::SectionStatus::Interrupted);
        const double credited = page.state().sections[1].creditedSeconds;
        QTest::qWait(300);
        QCOMPARE(page.state().sections[1].creditedSeconds, credited); // nothing accrues while stopped
        page.runVirtualShaker(2000);
        QTRY_VERIFY_WITH_TIMEOUT(!page.shakerRunning(), 20000);
        QCOMPARE(page.state().sections[1].creditedSeconds, 300.0);
        QCOMPARE(page.state().sections[1].runs, 2);
        QCOMPARE(page.state().remainingSeconds, 0.0);
    }

    void functionalRunsRecordTheBenchDeviceLinkedToTheRun()
    {
        ui::LabDatabase db;
        const qint64 session = makeCampaign(db, QStringLiteral("SHAKER-4"));
        // 20 s sections at × 10: each functional run records about 2 s of the virtual IMU.
        QString error;
        auto c = procedure::Campaign::open(*db.connection(), session, QStringLiteral("test"), &error);
        QJsonObject plan = c->step(4)->parameters;
        QJsonArray sections;
        // y's functional run follows x's at once: its recording starts while x's is still stopping.
        for (const auto &[axis, kind] : {std::pair{"x", "functional"}, {"x", "endurance"}, {"x", "functional"}, {"y", "functional"}})
            sections.append(QJsonObject{{QStringLiteral("axis"), QLatin1String(axis)}, {QStringLiteral("kind"), QLatin1String(kind)},
                                        {QStringLiteral("duration_s"), 20.0}});
        plan.insert(QStringLiteral("sections"), sections);
        QVERIFY2(c->setParameters(4, plan, &error), qPrintable(error));
        ui::DevicePanel device(&db);
        ui::RecordPanel record(&db, &device);
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Virtual;
        device.setSettings(s);
        QVERIFY(device.connectDevice());
        QTRY_VERIFY_WITH_TIMEOUT(device.isConnected(), 10000);
        ui::TrackerPage page(&db);
        page.setBench(&record, &device);
        QVERIFY(page.openSession(session));
        page.runVirtualShaker(10);
        QTRY_VERIFY_WITH_TIMEOUT(!page.shakerRunning(), 30000);
        QTRY_VERIFY_WITH_TIMEOUT(!record.recorder()->isRecording() && page.recordingInProgress() == 0, 10000);
        device.disconnectDevice();
        // Three recordings, one per functional run, in the vibration step, each naming its run.
        store::RecordingFilter inSession;
        inSession.sessionId = session;
        auto recordings = store::RecordingRepository(*db.connection(), {}).list(inSession);
        std::sort(recordings.begin(), recordings.end(), [](const store::Recording &a, const store::Recording &b) { return a.id < b.id; });
        QCOMPARE(recordings.size(), std::size_t(3));
        QStringList notes;
        for (const auto &e : page.events())
            if (e.type == vib::EventType::Note)
                notes << e.text;
        const QStringList axes{"x", "x", "y"}, kinds{"functional-1", "functional-2", "functional-1"};
        for (std::size_t i = 0; i < 3; ++i) {
            const auto &r = recordings[i];
            QCOMPARE(r.stepId.value_or(0), c->step(4)->id);
            QCOMPARE(r.status, store::RecordingStatus::Complete);
            QVERIFY(r.sampleCount > 0);
            const QJsonObject link = r.source.value(QStringLiteral("vibration_run")).toObject();
            QCOMPARE(link.value(QStringLiteral("axis")).toString(), axes[int(i)]);
            QCOMPARE(link.value(QStringLiteral("section")).toString(), kinds[int(i)]);
            QCOMPARE(link.value(QStringLiteral("run")).toInt(), 1);
            const qint64 startEvent = link.value(QStringLiteral("start_event")).toInteger();
            const auto start = std::find_if(page.events().begin(), page.events().end(), [&](const vib::Event &e) { return e.id == startEvent; });
            QVERIFY(start != page.events().end());
            QCOMPARE(start->type, vib::EventType::Start);
            QCOMPARE(vib::sectionName(start->section), link.value(QStringLiteral("section")).toString());
            QVERIFY2(notes.contains(QStringLiteral("IMU recording %1 stored for run 1").arg(r.id)), qPrintable(notes.join('|')));
        }
        QCOMPARE(page.state().remainingSeconds, 0.0);
    }

    void aControlSpectrumIsDrawnOverTheSectionsProfile()
    {
        ui::LabDatabase db;
        const qint64 session = makeCampaign(db, QStringLiteral("SHAKER-5"));
        ui::TrackerPage page(&db);
        QVERIFY(page.openSession(session));
        QVERIFY(!page.showControlSpectrum(m_dir.filePath(QStringLiteral("none.csv"))));
        QVERIFY(page.lastMessage().contains(QStringLiteral("not read")));
        // The paper's functional background, 7 dB low between 100 and 200 Hz: beyond abort there.
        QFile f(m_dir.filePath(QStringLiteral("control.csv")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("f_hz,asd_g2_per_hz\n");
        for (double hz = 20; hz <= 1900; hz *= 1.05)
            f.write(QByteArray::number(hz) + ',' + QByteArray::number(hz > 100 && hz < 200 ? 0.04 / 5.0 : 0.04) + '\n');
        f.close();
        QVERIFY2(page.showControlSpectrum(f.fileName()), qPrintable(page.lastMessage()));
        QVERIFY(page.asdPlot()->comparison());
        QVERIFY(page.asdPlot()->comparison()->abortLines > 0);
        // Measured on x functional's profile: gone once the page shows the endurance section's.
        page.runVirtualShaker(1000);
        QTRY_VERIFY_WITH_TIMEOUT(page.state().sections[1].status == vib::SectionStatus::Running, 10000);
        page.stopVirtualShaker();
        QTRY_VERIFY_WITH_TIMEOUT(!page.asdPlot()->comparison(), 5000);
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
