#include "analysis/allan/NoiseFit.h"

#include "analysis/allan/AllanCovariance.h"

#include <Eigen/Dense>

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace imulab::allan {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::allan::NoiseFit", s); }

constexpr double kFlicker = 2.0 * 0.69314718055994531 / 3.14159265358979323846; // 2 ln2 / π
constexpr int kTerms = 5;

/// σ² contribution of each term per unit of its squared coefficient.
std::array<double, kTerms> basis(double tau)
{
    return {3.0 / (tau * tau), 1.0 / tau, kFlicker, tau / 3.0, tau * tau / 2.0};
}

/// Lawson–Hanson active-set NNLS: min ‖A c − b‖ subject to c ≥ 0.
Eigen::VectorXd nnls(const Eigen::MatrixXd &A, const Eigen::VectorXd &b)
{
    const Eigen::Index n = A.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(static_cast<std::size_t>(n), false);
    for (int outer = 0; outer < 3 * n + 10; ++outer) {
        const Eigen::VectorXd w = A.transpose() * (b - A * x);
        Eigen::Index best = -1;
        double bestW = 1e-12 * (A.transpose() * b).cwiseAbs().maxCoeff();
        for (Eigen::Index j = 0; j < n; ++j)
            if (!passive[std::size_t(j)] && w[j] > bestW) {
                bestW = w[j];
                best = j;
            }
        if (best < 0)
            break;
        passive[std::size_t(best)] = true;
        for (int inner = 0; inner < 3 * n + 10; ++inner) {
            std::vector<Eigen::Index> idx;
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[std::size_t(j)])
                    idx.push_back(j);
            Eigen::MatrixXd Ap(A.rows(), Eigen::Index(idx.size()));
            for (std::size_t k = 0; k < idx.size(); ++k)
                Ap.col(Eigen::Index(k)) = A.col(idx[k]);
            const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
            Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
            for (std::size_t k = 0; k < idx.size(); ++k)
                z[idx[k]] = zp[Eigen::Index(k)];
            bool feasible = true;
            for (Eigen::Index j : idx)
                feasible = feasible && z[j] > 0;
            if (feasible) {
                x = z;
                break;
            }
            // Step back to the boundary and drop the variables that reached zero.
            double alpha = 1.0;
            for (Eigen::Index j : idx)
                if (z[j] <= 0)
                    alpha = std::min(alpha, x[j] / (x[j] - z[j]));
            x += alpha * (z - x);
            for (Eigen::Index j : idx)
                if (x[j] <= 1e-300) {
                    x[j] = 0;
                    passive[std::size_t(j)] = false;
                }
        }
    }
    return x;
}

/// Local log-log slopes between neighbours.
std::vector<double> slopes(const std::vector<AllanRow> &r)
{
    std::vector<double> s;
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
        s.push_back(std::log(r[i + 1].dev / r[i].dev) / std::log(r[i + 1].tau / r[i].tau));
    return s;
}

/// The value at τ = at of a line of slope `target` through the neighbour pair whose slope is closest
/// to it (within ±0.15), or nullopt when the curve has no such stretch.
std::optional<double> lineReading(const std::vector<AllanRow> &r, double target, double at)
{
    const auto s = slopes(r);
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (std::abs(s[i] - target) < 0.15 && (!best || std::abs(s[i] - target) < std::abs(s[*best] - target)))
            best = i;
    if (!best)
        return std::nullopt;
    const auto &a = r[*best], &b = r[*best + 1];
    const double logLine = 0.5 * (std::log(a.dev) - target * std::log(a.tau) + std::log(b.dev) - target * std::log(b.tau));
    return std::exp(logLine + target * std::log(at));
}

} // namespace

double NoiseFit::model(double tau) const
{
    const auto f = basis(tau);
    const double c[kTerms] = {Q.value * Q.value, N.value * N.value, B.value * B.value, K.value * K.value,
                              R.value * R.value};
    double v = 0;
    for (int j = 0; j < kTerms; ++j)
        v += f[j] * c[j];
    return std::sqrt(v);
}

