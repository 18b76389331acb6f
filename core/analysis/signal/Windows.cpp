#include "analysis/signal/Windows.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace imulab::signaltest {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::signaltest::Windows", s); }

/// Least-squares slope of y over x.
double slope(const std::vector<double> &x, const std::vector<double> &y)
{
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i] / n;
        my += y[i] / n;
    }
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    return sxx > 0 ? sxy / sxx : 0;
}

} // namespace

std::optional<std::vector<WindowFit>> windowFits(const std::vector<double> &t, const std::vector<double> &y, Model model,
                                                 double frequencyHz, const ChirpLaw &law, double seconds, double overlap,
                                                 QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<std::vector<WindowFit>> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (t.size() != y.size() || t.size() < 8)
        return fail(tr("too few samples for windows"));
    if (!(seconds > 0) || !(overlap >= 0 && overlap <= 0.9))
        return fail(tr("a window lasts more than 0 s and overlaps 0 to 0.9 of the next"));
    std::vector<WindowFit> out;
    std::vector<double> dt;
    for (std::size_t i = 1; i < t.size(); ++i)
        dt.push_back(t[i] - t[i - 1]);
    std::nth_element(dt.begin(), dt.begin() + std::ptrdiff_t(dt.size() / 2), dt.end());
    const double period = dt[dt.size() / 2];
    double start = t.front();
    std::size_t from = 0;
    while (true) {
        const double f = model == Model::Chirp ? law.frequencyAt(start) : frequencyHz;
        if (!(f > 0))
            return fail(tr("the frequency at %1 s is %2 Hz: no window of whole cycles").arg(start).arg(f));
        const double length = std::max(1.0, std::round(seconds * f)) / f;
        // The last sample stands for one period: a record of n samples covers n periods.
        if (start + length > t.back() + period * (1 + 1e-9))
            break;
        while (from < t.size() && t[from] < start)
            ++from;
        std::size_t to = from;
        while (to < t.size() && t[to] < start + length)
            ++to;
        if (to - from >= 8) {
            const std::vector<double> wt(t.begin() + std::ptrdiff_t(from), t.begin() + std::ptrdiff_t(to));
            const std::vector<double> wy(y.begin() + std::ptrdiff_t(from), y.begin() + std::ptrdiff_t(to));
            QString why;
            std::optional<SineFit> fit;
            switch (model) {
            case Model::ThreeParameter: fit = fit3(wt, wy, frequencyHz, &why); break;
            case Model::FourParameter: fit = fit4(wt, wy, frequencyHz, &why); break;
            case Model::Chirp: fit = fitChirp(wt, wy, law, &why); break;
            }
            if (!fit)
                return fail(tr("the window at %1 s: %2").arg(start).arg(why));
            // A window's θ is at its own first sample: referred to the record's first sample, every
            // window of a steady sine has the same phase (a chirp's law is on the record's clock already).
            if (model != Model::Chirp)
                fit->phaseRad = std::remainder(fit->phaseRad - 2 * M_PI * fit->frequencyHz * (wt.front() - t.front()), 2 * M_PI);
            out.push_back({start, start + 0.5 * length, *fit});
        }
        start += length * (1 - overlap);
    }
    if (out.empty())
        return fail(tr("no window of whole cycles fits in the %1 s record").arg(t.back() - t.front()));
    return out;
}

Stability stability(const std::vector<WindowFit> &windows)
{
    Stability s;
    if (windows.size() < 2)
        return s;
    std::vector<double> minutes, amplitude, phase;
    double lo = windows.front().fit.amplitude, hi = lo, offsetMean = 0;
    for (const auto &w : windows) {
        minutes.push_back(w.tCentre / 60.0);
        amplitude.push_back(w.fit.amplitude);
        phase.push_back(w.fit.phaseRad);
        lo = std::min(lo, w.fit.amplitude);
        hi = std::max(hi, w.fit.amplitude);
        s.mean += w.fit.amplitude / double(windows.size());
        offsetMean += w.fit.offset / double(windows.size());
    }
    // Phases unwrapped before the slope: a window across ±π is not a jump of 2π.
    for (std::size_t i = 1; i < phase.size(); ++i)
        phase[i] = phase[i - 1] + std::remainder(phase[i] - phase[i - 1], 2 * M_PI);
    double var = 0, offsetVar = 0;
    for (const auto &w : windows) {
        var += std::pow(w.fit.amplitude - s.mean, 2) / double(windows.size() - 1);
        offsetVar += std::pow(w.fit.offset - offsetMean, 2) / double(windows.size() - 1);
    }
    s.cv = s.mean > 0 ? std::sqrt(var) / s.mean : 0;
    s.peakToPeak = hi - lo;
    s.driftPercentPerMin = s.mean > 0 ? 100 * slope(minutes, amplitude) / s.mean : 0;
    s.phaseDriftRadPerMin = slope(minutes, phase);
    s.offsetStd = std::sqrt(offsetVar);
    return s;
}

} // namespace imulab::signaltest
