// The signal-test analysis at the sizes of the issue (2 cores): a 30 s, 100 Hz run (the paper's) with
// the 4-parameter fit from the DFT, 2 s windows, THD (5 harmonics) and the reference accelerometer
// (a 1 kHz record of its own fitted at the IMU's frequency) — target under 50 ms — and a 1 h, 1 kHz
// record, the same without windows or reference — target under 2 s. Median of repeated runs.
#include "analysis/signal/Reference.h"
#include "analysis/signal/SineFit.h"
#include "analysis/signal/Windows.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace imulab::signaltest;

namespace {

void record(double seconds, double rate, std::vector<double> &t, std::vector<double> &y)
{
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0, 0.003);
    const std::size_t n = std::size_t(seconds * rate);
    t.resize(n);
    y.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = double(i) / rate;
        y[i] = 0.3 * std::cos(2 * M_PI * 6.01 * t[i] + 0.2) + 0.004 * std::cos(2 * M_PI * 12.02 * t[i]) + noise(rng);
    }
}

struct Reference
{
    std::vector<double> t, y;
};

double analyse(const std::vector<double> &t, const std::vector<double> &y, bool windows, const Reference *ref = nullptr)
{
    QElapsedTimer clock;
    clock.start();
    QString error;
    const auto f = fit4(t, y, std::nullopt, &error);
    const auto h = f ? harmonics(t, y, f->frequencyHz, 5, &error) : std::nullopt;
    if (!f || !h) {
        std::fprintf(stderr, "bench_sinefit: %s\n", qPrintable(error));
        std::exit(1);
    }
    if (windows) {
        const auto w = windowFits(t, y, Model::FourParameter, f->frequencyHz, {}, 2.0, 0.0, &error);
        if (!w) {
            std::fprintf(stderr, "bench_sinefit: %s\n", qPrintable(error));
            std::exit(1);
        }
        stability(*w);
    }
    if (ref && !compareWithReference(*f, t.front(), Model::FourParameter, {}, ref->t, ref->y, &error)) {
        std::fprintf(stderr, "bench_sinefit: %s\n", qPrintable(error));
        std::exit(1);
    }
    return double(clock.nsecsElapsed()) / 1e9;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main()
{
    std::vector<double> t, y;
    record(30, 100, t, y);
    Reference ref;
    record(30, 1000, ref.t, ref.y);
    std::vector<double> small;
    for (int i = 0; i < 21; ++i)
        small.push_back(analyse(t, y, true, &ref));
    std::printf("30 s at 100 Hz, fit4 from the DFT + THD(5) + 2 s windows (fit4 each) + a 1 kHz reference: median %.1f ms "
                "(target < 50 ms)\n",
                median(small) * 1e3);
    record(3600, 1000, t, y);
    std::vector<double> large;
    for (int i = 0; i < 3; ++i)
        large.push_back(analyse(t, y, false));
    std::printf("1 h at 1 kHz (3.6 M samples), fit4 from the DFT + THD(5): median %.2f s (target < 2 s)\n", median(large));
    return 0;
}
