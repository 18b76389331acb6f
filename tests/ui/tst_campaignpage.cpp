// The Campaign tab: a quick campaign made on the page runs unpaced on the virtual IMU up to the
// comparison, its recordings and results listed per step; a new page on the same file resumes it;
// a skip needs a reason and stores it; an out-of-order start asks for one.
#include "acquisition/Recorder.h"
#include "devices/DevicePanel.h"
#include "devices/DeviceSettings.h"
#include "devices/RecordPanel.h"
#include "lab/LabDatabase.h"
#include "calibration/CalibrationResultView.h"
#include "allan/AllanPlot.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignPage.h"
#include "procedure/CampaignComparison.h"
#include "procedure/CampaignTimeline.h"
#include "procedure/CompareResultsDialog.h"
#include "procedure/ComparisonView.h"
#include "procedure/SignalTestPage.h"
#include "store/Database.h"
#include "store/ReportRepository.h"
#include "store/Entities.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace imulab;

class TestCampaignPage : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_files = 0;

    QString freshPath() { return m_dir.filePath(QStringLiteral("lab-%1.sqlite").arg(++m_files)); }

    /// A bench with the virtual device connected and a quick campaign whose static step plans 1 s of
    /// warm-up and `seconds` of recording (step 1 skipped).
    struct Bench
    {
        ui::LabDatabase db;
        std::unique_ptr<ui::DevicePanel> device;
        std::unique_ptr<ui::RecordPanel> record;
        std::unique_ptr<ui::CampaignPage> page;
        qint64 session = 0;
    };
    bool makeBench(Bench &b, double seconds)
    {
        if (!b.db.open(freshPath()))
            return false;
        b.device = std::make_unique<ui::DevicePanel>(&b.db);
        b.record = std::make_unique<ui::RecordPanel>(&b.db, b.device.get());
        b.page = std::make_unique<ui::CampaignPage>(&b.db);
        b.page->setBench(b.record.get(), b.device.get());
        b.session = makeCampaign(*b.page, QStringLiteral("BENCH-1"), QStringLiteral("quick"));
        if (b.session <= 0 || !b.page->skipStep(1, QStringLiteral("done on Monday")))
            return false;
        QJsonObject plan = b.page->campaign()->step(2)->parameters;
        plan.insert(QStringLiteral("warmup_s"), 1.0);
        plan.insert(QStringLiteral("duration_s"), seconds);
        QString error;
        auto editable = procedure::Campaign::open(*b.db.connection(), b.session, QStringLiteral("t"), &error);
        if (!editable || !editable->setParameters(2, plan, &error))
            return false;
        b.page->reload();
        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Virtual;
        b.device->setSettings(s);
        return b.device->connectDevice();
    }


    template <typename T> static T *child(const QWidget &w, const char *name)
    {
        auto *c = w.findChild<T *>(QLatin1String(name));
        if (!c)
            qFatal("no %s", name);
        return c;
    }

    /// Makes a campaign the way a technician does: serial, template, the button.
    static qint64 makeCampaign(ui::CampaignPage &page, const QString &serial, const QString &templateName)
    {
        child<QLineEdit>(page, "campaignSerial")->setText(serial);
        auto *templates = child<QComboBox>(page, "campaignTemplate");
        templates->setCurrentIndex(templates->findData(templateName));
        QTest::mouseClick(child<QPushButton>(page, "campaignNew"), Qt::LeftButton);
        return page.currentSession();
    }

    static store::StepStatus statusOf(const ui::CampaignPage &page, int position)
    {
        return page.campaign()->step(position)->status;
    }