namespace {

/// The curve as a linear problem in the squared coefficients: y = F·c.
struct Problem
{
    Eigen::MatrixXd F;
    Eigen::VectorXd y, edf;
};

/// The terms in `mask`, in order.
std::vector<int> termsIn(unsigned mask)
{
    std::vector<int> terms;
    for (int j = 0; j < kTerms; ++j)
        if (mask & (1u << j))
            terms.push_back(j);
    return terms;
}

Eigen::MatrixXd columnsOf(const Eigen::MatrixXd &A, const std::vector<int> &terms)
{
    Eigen::MatrixXd out(A.rows(), Eigen::Index(terms.size()));
    for (std::size_t k = 0; k < terms.size(); ++k)
        out.col(Eigen::Index(k)) = A.col(terms[k]);
    return out;
}

/// Non-negative least squares of the whitened problem on the terms in `mask`, columns scaled to
/// unit norm for the conditioning; returns c (zeros outside the mask).
Eigen::VectorXd fitSubset(const Eigen::MatrixXd &A, const Eigen::VectorXd &b, unsigned mask)
{
    const std::vector<int> terms = termsIn(mask);
    Eigen::MatrixXd As = columnsOf(A, terms);
    Eigen::VectorXd scale(As.cols());
    for (Eigen::Index k = 0; k < As.cols(); ++k) {
        scale[k] = As.col(k).norm();
        if (scale[k] > 0)
            As.col(k) /= scale[k];
    }
    const Eigen::VectorXd cs = nnls(As, b);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(kTerms);
    for (std::size_t k = 0; k < terms.size(); ++k)
        c[terms[k]] = scale[Eigen::Index(k)] > 0 ? cs[Eigen::Index(k)] / scale[Eigen::Index(k)] : 0.0;
    return c;
}

/// The start: EDF-weighted NNLS of all five terms, re-weighted with the model (diagonal weights).
Eigen::VectorXd diagonalFit(const Problem &p)
{
    Eigen::VectorXd variance = p.y;
    Eigen::VectorXd c = Eigen::VectorXd::Zero(kTerms);
    for (int pass = 0; pass < 3; ++pass) {
        const Eigen::VectorXd sw = (p.edf.array() / 2).sqrt() / variance.array();
        c = fitSubset(sw.asDiagonal() * p.F, sw.cwiseProduct(p.y), (1u << kTerms) - 1);
        const Eigen::VectorXd modelVar = p.F * c;
        if ((modelVar.array() <= 0).any())
            break;
        variance = modelVar;
    }
    return c;
}

/// Whitening of the residuals: W with W·Σ·Wᵀ = I for the covariance Σ of the measured σ̂².
struct Whitened
{
    Eigen::MatrixXd A; // W·F
    Eigen::VectorXd b; // W·y
};

std::optional<Whitened> whiten(const Problem &p, const Eigen::MatrixXd &cov)
{
    // On the correlation matrix, whose eigenvalues are floored: the long-τ estimates are so strongly
    // correlated that the lag integration's rounding can leave a tiny negative eigenvalue.
    const Eigen::VectorXd sd = cov.diagonal().cwiseSqrt();
    if (!(sd.array() > 0).all())
        return std::nullopt;
    const Eigen::MatrixXd corr = sd.cwiseInverse().asDiagonal() * cov * sd.cwiseInverse().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(corr);
    if (eig.info() != Eigen::Success)
        return std::nullopt;
    const Eigen::VectorXd lambda = eig.eigenvalues().cwiseMax(1e-6 * eig.eigenvalues().maxCoeff());
    const Eigen::MatrixXd W = lambda.cwiseSqrt().cwiseInverse().asDiagonal() * eig.eigenvectors().transpose()
                              * sd.cwiseInverse().asDiagonal();
    return Whitened{W * p.F, W * p.y};
}

/// Diagonal of Σ from Greenhall's EDF for an estimator the covariance model does not describe
/// exactly (ADEV), keeping the model's correlations.
Eigen::MatrixXd withEdfVariances(const Eigen::MatrixXd &cov, const Eigen::VectorXd &model, const Eigen::VectorXd &edf)
{
    const Eigen::VectorXd sd = cov.diagonal().cwiseSqrt();
    const Eigen::VectorXd target = (2.0 / edf.array()).sqrt() * model.array();
    Eigen::MatrixXd out = cov;
    for (Eigen::Index i = 0; i < out.rows(); ++i)
        for (Eigen::Index j = 0; j < out.cols(); ++j)
            out(i, j) *= target[i] * target[j] / (sd[i] * sd[j]);
    return out;
}

struct Selection
{
    unsigned mask = 0;
    Eigen::VectorXd c;
    double chi2 = 0;
};

/// Of every subset of terms whose non-negative fit keeps all of them positive, the one with the
/// least χ² + penalty × terms.
Selection select(const Whitened &w)
{
    Selection best;
    double bestScore = std::numeric_limits<double>::infinity();
    for (unsigned mask = 1; mask < (1u << kTerms); ++mask) {
        const Eigen::VectorXd c = fitSubset(w.A, w.b, mask);
        bool allPositive = true;
        int terms = 0;
        for (int j = 0; j < kTerms; ++j)
            if (mask & (1u << j)) {
                allPositive = allPositive && c[j] > 0;
                ++terms;
            }
        if (!allPositive)
            continue; // the same fit as a smaller subset, which is scored on its own
        const double chi2 = (w.A * c - w.b).squaredNorm();
        const double score = chi2 + kTermPenalty * terms;
        if (score < bestScore) {
            bestScore = score;
            best = Selection{mask, c, chi2};
        }
    }
    return best;
}

/// The unconstrained GLS fit of the terms in `mask`: their squared coefficients and covariance.
struct GlsFit
{
    std::vector<int> terms;
    Eigen::VectorXd c;
    Eigen::MatrixXd cov;
    [[nodiscard]] Eigen::Index at(int term) const
    {
        return Eigen::Index(std::find(terms.begin(), terms.end(), term) - terms.begin());
    }
};

GlsFit unconstrainedFit(const Whitened &w, unsigned mask)
{
    GlsFit f;
    f.terms = termsIn(mask);
    const Eigen::MatrixXd As = columnsOf(w.A, f.terms);
    const auto normal = (As.transpose() * As).ldlt();
    f.c = normal.solve(As.transpose() * w.b);
    f.cov = normal.solve(Eigen::MatrixXd::Identity(As.cols(), As.cols()));
    return f;
}

NoiseLevels levelsOf(const Eigen::VectorXd &c)
{
    return NoiseLevels{c[0], c[1], c[2], c[3], c[4]};
}

} // namespace

