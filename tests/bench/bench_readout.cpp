// The six-position wizard's live readout on the virtual IMU at real time: how often it is refreshed
// and the longest pause between two refreshes (a stutter), while the fixture turns the unit from face
// to face. Run: QT_QPA_PLATFORM=offscreen bench_readout [seconds]
#include "CpuClock.h"
#include "calibration/FixtureControl.h"
#include "calibration/LiveReadout.h"
#include "calibration/SixPositionPositionsPage.h"
#include "calibration/SixPositionWizard.h"
#include "sim/Presets.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace imulab;

using bench::cpuSeconds;

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setStyle(QStringLiteral("Fusion"));
    const double seconds = argc > 1 ? std::atof(argv[1]) : 20;
    QTemporaryDir dir;
    ui::SixPositionWizard wizard;
    wizard.setVirtualModel(*sim::preset(QStringLiteral("paper")));
    wizard.setSourceSpeed(1); // real time, as at the bench
    wizard.findChild<QLineEdit *>(QStringLiteral("databasePath"))->setText(dir.filePath(QStringLiteral("lab.sqlite")));
    wizard.findChild<QLineEdit *>(QStringLiteral("unitSerial"))->setText(QStringLiteral("BENCH-READOUT"));
    wizard.resize(1200, 900);
    wizard.show();
    wizard.restart();
    wizard.next();
    auto *page = wizard.positionsPage();
    if (!page || wizard.currentId() != ui::SixPositionWizard::PositionsPage) {
        std::fprintf(stderr, "bench_readout: the positions page did not open\n");
        return 1;
    }

    std::vector<double> at; // s, when the readout changed
    QElapsedTimer clock;
    int last = page->readout()->updates();
    QTimer probe;
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const int now = page->readout()->updates();
        if (now != last)
            at.push_back(clock.nsecsElapsed() * 1e-9);
        last = now;
    });
    QTimer turn; // a new face every 4 s: the readout must keep up while the gravity vector swings
    turn.setInterval(4000);
    int face = 0;
    QObject::connect(&turn, &QTimer::timeout, [&] { page->fixture()->turnTo(face++ % 6); });
    clock.start();
    const double cpu0 = cpuSeconds();
    probe.start();
    turn.start();
    QTimer::singleShot(int(seconds * 1000), &app, &QApplication::quit);
    app.exec();
    const double cpu = cpuSeconds() - cpu0, wall = clock.nsecsElapsed() * 1e-9;
    if (at.size() < 2) {
        std::fprintf(stderr, "bench_readout: the readout was not refreshed\n");
        return 1;
    }
    std::vector<double> gaps;
    for (std::size_t i = 1; i < at.size(); ++i)
        gaps.push_back(at[i] - at[i - 1]);
    std::sort(gaps.begin(), gaps.end());
    std::printf("six-position readout, virtual IMU at real time, %.0f s: %.1f refreshes/s, interval median %.1f ms, "
                "99th percentile %.1f ms, max %.1f ms; process CPU %.0f %% of one core\n",
                wall, double(at.size() - 1) / (at.back() - at.front()), gaps[gaps.size() / 2] * 1e3,
                gaps[std::min(gaps.size() - 1, gaps.size() * 99 / 100)] * 1e3, gaps.back() * 1e3, 100 * cpu / wall);
    return 0;
}