private Q_SLOTS:
    void initTestCase() { QSettings().clear(); }

    void thePapersSignalRunsBeforeAndAfterTheVibrationShowTheDamage()
    {
        // The paper template's signal tests (ten runs per axis) on the virtual IMU, the vibration
        // between them run in full; the characterisation steps are skipped to keep it short.
        ui::LabDatabase db;
        QVERIFY(db.open(freshPath()));
        ui::CampaignPage page(&db);
        const qint64 session = makeCampaign(page, QStringLiteral("PAPER-SIG"), QStringLiteral("paper"));
        QVERIFY2(session > 0, qPrintable(page.lastMessage()));
        for (int position : {1, 2, 5, 6})
            QVERIFY(page.skipStep(position, QStringLiteral("signal tests only, for this test")));
        child<QDoubleSpinBox>(page, "campaignTimeFactor")->setValue(0);
        QVERIFY(page.runAll());
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRunning(), 240000);
        for (int position : {3, 4, 7})
            QVERIFY2(statusOf(page, position) == store::StepStatus::Done, qPrintable(page.lastMessage()));
        const auto signalResults = [&](int position) {
            std::map<QString, QJsonObject> byRun;
            for (const auto &r : page.campaign()->results(position))
                if (r.kind == store::ResultKind::SignalTest)
                    byRun[r.parameters.value(QStringLiteral("run")).toObject().value(QStringLiteral("name")).toString()] = r.coefficients;
            return byRun;
        };
        const auto before = signalResults(3), after = signalResults(7);
        QCOMPARE(before.size(), std::size_t(30));
        QCOMPARE(after.size(), std::size_t(30));
        // Every run was read beside the virtual reference accelerometer, which saw the commanded motion.
        for (const auto *runs : {&before, &after})
            for (const auto &[name, figures] : *runs) {
                const QJsonObject ref = figures.value(QStringLiteral("reference")).toObject();
                QVERIFY2(std::fabs(ref.value(QStringLiteral("amplitude")).toDouble() / figures.value(QStringLiteral("commanded_amplitude")).toDouble() - 1) < 0.02,
                         qPrintable(name));
                QVERIFY2(ref.value(QStringLiteral("delay_s")).toDouble() > 0, qPrintable(name)); // the unit reads late
            }
        // The damaged unit reads every low-frequency sine with more harmonics and a less steady amplitude.
        for (const char *name : {"sine x 0.02 g 1.5 Hz", "sine y 0.02 g 2 Hz", "sine z 0.3 g 6 Hz"}) {
            const QJsonObject b = before.at(QLatin1String(name)), a = after.at(QLatin1String(name));
            QVERIFY2(a.value(QStringLiteral("thd")).toDouble() > 5 * b.value(QStringLiteral("thd")).toDouble(), name);
            QVERIFY2(a.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv")).toDouble() >
                         2 * b.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv")).toDouble(),
                     name);
        }
        // The 5 Hz front end: 8 Hz reads lower than 6 Hz, before and after alike.
        for (const auto *runs : {&before, &after})
            QVERIFY(runs->at(QStringLiteral("sine z 0.3 g 8 Hz")).value(QStringLiteral("amplitude")).toDouble() <
                    runs->at(QStringLiteral("sine z 0.3 g 6 Hz")).value(QStringLiteral("amplitude")).toDouble());
        // The signal-test window of the after step shows each run beside the same run before.
        ui::SignalTestPage window(&db);
        QVERIFY2(window.openStep(session, 7), qPrintable(window.lastMessage()));
        const int beforeColumn = 5;
        QCOMPARE(window.runTable()->horizontalHeaderItem(beforeColumn)->text(), QStringLiteral("Before vibration"));
        QVERIFY(!window.runTable()->isColumnHidden(beforeColumn));
        for (int row = 0; row < window.runTable()->rowCount(); ++row)
            QVERIFY2(window.runTable()->item(row, beforeColumn)->text().contains(QStringLiteral(" g (now ")),
                     qPrintable(window.runTable()->item(row, beforeColumn)->text()));
        window.runTable()->selectRow(0);
        QVERIFY(window.findChild<QLabel *>(QStringLiteral("signalFigures"))->text().contains(QStringLiteral("Before the vibration")));
        ui::SignalTestPage beforeWindow(&db);
        QVERIFY(beforeWindow.openStep(session, 3));
        QVERIFY(beforeWindow.runTable()->isColumnHidden(beforeColumn));
    }

    void runAllRunsTheQuickCampaignThroughTheComparisonAndAReopenedPageResumesIt()
    {
        const QString path = freshPath();
        qint64 session = 0;
        QString shownBefore;
        {
            ui::LabDatabase db;
            QVERIFY(db.open(path));
            ui::CampaignPage page(&db);
            page.resize(1500, 800);
            page.show();
            QCOMPARE(page.currentSession(), qint64(0)); // an empty database: nothing to resume
            session = makeCampaign(page, QStringLiteral("V1"), QStringLiteral("quick"));
            QVERIFY2(session > 0, qPrintable(page.lastMessage()));
            QCOMPARE(page.campaign()->unitSerial(), QStringLiteral("V1"));
            QCOMPARE(page.timeline()->rowCount(), 8);
            QCOMPARE(child<QComboBox>(page, "campaignChooser")->currentData().toLongLong(), session);
            // The next step is step 1, highlighted; nothing has run.
            QVERIFY(page.timeline()->item(0, ui::CampaignTimeline::Position)->text().contains(QStringLiteral("▶")));
            QVERIFY(page.timeline()->item(0, ui::CampaignTimeline::Position)->font().bold());
            QVERIFY(!page.timeline()->item(1, ui::CampaignTimeline::Position)->font().bold());
            QVERIFY(page.timeline()->recordingIds(0).empty());

            auto *factor = child<QDoubleSpinBox>(page, "campaignTimeFactor");
            QVERIFY(!child<QLabel>(page, "campaignDemoNote")->text().contains(QStringLiteral("DEMO")));
            factor->setValue(0);
            QVERIFY(child<QLabel>(page, "campaignDemoNote")->text().contains(QStringLiteral("DEMO")));

            auto *runAll = child<QPushButton>(page, "campaignRunAll");
            QVERIFY(runAll->isEnabled());
            QTest::mouseClick(runAll, Qt::LeftButton);
            QVERIFY(page.isRunning());
            QVERIFY(!runAll->isEnabled());
            QVERIFY(child<QPushButton>(page, "campaignCancel")->isEnabled());
            QTRY_VERIFY_WITH_TIMEOUT(!page.isRunning(), 120000);
            QVERIFY2(page.lastMessage().contains(QStringLiteral("The campaign is complete")), qPrintable(page.lastMessage()));

            for (int position = 1; position <= 8; ++position)
                QVERIFY2(statusOf(page, position) == store::StepStatus::Done, qPrintable(QString::number(position)));
            QVERIFY(page.campaign()->complete());
            // The comparison ran last, on what the others stored, and says the damaged unit is degraded.
            const auto verdict = page.campaign()->currentResult(8, store::ResultKind::Comparison);
            QVERIFY(verdict);
            QVERIFY2(verdict->coefficients.value(QStringLiteral("verdict")).toString().startsWith(QStringLiteral("degraded")),
                     qPrintable(verdict->coefficients.value(QStringLiteral("verdict")).toString()));
            QVERIFY(!child<QPushButton>(page, "campaignNext")->isEnabled());
            QVERIFY2(page.lastMessage().contains(QStringLiteral("Verdict: degraded")), qPrintable(page.lastMessage()));
            // A double-click on it opens the comparison as stored: Table 6, the Allan overlays, the criteria.
            page.timeline()->selectRow(7);
            Q_EMIT page.timeline()->cellDoubleClicked(7, ui::CampaignTimeline::Results);
            auto *comparison = page.findChild<ui::ComparisonView *>(QStringLiteral("comparisonView"));
            QVERIFY(comparison);
            QCOMPARE(comparison->verdictText(), verdict->coefficients.value(QStringLiteral("verdict")).toString());
            QCOMPARE(comparison->calibrationTable()->rowCount(), 4); // x, y, z and the spreads
            QVERIFY2(comparison->calibrationTable()->item(3, 2)->text().startsWith(QStringLiteral("2.9")),
                     qPrintable(comparison->calibrationTable()->item(3, 2)->text())); // the paper's 2.955 mg after
            QVERIFY(comparison->criteriaTable()->rowCount() >= 7);
            QCOMPARE(comparison->plots().size(), 3);
            for (const auto *plot : comparison->plots())
                QCOMPARE(plot->curves().size(), 2);
            QVERIFY(comparison->allanTable()->rowCount() >= 7); // six channels and the accelerometers' mean
            QCOMPARE(comparison->coefficientTable()->rowCount(), 6 * 5); // Q, N, B, K, R of each channel
            QCOMPARE(comparison->coefficientTable()->item(1, 1)->text(), QStringLiteral("N"));
            QCOMPARE(comparison->coefficientTable()->item(1, 6)->text(), QStringLiteral("m/s²/√Hz"));
            QVERIFY(comparison->text().startsWith(QStringLiteral("Verdict: degraded")));
            const QString csvPath = QFileInfo(path).dir().filePath(QStringLiteral("comparison.csv"));
            QString csvError;
            QVERIFY2(comparison->exportCsv(csvPath, &csvError), qPrintable(csvError));
            QFile csv(csvPath);
            QVERIFY(csv.open(QIODevice::ReadOnly));
            QVERIFY(csv.readAll().startsWith("verdict,\"degraded"));
            comparison->close();
            // The report button's work: the PDF written, recorded as issued, said on the page.
            const QString pdfPath = QFileInfo(path).dir().filePath(QStringLiteral("campaign.pdf"));
            auto *reportButton = child<QPushButton>(page, "campaignReport");
            QVERIFY(reportButton->isEnabled());
            const auto issued = page.writeReport(pdfPath);
            QVERIFY2(issued, qPrintable(page.lastMessage()));
            QVERIFY(QFileInfo(pdfPath).size() == issued->bytes && issued->pages >= 10);
            QVERIFY2(page.lastMessage().contains(issued->sha256), qPrintable(page.lastMessage()));
            QCOMPARE(store::ReportRepository(*db.connection(), QStringLiteral("x")).forSession(page.campaign()->session().id).size(), std::size_t(1));
            QVERIFY(!page.writeReport(QStringLiteral("/nonexistent-folder/campaign.pdf")));
            QVERIFY2(page.lastMessage().startsWith(QStringLiteral("No report: ")), qPrintable(page.lastMessage()));
            // Any two results of the unit chosen by hand: the campaign's own come preselected, and
            // compare the same way, unstored; half a pair is refused.
            ui::CompareResultsDialog byHand(&db, page.campaign()->session().unitId, procedure::campaignInputs(*page.campaign()), &page);
            const auto chosen = byHand.chosen();
            QVERIFY(chosen.calibrationBefore && chosen.calibrationAfter && chosen.allanBefore && chosen.allanAfter);
            QVERIFY(byHand.compare());
            const auto views = page.findChildren<ui::ComparisonView *>(QStringLiteral("comparisonView"));
            QVERIFY(!views.isEmpty());
            auto *unstored = views.last();
            QVERIFY(unstored->windowTitle().contains(QStringLiteral("not stored")));
            QVERIFY2(unstored->verdictText().startsWith(QStringLiteral("degraded: bias spread")), qPrintable(unstored->verdictText()));
            QCOMPARE(unstored->calibrationTable()->item(3, 2)->text(), comparison->calibrationTable()->item(3, 2)->text());
            unstored->close();
            auto *afterBox = byHand.findChildren<QComboBox *>().at(1);
            afterBox->setCurrentIndex(0);
            QVERIFY(!byHand.compare());
            QVERIFY2(byHand.problem().contains(QStringLiteral("both results of a pair")), qPrintable(byHand.problem()));

            // Every step's recordings and results are in its row, as the store has them.
            int withRecordings = 0;
            for (int row = 0; row < 7; ++row) {
                const int position = page.timeline()->positionAt(row);
                QCOMPARE(position, row + 1);
                const store::Step &s = *page.campaign()->step(position);
                std::vector<qint64> stored;
                for (const auto &r : page.campaign()->recordings(position))
                    stored.push_back(r.id);
                QCOMPARE(page.timeline()->recordingIds(row), stored);
                for (qint64 id : stored)
                    QVERIFY(page.timeline()->item(row, ui::CampaignTimeline::Recordings)->text().contains(QString::number(id)));
                if (s.kind != store::StepKind::Vibration) {
                    QVERIFY2(!stored.empty(), qPrintable(QString::number(position)));
                    ++withRecordings;
                }
                std::vector<qint64> results;
                for (const auto &r : page.campaign()->results(position))
                    results.push_back(r.id);
                QCOMPARE(page.timeline()->resultIds(row), results);
                const bool characterises = s.kind == store::StepKind::SixPosition || s.kind == store::StepKind::SixPositionAfter ||
                                           s.kind == store::StepKind::StaticAllan || s.kind == store::StepKind::StaticAllanAfter;
                if (characterises) {
                    QVERIFY2(!results.empty(), qPrintable(QString::number(position)));
                    for (qint64 id : results)
                        QVERIFY(page.timeline()->item(row, ui::CampaignTimeline::Results)->text().contains(QString::number(id)));
                }
                QVERIFY(!page.timeline()->item(row, ui::CampaignTimeline::Started)->text().isEmpty());
                QVERIFY(!page.timeline()->item(row, ui::CampaignTimeline::Ended)->text().isEmpty());
                QVERIFY(!page.timeline()->item(row, ui::CampaignTimeline::Took)->text().isEmpty());
            }
            QCOMPARE(withRecordings, 6);
            QVERIFY(child<QLabel>(page, "campaignSummary")->text().startsWith(QStringLiteral("8/8")));

            // A double-click on a step's recording asks Review for it.
            QSignalSpy review(&page, &ui::CampaignPage::reviewRequested);
            const int sixRow = 0;
            QCOMPARE(page.timeline()->recordingIds(sixRow).size(), std::size_t(1));
            Q_EMIT page.timeline()->cellDoubleClicked(sixRow, ui::CampaignTimeline::Recordings);
            QCOMPARE(review.count(), 1);
            QCOMPARE(review.first().first().toLongLong(), page.timeline()->recordingIds(sixRow).front());
            // One on a static step's result asks the Allan view for it, with its recording.
            QSignalSpy allan(&page, &ui::CampaignPage::allanResultRequested);
            const int staticRow = 1;
            QCOMPARE(page.timeline()->resultIds(staticRow).size(), std::size_t(1));
            Q_EMIT page.timeline()->cellDoubleClicked(staticRow, ui::CampaignTimeline::Results);
            QCOMPARE(allan.count(), 1);
            QCOMPARE(allan.first().at(0).toLongLong(), page.timeline()->resultIds(staticRow).front());
            QCOMPARE(allan.first().at(1).toLongLong(), page.timeline()->recordingIds(staticRow).front());
            // One on a calibration result opens it in its own window: every figure with its unit, as stored.
            Q_EMIT page.timeline()->cellDoubleClicked(sixRow, ui::CampaignTimeline::Results);
            QCOMPARE(allan.count(), 1);
            auto *view = page.findChild<ui::CalibrationResultView *>(QStringLiteral("calibrationResultView"));
            QVERIFY(view);
            QVERIFY(view->isVisible());
            const auto stored = page.campaign()->currentResult(1, store::ResultKind::Calibration);
            QVERIFY(stored);
            QVERIFY(view->windowTitle().contains(QString::number(stored->id)));
            const QJsonArray bias = stored->coefficients.value(QStringLiteral("bias")).toArray();
            const QStringList lines = view->tableText().split(QLatin1Char('\n'));
            QCOMPARE(lines.value(1), QStringLiteral("Bias (on-axis, eq. 4)\t%1\t%2\t%3\tmg")
                                         .arg(bias[0].toDouble() / 9.80665e-3, 0, 'f', 3)
                                         .arg(bias[1].toDouble() / 9.80665e-3, 0, 'f', 3)
                                         .arg(bias[2].toDouble() / 9.80665e-3, 0, 'f', 3));
            QVERIFY(view->tableText().contains(QStringLiteral("Scale factor S = M_ii − 1")));
            QVERIFY(view->tableText().contains(QStringLiteral("\t°/h")));
            QVERIFY2(child<QLabel>(*view, "calibrationResultOrigin")->text().contains(QStringLiteral("DEMO")),
                     qPrintable(child<QLabel>(*view, "calibrationResultOrigin")->text())); // made unpaced
            view->close();
            shownBefore = child<QLabel>(page, "campaignSummary")->text();
        }
        // Reopening: a new database object and page on the same file come back to the same campaign.
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        ui::CampaignPage again(&db);
        QCOMPARE(again.currentSession(), session);
        QCOMPARE(child<QLabel>(again, "campaignSummary")->text(), shownBefore);
        for (int position = 1; position <= 8; ++position)
            QCOMPARE(statusOf(again, position), store::StepStatus::Done);
        QCOMPARE(again.timeline()->positionAt(7), 8);
        for (int row = 0; row < 7; ++row) {
            std::vector<qint64> stored;
            for (const auto &r : again.campaign()->recordings(row + 1))
                stored.push_back(r.id);
            QCOMPARE(again.timeline()->recordingIds(row), stored);
        }
    }

    void aSkipNeedsAReasonAndStoresIt()
    {
        const QString path = freshPath();
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        ui::CampaignPage page(&db);
        const qint64 session = makeCampaign(page, QStringLiteral("V2"), QStringLiteral("quick"));
        QVERIFY(session > 0);
        // The button asks for the reason; an empty one is refused by the campaign and said.
        QString asked;
        page.setReasonPrompt([&asked](const QString &title, const QString &) {
            asked = title;
            return std::optional<QString>(QString());
        });
        page.timeline()->selectRow(1);
        QTest::mouseClick(child<QPushButton>(page, "campaignSkip"), Qt::LeftButton);
        QVERIFY(asked.contains(QStringLiteral("2")));
        QCOMPARE(statusOf(page, 2), store::StepStatus::Pending);
        QVERIFY2(page.lastMessage().contains(QStringLiteral("reason")), qPrintable(page.lastMessage()));
        // Cancelling the dialog changes nothing either.
        page.setReasonPrompt([](const QString &, const QString &) { return std::optional<QString>(); });
        QTest::mouseClick(child<QPushButton>(page, "campaignSkip"), Qt::LeftButton);
        QCOMPARE(statusOf(page, 2), store::StepStatus::Pending);
        // With a reason it is skipped, and the reason stored and shown.
        page.setReasonPrompt([](const QString &, const QString &) { return std::optional<QString>(QStringLiteral("no turntable today")); });
        QTest::mouseClick(child<QPushButton>(page, "campaignSkip"), Qt::LeftButton);
        QCOMPARE(statusOf(page, 2), store::StepStatus::Skipped);
        QCOMPARE(page.timeline()->item(1, ui::CampaignTimeline::Reason)->text(), QStringLiteral("no turntable today"));
        QString error;
        auto stored = procedure::Campaign::open(*db.connection(), session, QStringLiteral("t"), &error);
        QVERIFY2(stored, qPrintable(error));
        QCOMPARE(stored->step(2)->status, store::StepStatus::Skipped);
        QCOMPARE(stored->step(2)->reason, QStringLiteral("no turntable today"));
    }

    void anOutOfOrderStartAsksForAReason()
    {
        const QString path = freshPath();
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        ui::CampaignPage page(&db);
        QVERIFY(makeCampaign(page, QStringLiteral("V3"), QStringLiteral("quick")) > 0);
        // Starting a skipped step again is out of order: the page asks why, and a cancel starts nothing.
        QVERIFY(page.skipStep(1, QStringLiteral("fixture busy")));
        int prompts = 0;
        page.setReasonPrompt([&prompts](const QString &, const QString &) {
            ++prompts;
            return std::optional<QString>(); // the technician cancels
        });
        page.timeline()->selectRow(0);
        QTest::mouseClick(child<QPushButton>(page, "campaignRedo"), Qt::LeftButton);
        QCOMPARE(prompts, 1);
        QCOMPARE(statusOf(page, 1), store::StepStatus::Skipped);
        QVERIFY(!page.isRunning());
        // A skip without a reason is refused whichever the step.
        QVERIFY(!page.skipStep(3, QString()));
        QCOMPARE(statusOf(page, 3), store::StepStatus::Pending);
    }

    void aBenchStepOpensItsToolBoundToTheStepAndIsDoneOnlyWithItsData()
    {
        const QString path = freshPath();
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        ui::CampaignPage page(&db);
        const qint64 session = makeCampaign(page, QStringLiteral("HW-1"), QStringLiteral("quick"));
        QVERIFY(session > 0);
        QVERIFY(page.skipStep(1, QStringLiteral("calibrated yesterday")));
        QSignalSpy tool(&page, &ui::CampaignPage::benchToolRequested);
        page.timeline()->selectRow(1); // the static recording
        QVERIFY(child<QPushButton>(page, "campaignBenchTool")->isEnabled());
        QVERIFY(!child<QPushButton>(page, "campaignMarkDone")->isEnabled()); // not running yet
        QTest::mouseClick(child<QPushButton>(page, "campaignBenchTool"), Qt::LeftButton);
        QCOMPARE(tool.count(), 1);
        QCOMPARE(tool.first().at(0).toLongLong(), session);
        QCOMPARE(tool.first().at(1).toString(), QStringLiteral("HW-1"));
        QCOMPARE(tool.first().at(2).toInt(), 2);
        QCOMPARE(tool.first().at(3).value<store::StepKind>(), store::StepKind::StaticAllan);
        QCOMPARE(statusOf(page, 2), store::StepStatus::Running);
        // Done without its recording and its Allan result: refused, and said why.
        page.timeline()->selectRow(1);
        QVERIFY(child<QPushButton>(page, "campaignMarkDone")->isEnabled());
        QTest::mouseClick(child<QPushButton>(page, "campaignMarkDone"), Qt::LeftButton);
        QCOMPARE(statusOf(page, 2), store::StepStatus::Running);
        QVERIFY2(page.lastMessage().contains(QStringLiteral("no recording")), qPrintable(page.lastMessage()));
        // The vibration's bench tool is the tracker; the comparison has none.
        page.timeline()->selectRow(3);
        QVERIFY(child<QPushButton>(page, "campaignBenchTool")->isEnabled());
        page.timeline()->selectRow(7);
        QVERIFY(!child<QPushButton>(page, "campaignBenchTool")->isEnabled());
    }

    void aStaticStepRecordsAtTheBenchForItsPlannedTimeAndStoresItsAllanResult()
    {
        Bench b;
        QVERIFY(makeBench(b, 4.0));
        ui::CampaignPage &page = *b.page;
        QTRY_VERIFY_WITH_TIMEOUT(b.device->state() == io::ImuSource::State::Running, 10000);
        QSignalSpy tool(&page, &ui::CampaignPage::benchToolRequested);
        QVERIFY2(page.openBenchTool(2), qPrintable(page.lastMessage()));
        QCOMPARE(tool.count(), 0); // it runs here, not in another tool
        QVERIFY(page.isRunning());
        QCOMPARE(statusOf(page, 2), store::StepStatus::Running);
        QVERIFY(!b.record->recorder()->isRecording()); // warming up
        QTRY_VERIFY_WITH_TIMEOUT(b.record->recorder()->isRecording(), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRunning(), 60000);
        QVERIFY2(statusOf(page, 2) == store::StepStatus::Done, qPrintable(page.lastMessage()));
        const auto recordings = page.campaign()->recordings(2);
        QCOMPARE(recordings.size(), std::size_t(1));
        QCOMPARE(recordings[0].status, store::RecordingStatus::Complete);
        QVERIFY2(recordings[0].tLast && recordings[0].tFirst && *recordings[0].tLast - *recordings[0].tFirst > 3.0,
                 qPrintable(QString::number(recordings[0].sampleCount)));
        const auto result = page.campaign()->currentResult(2, store::ResultKind::Allan);
        QVERIFY(result);
        QCOMPARE(result->inputs.at(0).recordingId, recordings[0].id);
        b.device->disconnectDevice();
    }

    void aStaticStepStoppedAtTheBenchKeepsItsRecordingAsInterrupted()
    {
        Bench b;
        QVERIFY(makeBench(b, 600.0));
        ui::CampaignPage &page = *b.page;
        QTRY_VERIFY_WITH_TIMEOUT(b.device->state() == io::ImuSource::State::Running, 10000);
        QVERIFY2(page.openBenchTool(2), qPrintable(page.lastMessage()));
        QTRY_VERIFY_WITH_TIMEOUT(b.record->recorder()->samplesCommitted() > 100, 10000);
        page.cancelRun();
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRunning(), 20000);
        QCOMPARE(statusOf(page, 2), store::StepStatus::Running); // to go on, or to redo
        const auto recordings = page.campaign()->recordings(2);
        QCOMPARE(recordings.size(), std::size_t(1));
        QCOMPARE(recordings[0].status, store::RecordingStatus::Interrupted);
        QVERIFY(recordings[0].sampleCount > 100);
        QVERIFY(!page.campaign()->currentResult(2, store::ResultKind::Allan));
        QVERIFY2(page.lastMessage().contains(QStringLiteral("kept")), qPrintable(page.lastMessage()));
        b.device->disconnectDevice();

        // Shown as interrupted, here and on a page opened later (a restart of the app): nothing runs
        // on until the technician chooses.
        auto *bar = child<QWidget>(page, "campaignInterruption");
        QVERIFY(bar->isVisibleTo(&page));
        QVERIFY2(child<QLabel>(page, "campaignInterruptionText")->text().contains(QStringLiteral("interrupted")),
                 qPrintable(child<QLabel>(page, "campaignInterruptionText")->text()));
        QVERIFY(!child<QPushButton>(page, "campaignNext")->isEnabled());
        ui::CampaignPage reopened(&b.db);
        reopened.openCampaign(b.session);
        QVERIFY(child<QWidget>(reopened, "campaignInterruption")->isVisibleTo(&reopened));

        // Continue: the rest is recorded (here on the virtual IMU, unpaced) and analysed joined.
        child<QPushButton>(reopened, "campaignContinue")->click();
        QVERIFY(!child<QWidget>(reopened, "campaignInterruption")->isVisibleTo(&reopened));
        QVERIFY2(reopened.lastMessage().contains(QStringLiteral("still missing")), qPrintable(reopened.lastMessage()));
        child<QDoubleSpinBox>(reopened, "campaignTimeFactor")->setValue(0);
        QVERIFY(child<QPushButton>(reopened, "campaignNext")->isEnabled());
        child<QPushButton>(reopened, "campaignNext")->click();
        QTRY_VERIFY_WITH_TIMEOUT(statusOf(reopened, 2) == store::StepStatus::Done, 60000);
        const auto result = reopened.campaign()->currentResult(2, store::ResultKind::Allan);
        QVERIFY(result);
        QCOMPARE(result->inputs.size(), std::size_t(2));
        QCOMPARE(result->parameters.value(QStringLiteral("joined_recordings")).toArray().size(), 2);
    }
};

QTEST_MAIN(TestCampaignPage)
#include "tst_campaignpage.moc"
