// The Campaign tab at three moments of a quick campaign on the virtual IMU: just made, with the
// vibration running (a demo pace of ×50), and run up to the comparison; then a second campaign whose
// static recording was stopped half-way (the interruption banner), the calibration result window,
// the step editor, and a third unit's signal tests at the bench with the virtual device.
// A tool, not a test:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/screenshots/screenshot_campaign OUTPUT_DIR
#include "MainWindow.h"
#include "Shots.h"
#include "NoticeBar.h"
#include "Translations.h"
#include "calibration/CalibrationResultView.h"
#include "procedure/CampaignPage.h"
#include "procedure/Campaign.h"
#include "lab/LabDatabase.h"
#include "procedure/CampaignTimeline.h"
#include "procedure/ComparisonView.h"
#include "procedure/StepEditorDialog.h"
#include "procedure/SignalTestPage.h"
#include "devices/DevicePanel.h"
#include "devices/DeviceSettings.h"

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QTableWidget>
#include <QElapsedTimer>
#include <QProgressBar>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cstdio>
#include <functional>

using namespace imulab;
using shots::pause;
using shots::shoot;

namespace {
bool waitFor(const std::function<bool()> &done, int ms)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < ms)
        QApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("imulab-screenshots"));
    QApplication::setStyle(QStringLiteral("Fusion"));
    ui::installTranslations();
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("screenshots");
    QDir().mkpath(out);
    QTemporaryDir data;
    QSettings().clear();

    ui::MainWindow window;
    window.resize(1580, 960);
    window.show();
    window.openDatabase(data.filePath(QStringLiteral("lab.sqlite")));
    window.notices()->clear();
    auto *page = window.campaignPage();
    window.findChild<QTabWidget *>(QStringLiteral("mainTabs"))->setCurrentWidget(page);
    if (!page->createCampaign(QStringLiteral("AIS-0042"), QStringLiteral("quick")))
        return 1;
    shoot(&window, out, QStringLiteral("campaign-start.png"));
    {
        // The signal-test step's parameters, as Parameters… shows them.
        const store::Step *signal = page->campaign()->step(3);
        ui::StepEditorDialog editor(3, signal->kind, signal->parameters, QStringLiteral("quick"), &window);
        editor.show();
        editor.table()->selectRow(2);
        shoot(&editor, out, QStringLiteral("step-editor.png"));
    }

    // The characterisation before, unpaced; then the vibration at a demo pace.
    auto *factor = page->findChild<QDoubleSpinBox *>(QStringLiteral("campaignTimeFactor"));
    factor->setValue(0);
    while (page->campaign()->nextStep() && page->campaign()->step(*page->campaign()->nextStep())->kind != store::StepKind::Vibration) {
        if (!page->runNext() || !waitFor([page] { return !page->isRunning(); }, 120000))
            return 2;
    }
    factor->setValue(50);
    page->runNext();
    auto *bar = page->findChild<QProgressBar *>(QStringLiteral("campaignProgress"));
    waitFor([bar] { return bar->value() >= 400; }, 60000);
    shoot(&window, out, QStringLiteral("campaign-vibration.png"));
    if (!waitFor([page] { return !page->isRunning(); }, 120000))
        return 3;
    factor->setValue(0);
    page->runAll();
    if (!waitFor([page] { return !page->isRunning(); }, 240000))
        return 4;
    shoot(&window, out, QStringLiteral("campaign-complete.png"));
    {
        // The comparison and verdict, tab by tab.
        page->timeline()->selectRow(7);
        Q_EMIT page->timeline()->cellDoubleClicked(7, ui::CampaignTimeline::Results);
        if (auto *view = page->findChild<ui::ComparisonView *>(QStringLiteral("comparisonView"))) {
            view->resize(1400, 860);
            auto *tabs = view->findChild<QTabWidget *>(QStringLiteral("comparisonTabs"));
            const char *names[] = {"comparison-verdict.png", "comparison-table6.png", "comparison-allan.png", "comparison-signal.png"};
            for (int tab = 0; tab < 4 && tabs; ++tab) {
                tabs->setCurrentIndex(tab);
                shoot(view, out, QLatin1String(names[tab]));
            }
            view->close();
        }
    }
    {
        // The signal tests after the vibration, each run beside the same run before it.
        ui::SignalTestPage after(window.findChild<ui::LabDatabase *>());
        after.resize(1400, 900);
        if (!after.openStep(page->currentSession(), 7))
            return 13;
        after.show();
        after.runTable()->selectRow(0);
        shoot(&after, out, QStringLiteral("signal-tests-after.png"));
        after.runTable()->selectRow(2);
        shoot(&after, out, QStringLiteral("signal-tests-after-sweep.png"));
    }

    // The calibration result of step 1 in its own window.
    page->timeline()->selectRow(0);
    Q_EMIT page->timeline()->cellDoubleClicked(0, ui::CampaignTimeline::Results);
    if (auto *view = page->findChild<ui::CalibrationResultView *>(QStringLiteral("calibrationResultView"))) {
        shoot(view, out, QStringLiteral("calibration-result.png"));
        view->close();
    }

    // Another unit: its static recording stopped half-way, as a power cut would leave it.
    if (!page->createCampaign(QStringLiteral("AIS-0043"), QStringLiteral("quick")))
        return 5;
    factor->setValue(0);
    if (!page->runNext() || !waitFor([page] { return !page->isRunning(); }, 120000))
        return 6;
    factor->setValue(20);
    page->runNext();
    waitFor([bar] { return bar->value() >= 500; }, 60000);
    page->cancelRun();
    if (!waitFor([page] { return !page->isRunning(); }, 60000))
        return 7;
    shoot(&window, out, QStringLiteral("campaign-interrupted.png"));

    // A third unit's signal tests at the bench, with the virtual device: three short runs, measured.
    if (!page->createCampaign(QStringLiteral("AIS-0044"), QStringLiteral("quick")))
        return 8;
    {
        QString error;
        auto c = procedure::Campaign::open(*window.findChild<ui::LabDatabase *>()->connection(), page->currentSession(),
                                           QStringLiteral("screenshots"), &error);
        const QJsonArray runs{
            QJsonObject{{"name", "sine z 0.3 g 2 Hz"}, {"kind", "sine"}, {"axis", "z"}, {"amplitude_g", 0.3}, {"frequency_hz", 2.0}, {"duration_s", 6.0}},
            QJsonObject{{"name", "sine z 0.3 g 8 Hz"}, {"kind", "sine"}, {"axis", "z"}, {"amplitude_g", 0.3}, {"frequency_hz", 8.0}, {"duration_s", 6.0}},
            QJsonObject{{"name", "sweep z 0.3 g 5-10 Hz"}, {"kind", "sweep"}, {"axis", "z"}, {"amplitude_g", 0.3}, {"f1_hz", 5.0},
                        {"f2_hz", 10.0}, {"rate_hz_per_s", 1.0}, {"duration_s", 5.0}}};
        if (!c || !c->setParameters(3, {{"runs", runs}}, &error))
            return 9;
        page->reload();
    }
    auto *device = window.findChild<ui::DevicePanel *>();
    ui::DeviceSettings settings;
    settings.kind = ui::DeviceSettings::Kind::Virtual;
    device->setSettings(settings);
    if (!device->connectDevice())
        return 10;
    page->openBenchTool(3, QStringLiteral("signal tests first, for the screenshots"));
    auto *signal = window.findChild<ui::SignalTestPage *>();
    if (!signal)
        return 11;
    signal->resize(1400, 900);
    for (int run = 0; run < 3; ++run) {
        if (!signal->startRun(run) || !waitFor([signal] { return !signal->isRecording(); }, 30000))
            return 12;
    }
    signal->runTable()->selectRow(1);
    shoot(signal, out, QStringLiteral("signal-tests-sine.png"));
    signal->runTable()->selectRow(2);
    shoot(signal, out, QStringLiteral("signal-tests-sweep.png"));
    device->disconnectDevice();
    return 0;
}