std::optional<NoiseFit> fitNoiseModel(const std::vector<AllanRow> &input, QString *error)
{
    std::vector<AllanRow> rows;
    for (const auto &r : input)
        if (std::isfinite(r.dev) && r.dev > 0 && std::isfinite(r.edf) && r.edf > 0 && r.m > 0 && r.n > 0)
            rows.push_back(r);
    std::sort(rows.begin(), rows.end(), [](const AllanRow &a, const AllanRow &b) { return a.tau < b.tau; });
    if (rows.size() < 5) {
        if (error)
            *error = tr("the noise fit needs at least 5 τ points with confidence intervals, got %1").arg(rows.size());
        return std::nullopt;
    }
    const Estimator estimator = rows.front().estimator;
    if ((estimator != Estimator::OADEV && estimator != Estimator::ADEV)
        || std::any_of(rows.begin(), rows.end(), [&](const AllanRow &r) { return r.estimator != estimator; })) {
        if (error)
            *error = tr("the IEEE 952 noise model describes one ADEV or OADEV curve, not %1").arg(estimatorName(estimator));
        return std::nullopt;
    }
    const double tau0 = rows.front().tau / double(rows.front().m);
    if (std::any_of(rows.begin(), rows.end(), [&](const AllanRow &r) { return std::abs(r.tau / double(r.m) - tau0) > 1e-6 * tau0; })) {
        if (error)
            *error = tr("the curve's rows do not share one sampling interval τ0 = τ/m");
        return std::nullopt;
    }
    const auto n = Eigen::Index(rows.size());

    Problem p;
    p.F.resize(n, kTerms);
    p.y.resize(n);
    p.edf.resize(n);
    std::vector<AllanCovariance::Point> points;
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto &r = rows[std::size_t(i)];
        const auto f = basis(r.tau);
        for (int j = 0; j < kTerms; ++j)
            p.F(i, j) = f[j];
        p.y[i] = r.dev * r.dev;
        p.edf[i] = r.edf;
        points.push_back({r.m, r.n, r.tau});
    }
    const AllanCovariance covariance(std::move(points));
    // Σ of the measured σ̂² for a model: from its random terms; for ADEV, whose estimates the model
    // describes only approximately, and for a ramp alone, which scatters nothing by itself, with
    // Greenhall's EDF on the diagonal.
    auto sigmaFor = [&](const Eigen::VectorXd &model) {
        Eigen::MatrixXd cov = covariance.matrix(levelsOf(model));
        const bool scatters = (cov.diagonal().array() > 0).all();
        if (!scatters)
            cov = Eigen::MatrixXd::Identity(n, n);
        return estimator == Estimator::ADEV || !scatters ? withEdfVariances(cov, p.F * model, p.edf) : cov;
    };

    // Start from the diagonal fit, then alternate: Σ from the current model, the subset that model
    // selection keeps, its GLS fit. Three rounds settle both the subset and Σ.
    Eigen::VectorXd c = diagonalFit(p);
    Selection sel;
    std::optional<Whitened> w;
    for (int round = 0; round < 3; ++round) {
        const Eigen::VectorXd modelVar = p.F * c;
        if (!(modelVar.array() > 0).all())
            break;
        const Eigen::MatrixXd cov = sigmaFor(c);
        auto next = whiten(p, cov);
        if (!next)
            break;
        w = std::move(next);
        sel = select(*w);
        if (sel.mask == 0)
            break;
        c = sel.c;
    }
    if (!w || sel.mask == 0) {
        if (error)
            *error = tr("the noise fit found no combination of terms that describes the curve");
        return std::nullopt;
    }

    // 1σ of the kept terms; a model that leaves more scatter than Σ predicts widens them (Birge).
    const GlsFit kept = unconstrainedFit(*w, sel.mask);
    const double dof = double(n) - double(kept.terms.size());
    const double birge = dof > 0 ? std::max(1.0, sel.chi2 / dof) : 1.0;

    NoiseFit fit;
    Coefficient *out[kTerms] = {&fit.Q, &fit.N, &fit.B, &fit.K, &fit.R};
    for (int j : kept.terms) {
        Coefficient &coef = *out[j];
        coef.value = std::sqrt(c[j]);
        coef.sigma = std::sqrt(std::max(0.0, birge * kept.cov(kept.at(j), kept.at(j)))) / (2 * coef.value); // d√c = dc/(2√c)
    }
    // A term left out: its 95 % upper bound from the unconstrained fit of the kept terms plus it,
    // with Σ evaluated at the bound itself (a term that is there adds its own scatter), iterated.
    for (int j = 0; j < kTerms; ++j) {
        if (sel.mask & (1u << j))
            continue;
        const unsigned mask = sel.mask | (1u << j);
        Eigen::VectorXd atBound = c;
        double bound = 0;
        std::optional<Whitened> wj = w;
        for (int round = 0; round < 3 && wj; ++round) {
            const GlsFit withJ = unconstrainedFit(*wj, mask);
            const Eigen::Index at = withJ.at(j);
            bound = std::max(0.0, withJ.c[at]) + 1.645 * std::sqrt(std::max(0.0, birge * withJ.cov(at, at)));
            atBound[j] = bound;
            const Eigen::MatrixXd cov = sigmaFor(atBound);
            wj = whiten(p, cov);
        }
        Coefficient &coef = *out[j];
        coef.atZero = true;
        coef.upperBound = std::sqrt(bound);
        coef.sigma = coef.upperBound;
    }

    // Which term owns each τ point: the largest contribution to the fitted σ².
    for (Eigen::Index i = 0; i < n; ++i) {
        int owner = 0;
        for (int j = 1; j < kTerms; ++j)
            if (p.F(i, j) * c[j] > p.F(i, owner) * c[owner])
                owner = j;
        if (c[owner] > 0)
            ++out[owner]->dominantPoints;
    }
    static const char *names[kTerms] = {"Q (quantization)", "N (white noise)", "B (bias instability)",
                                        "K (random walk)", "R (rate ramp)"};
    for (int j = 0; j < kTerms; ++j) {
        Coefficient &k = *out[j];
        k.fewPoints = !k.atZero && k.dominantPoints < 3;
        if (k.fewPoints)
            fit.warnings << tr("%1 dominates only %2 τ point(s): poorly constrained").arg(QLatin1String(names[j])).arg(k.dominantPoints);
    }
    if (birge > 1.5)
        fit.warnings << tr("the five-term model leaves %1× the scatter the estimates have: another noise (a "
                           "Markov bump, a sinusoid) may be present; the 1σ are widened by √%1")
                            .arg(birge, 0, 'f', 1);

    const auto minIt = std::min_element(rows.begin(), rows.end(), [](const AllanRow &a, const AllanRow &b) { return a.dev < b.dev; });
    fit.sigmaMin = minIt->dev;
    fit.tauMin = minIt->tau;
    fit.readingN = lineReading(rows, -0.5, 1.0);
    fit.readingK = lineReading(rows, 0.5, 3.0);
    if (minIt != rows.begin() && minIt + 1 != rows.end())
        fit.readingB = fit.sigmaMin / std::sqrt(kFlicker);
    else
        fit.warnings << tr("the curve's minimum is at the end of the τ range: no bias-instability reading");
    if (!fit.readingN)
        fit.warnings << tr("no stretch of slope −½: no white-noise reading at τ = 1 s");
    if (!fit.readingK)
        fit.warnings << tr("no stretch of slope +½: no random-walk reading at τ = 3 s");
    return fit;
}

