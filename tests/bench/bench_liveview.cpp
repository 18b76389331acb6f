// Live-view cost at 2 kHz: a producer thread feeds the LiveBuffer with the virtual IMU in real time
// (50 ms batches of 100 samples) while the LiveView redraws on its 30 Hz timer. Reports the time per
// frame (decimation + replot) and the process CPU share. Run: QT_QPA_PLATFORM=offscreen bench_liveview [seconds]
#include "CpuClock.h"
#include "live/LiveView.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <qcustomplot.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

using namespace imulab;

using bench::cpuSeconds;

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 15;
    auto buffer = std::make_shared<live::LiveBuffer>(600, 2000);
    ui::LiveView view;
    view.resize(1500, 950);
    view.setBuffer(buffer);
    view.setWindowSeconds(600); // the worst case: a 10-minute window, 1.2 M samples per channel
    view.show();

    // Fill the first 10 minutes at once so the window is full from the start.
    sim::ImuModel m = *sim::preset(QStringLiteral("consumer"));
    m.sampleRate = 2000;
    sim::VirtualImu imu(m, sim::Environment::torino(), 1);
    for (int i = 0; i < 600 * 20; ++i)
        buffer->append(imu.generate(100));

    std::atomic<bool> stop{false};
    std::thread producer([&] {
        auto next = std::chrono::steady_clock::now();
        while (!stop) {
            buffer->append(imu.generate(100)); // 50 ms at 2 kHz
            next += std::chrono::milliseconds(50);
            std::this_thread::sleep_until(next);
        }
    });

    // Sample the view's own 30 Hz frames: data preparation plus the three plots' last replot.
    std::vector<double> frames, prep;
    QTimer sampler;
    QObject::connect(&sampler, &QTimer::timeout, [&] {
        prep.push_back(view.lastFrameMs());
        frames.push_back(view.lastFrameMs() + view.accelPlot()->replotTime() + view.ratePlot()->replotTime());
    });
    sampler.start(100);
    const double cpu0 = cpuSeconds();
    QElapsedTimer wall;
    wall.start();
    QTimer::singleShot(int(seconds * 1000), &app, &QCoreApplication::quit);
    app.exec();
    stop = true;
    producer.join();
    const double cpu = cpuSeconds() - cpu0, elapsed = double(wall.elapsed()) / 1000;
    std::sort(frames.begin(), frames.end());
    double mean = 0;
    for (double f : frames)
        mean += f;
    mean /= double(frames.size());
    std::sort(prep.begin(), prep.end());
    std::printf("live view, 2 kHz input, 10-min window, 1500x950, 30 Hz redraw: frame time median %.2f ms "
                "(decimation and data %.2f ms), mean %.2f ms, max %.2f ms over %zu samples in %.1f s; "
                "process CPU %.0f %% of one core, including the producer\n",
                frames[frames.size() / 2], prep[prep.size() / 2], mean, frames.back(), frames.size(), elapsed,
                100 * cpu / elapsed);
    return 0;
}
