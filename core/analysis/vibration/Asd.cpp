#include "analysis/vibration/Asd.h"

#include <algorithm>
#include <cmath>

namespace imulab::vibration {

double slopeExponent(double f1, double p1, double f2, double p2) { return std::log(p2 / p1) / std::log(f2 / f1); }

double slopeDbPerOctave(double f1, double p1, double f2, double p2) { return 10.0 * std::log10(p2 / p1) / std::log2(f2 / f1); }

double powerLawIntegral(double f1, double p1, double f2, double n)
{
    const double L = std::log(f2 / f1);
    const double x = (n + 1.0) * L;
    const double factor = x == 0.0 ? 1.0 : std::expm1(x) / x;
    return p1 * f1 * L * factor;
}

double asdAt(const std::vector<Breakpoint> &table, double f)
{
    if (table.size() < 2 || !(f >= table.front().frequencyHz) || !(f <= table.back().frequencyHz))
        return 0;
    auto hi = std::lower_bound(table.begin(), table.end(), f, [](const Breakpoint &b, double x) { return b.frequencyHz < x; });
    if (hi->frequencyHz == f)
        return hi->asd;
    const auto lo = hi - 1;
    const double n = slopeExponent(lo->frequencyHz, lo->asd, hi->frequencyHz, hi->asd);
    return lo->asd * std::pow(f / lo->frequencyHz, n);
}

double weightedIntegral(const std::vector<Breakpoint> &table, double lo, double hi, double k)
{
    double sum = 0;
    for (std::size_t i = 1; i < table.size(); ++i) {
        const Breakpoint &a = table[i - 1], &b = table[i];
        const double f1 = std::max(lo, a.frequencyHz), f2 = std::min(hi, b.frequencyHz);
        if (!(f2 > f1))
            continue;
        const double n = slopeExponent(a.frequencyHz, a.asd, b.frequencyHz, b.asd);
        // The segment restarted at f1: P(f1)·f1^k·(f/f1)^(n+k).
        const double p1 = a.asd * std::pow(f1 / a.frequencyHz, n);
        sum += powerLawIntegral(f1, p1 * std::pow(f1, k), f2, n + k);
    }
    return sum;
}

} // namespace imulab::vibration