std::optional<BiasInstabilityRegion> biasInstabilityRegion(const std::vector<AllanRow> &input, double c)
{
    std::vector<AllanRow> r;
    for (const auto &row : input)
        if (std::isfinite(row.dev) && row.dev > 0)
            r.push_back(row);
    std::sort(r.begin(), r.end(), [](const AllanRow &a, const AllanRow &b) { return a.tau < b.tau; });
    if (r.size() < 3 || !(c > 1))
        return std::nullopt;
    const auto i0 = std::size_t(std::min_element(r.begin(), r.end(), [](const AllanRow &a, const AllanRow &b) {
                                    return a.dev < b.dev;
                                }) - r.begin());
    BiasInstabilityRegion region;
    region.c = c;
    region.level = c * r[i0].dev;
    // Where the segment a→b crosses the level, interpolated linearly in log σ against log τ.
    auto crossing = [&](const AllanRow &a, const AllanRow &b) {
        const double t = (std::log(region.level) - std::log(a.dev)) / (std::log(b.dev) - std::log(a.dev));
        return std::exp(std::log(a.tau) + t * (std::log(b.tau) - std::log(a.tau)));
    };
    std::size_t j = i0;
    while (j > 0 && r[j - 1].dev <= region.level)
        --j;
    if (j == 0) {
        region.openLo = true;
        region.tauLo = r.front().tau;
    } else {
        region.tauLo = crossing(r[j], r[j - 1]);
    }
    std::size_t k = i0;
    while (k + 1 < r.size() && r[k + 1].dev <= region.level)
        ++k;
    if (k + 1 == r.size()) {
        region.openHi = true;
        region.tauHi = r.back().tau;
    } else {
        region.tauHi = crossing(r[k], r[k + 1]);
    }
    region.width = region.tauHi - region.tauLo;
    return region;
}

} // namespace imulab::allan
