#include "analysis/allan/TimeBase.h"

#include "text/Numbers.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace imulab::allan {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::allan::TimeBase", s); }
} // namespace

std::vector<TimeRun> runsOfTimes(const std::vector<double> &t)
{
    std::vector<TimeRun> runs;
    runs.reserve(t.size());
    for (double v : t)
        runs.push_back({v, v, 1});
    return runs;
}

std::optional<TimeBase> timeBase(const std::vector<TimeRun> &runs, double nominalPeriod, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<TimeBase> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    long long n = 0;
    std::vector<double> steps; // between runs, and the mean step inside each
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const TimeRun &r = runs[k];
        if (r.n < 1)
            continue;
        if (r.t1 < r.t0 || (r.n > 1 && !(r.t1 > r.t0)))
            return fail(tr("the time does not increase from %1 s to %2 s").arg(text::shortest(r.t0)).arg(text::shortest(r.t1)));
        if (k > 0 && !(r.t0 > runs[k - 1].t1))
            return fail(tr("the time does not increase (%1 s after %2 s)").arg(text::shortest(r.t0)).arg(text::shortest(runs[k - 1].t1)));
        if (k > 0)
            steps.push_back(r.t0 - runs[k - 1].t1);
        if (r.n > 1)
            steps.push_back((r.t1 - r.t0) / double(r.n - 1));
        n += r.n;
    }
    if (n < 2)
        return fail(tr("too few samples to tell the sample rate"));
    TimeBase base;
    base.nominal = nominalPeriod > 0;
    const double span = runs.back().t1 - runs.front().t0;
    base.tau0 = base.nominal ? nominalPeriod : span / double(n - 1);
    double step = nominalPeriod;
    if (!base.nominal) {
        std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
        step = steps[steps.size() / 2];
    }
    auto count = [&](double excess) { // excess time over an even spacing at `step`
        ++base.gaps;
        base.missing += std::max(1LL, std::llround(excess / step));
    };
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const TimeRun &r = runs[k];
        if (k > 0 && r.t0 - runs[k - 1].t1 > 1.5 * step)
            count(r.t0 - runs[k - 1].t1 - step);
        if (r.n > 1 && (r.t1 - r.t0) - double(r.n - 1) * step > 0.5 * step)
            count((r.t1 - r.t0) - double(r.n - 1) * step);
    }
    return base;
}

QString gapWarning(const QString &source, const TimeBase &base)
{
    if (base.gaps == 0)
        return {};
    return tr("%1: %2 gap(s) (about %3 samples missing) in the time base; the analysis assumes evenly spaced samples "
              "at τ0 = %4 s")
        .arg(source)
        .arg(base.gaps)
        .arg(base.missing)
        .arg(base.tau0, 0, 'g', 6);
}

} // namespace imulab::allan
