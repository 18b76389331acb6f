#include "analysis/comparison/AllanComparison.h"

#include <array>
#include <cmath>
#include <random>

namespace imulab::comparison {

std::optional<RegionEstimate> regionWithUncertainty(const std::vector<allan::AllanRow> &rows, double c, int draws, unsigned seed)
{
    const auto region = allan::biasInstabilityRegion(rows, c);
    if (!region)
        return std::nullopt;
    RegionEstimate e{*region, 0, 0};
    // Each τ's error in log σ: 1/√(2·EDF) from its χ² distribution, or half its 68 % interval in log.
    const std::size_t n = rows.size();
    std::vector<double> sigmaLog(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const auto &r = rows[i];
        sigmaLog[i] = std::isfinite(r.edf) && r.edf > 0 ? 1 / std::sqrt(2 * r.edf) : r.lo > 0 && r.hi > r.lo ? 0.5 * std::log(r.hi / r.lo) : 0.0;
    }
    // Overlapping estimates share samples: the errors of neighbouring τ (within a factor of 2) are
    // drawn together, a moving sum of independent normals, so a draw bends the curve as another
    // record of the same unit would, not point by point.
    std::vector<std::vector<std::size_t>> near(n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (std::fabs(std::log(rows[j].tau / rows[i].tau)) <= std::log(2.0))
                near[i].push_back(j);
    std::mt19937 gen(seed);
    std::normal_distribution<double> normal(0, 1);
    std::vector<allan::AllanRow> drawn = rows;
    std::vector<double> g(n);
    double sum = 0, sum2 = 0;
    for (int d = 0; d < draws; ++d) {
        for (auto &x : g)
            x = normal(gen);
        for (std::size_t i = 0; i < n; ++i) {
            double h = 0;
            for (std::size_t j : near[i])
                h += g[j];
            drawn[i].dev = rows[i].dev * std::exp(sigmaLog[i] * h / std::sqrt(double(near[i].size())));
        }
        if (const auto again = allan::biasInstabilityRegion(drawn, c)) {
            sum += again->width;
            sum2 += again->width * again->width;
            ++e.draws;
        }
    }
    if (e.draws > 1) {
        const double mean = sum / e.draws;
        e.widthSigma = std::sqrt(std::max(0.0, (sum2 - e.draws * mean * mean) / (e.draws - 1)));
    }
    return e;
}

namespace {
CoefficientChange change(const char *name, const allan::Coefficient &b, const allan::Coefficient &a)
{
    CoefficientChange c;
    c.name = QLatin1String(name);
    c.before = b.value;
    c.after = a.value;
    c.sigmaBefore = b.sigma;
    c.sigmaAfter = a.sigma;
    c.resolved = b.resolved() && a.resolved();
    const double s = std::hypot(b.sigma, a.sigma);
    c.z = c.resolved && s > 0 ? (a.value - b.value) / s : 0;
    return c;
}
} // namespace

AllanChannelComparison compareAllanCurves(const allan::AllanCurve &before, const allan::AllanCurve &after, double c)
{
    AllanChannelComparison out;
    out.column = before.channel;
    out.before = regionWithUncertainty(before.rows, c, 400, 11);
    out.after = regionWithUncertainty(after.rows, c, 400, 12);
    if (out.hasRegions()) {
        out.regionChange = out.after->region.width / out.before->region.width - 1;
        const double s = std::hypot(out.before->widthSigma, out.after->widthSigma);
        out.regionZ = s > 0 ? (out.after->region.width - out.before->region.width) / s : 0;
    }
    if (before.fit && after.fit) {
        out.coefficients = {change("Q", before.fit->Q, after.fit->Q), change("N", before.fit->N, after.fit->N),
                            change("B", before.fit->B, after.fit->B), change("K", before.fit->K, after.fit->K),
                            change("R", before.fit->R, after.fit->R)};
        // A coefficient means the same only in the same model: a term one fit kept and the other did
        // not is absorbed by its neighbours (N takes up an unresolved B), so none is compared then.
        const auto terms = [](const allan::NoiseFit &f) {
            return std::array<bool, 5>{f.Q.resolved(), f.N.resolved(), f.B.resolved(), f.K.resolved(), f.R.resolved()};
        };
        out.sameModel = terms(*before.fit) == terms(*after.fit);
        if (!out.sameModel)
            for (auto &c : out.coefficients) {
                c.resolved = false;
                c.z = 0;
            }
    }
    return out;
}

std::optional<MeanRegionChange> meanRegionChange(const std::vector<AllanChannelComparison> &channels)
{
    MeanRegionChange m;
    double vb = 0, va = 0;
    for (const auto &c : channels) {
        if (!c.hasRegions())
            continue;
        m.before += c.before->region.width;
        m.after += c.after->region.width;
        vb += c.before->widthSigma * c.before->widthSigma;
        va += c.after->widthSigma * c.after->widthSigma;
        m.open = m.open || c.before->region.openLo || c.before->region.openHi || c.after->region.openLo || c.after->region.openHi;
        ++m.channels;
    }
    if (m.channels == 0)
        return std::nullopt;
    m.before /= m.channels;
    m.after /= m.channels;
    m.sigmaBefore = std::sqrt(vb) / m.channels;
    m.sigmaAfter = std::sqrt(va) / m.channels;
    m.change = m.after / m.before - 1;
    const double s = std::hypot(m.sigmaBefore, m.sigmaAfter);
    m.sigmaKnown = s > 0;
    m.z = s > 0 ? (m.after - m.before) / s : 0;
    return m;
}

} // namespace imulab::comparison
