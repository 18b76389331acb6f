#include "analysis/calibration/NormFit.h"

#include "analysis/calibration/Log.h"

#include <QCoreApplication>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace imulab::calibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::calibration", s); }

using Vec9 = Eigen::Matrix<double, 9, 1>;

struct Model
{
    Eigen::Matrix3d T;
    Eigen::Vector3d k, b;
    explicit Model(const Vec9 &p)
    {
        T << 1, p[0], p[1], 0, 1, p[2], 0, 0, 1;
        k = p.segment<3>(3);
        b = p.segment<3>(6);
    }
};

/// Residuals r = g − ‖T·K·(x − b)‖ and, when J is given, their Jacobian.
double evaluate(const Vec9 &p, const std::vector<Eigen::Vector3d> &xs, double g, Eigen::VectorXd &r,
                Eigen::Matrix<double, Eigen::Dynamic, 9> *J)
{
    const Model m(p);
    const auto n = Eigen::Index(xs.size());
    r.resize(n);
    if (J)
        J->resize(n, 9);
    double ss = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d y = xs[std::size_t(i)] - m.b;
        const Eigen::Vector3d z = m.k.cwiseProduct(y);
        const Eigen::Vector3d u = m.T * z;
        const double norm = u.norm();
        r[i] = g - norm;
        ss += r[i] * r[i];
        if (J) {
            const Eigen::Vector3d d = norm > 0 ? Eigen::Vector3d(u / norm) : Eigen::Vector3d::Zero();
            // ∂r/∂θ = −dᵀ ∂u/∂θ
            (*J)(i, 0) = -d[0] * z[1];
            (*J)(i, 1) = -d[0] * z[2];
            (*J)(i, 2) = -d[1] * z[2];
            for (int j = 0; j < 3; ++j) {
                const double dt = d.dot(m.T.col(j));
                (*J)(i, 3 + j) = -dt * y[j];
                (*J)(i, 6 + j) = dt * m.k[j];
            }
        }
    }
    return 0.5 * ss;
}

/// Axis-aligned ellipsoid through the samples (linear least squares on centred, scaled data): the
/// start point of the iteration, so no nominal bias or sensitivity has to be known.
Vec9 initialGuess(const std::vector<Eigen::Vector3d> &xs, double g)
{
    Eigen::Vector3d mu = Eigen::Vector3d::Zero();
    for (const auto &x : xs)
        mu += x;
    mu /= double(xs.size());
    double s = 0;
    for (const auto &x : xs)
        s += (x - mu).squaredNorm();
    s = std::sqrt(s / double(xs.size()));
    if (!(s > 0))
        s = 1;
    Eigen::MatrixXd A(Eigen::Index(xs.size()), 6);
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const Eigen::Vector3d v = (xs[i] - mu) / s;
        A.row(Eigen::Index(i)) << v[0] * v[0], v[1] * v[1], v[2] * v[2], v[0], v[1], v[2];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(Eigen::VectorXd::Ones(A.rows()));
    Vec9 p = Vec9::Zero();
    if (c.head<3>().minCoeff() > 0) {
        const Eigen::Vector3d centre(-c[3] / (2 * c[0]), -c[4] / (2 * c[1]), -c[5] / (2 * c[2]));
        const double R = 1 + c[0] * centre[0] * centre[0] + c[1] * centre[1] * centre[1] + c[2] * centre[2] * centre[2];
        if (R > 0) {
            for (int j = 0; j < 3; ++j) {
                p[3 + j] = g * std::sqrt(c[j] / R) / s;
                p[6 + j] = mu[j] + s * centre[j];
            }
            return p;
        }
    }
    // Degenerate spread: a sphere about the mean.
    p.segment<3>(3).setConstant(g / s);
    p.segment<3>(6) = mu;
    return p;
}
} // namespace

std::optional<NormFitResult> normFit(const std::vector<Eigen::Vector3d> &xs, double g, QString *error)
{
    if (xs.size() < 9) {
        *error = tr("the norm fit needs at least 9 static samples, got %1: record more static poses").arg(xs.size());
        return std::nullopt;
    }
    Vec9 p = initialGuess(xs, g);
    Eigen::VectorXd r;
    Eigen::Matrix<double, Eigen::Dynamic, 9> J;
    double cost = evaluate(p, xs, g, r, &J);
    double lambda = 1e-3;
    NormFitResult out;
    for (int it = 0; it < 500; ++it) {
        out.iterations = it + 1;
        const Eigen::Matrix<double, 9, 9> H = J.transpose() * J;
        const Vec9 grad = J.transpose() * r;
        const Vec9 D = H.diagonal().cwiseMax(1e-300);
        bool accepted = false;
        while (lambda < 1e20) {
            Eigen::Matrix<double, 9, 9> Hd = H;
            Hd.diagonal() += lambda * D;
            const Vec9 step = -Hd.ldlt().solve(grad);
            const Vec9 trial = p + step;
            Eigen::VectorXd rt;
            const double ct = evaluate(trial, xs, g, rt, nullptr);
            if (std::isfinite(ct) && ct <= cost) {
                const double gain = cost - ct;
                p = trial;
                const bool tiny = gain <= 1e-15 * cost || step.cwiseQuotient(p.cwiseAbs().cwiseMax(1e-12)).cwiseAbs().maxCoeff() < 1e-13;
                cost = evaluate(p, xs, g, r, &J);
                lambda = std::max(lambda / 3, 1e-12);
                accepted = true;
                if (tiny)
                    out.converged = true;
                break;
            }
            lambda *= 4;
        }
        if (!accepted) // no step lowers the cost: at the minimum to machine precision
            out.converged = true;
        if (out.converged)
            break;
    }
    const Eigen::Matrix<double, 9, 9> H = J.transpose() * J;
    const Eigen::FullPivLU<Eigen::Matrix<double, 9, 9>> lu(H);
    if (!lu.isInvertible() || !out.converged) {
        *error = out.converged ? tr("the norm fit is singular: the static poses do not cover enough attitudes; "
                                    "add poses with each axis up and down and in between")
                               : tr("the norm fit did not converge in %1 iterations: check the data's units and "
                                    "that the poses are static").arg(out.iterations);
        return std::nullopt;
    }
    const Model m(p);
    out.T = m.T;
    out.scale = m.k;
    out.bias = m.b;
    out.calibration.M = (m.T * m.k.asDiagonal()).inverse();
    out.calibration.bias = m.b;
    out.cost = cost;
    out.samples = xs.size();
    out.rms = std::sqrt(2 * cost / double(xs.size()));
    if (xs.size() > 9) {
        const Eigen::Matrix<double, 9, 9> cov = lu.inverse() * (2 * cost / double(xs.size() - 9));
        out.sigma = cov.diagonal().cwiseMax(0).cwiseSqrt();
    }
    qCDebug(lcCalibration) << "norm fit:" << out.iterations << "iterations, cost" << cost;
    return out;
}

PoseConstraint poseConstraint(const std::vector<Eigen::Vector3d> &poseMeans, const NormFitResult &fit, double g)
{
    Vec9 p;
    p << fit.T(0, 1), fit.T(0, 2), fit.T(1, 2), fit.scale, fit.bias;
    Eigen::VectorXd r;
    Eigen::Matrix<double, Eigen::Dynamic, 9> J;
    evaluate(p, poseMeans, g, r, &J);
    PoseConstraint c;
    c.condition = std::numeric_limits<double>::infinity();
    if (J.rows() == 0)
        return c;
    // Unit columns: the parameters have different units (1, m/s² per input unit, input unit).
    for (int j = 0; j < 9; ++j)
        if (const double n = J.col(j).norm(); n > 0)
            J.col(j) /= n;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const Eigen::VectorXd sv = svd.singularValues();
    for (Eigen::Index i = 0; i < sv.size(); ++i)
        c.rank += sv[i] > sv[0] / PoseConstraint::kConditionLimit;
    if (sv.size() == 9 && sv[8] > 0)
        c.condition = sv[0] / sv[8];
    return c;
}

std::size_t initialStaticSamples(const std::vector<double> &t, double seconds)
{
    std::size_t i = 0;
    while (i < t.size() && t[i] - t.front() < seconds)
        ++i;
    return std::min(i + 1, t.size());
}

std::optional<MultiPositionResult> multiPositionCalibration(const Channels &acc, const MultiPositionOptions &o,
                                                            QString *error)
{
    const std::size_t n = std::min({acc[0].size(), acc[1].size(), acc[2].size()});
    if (o.initialStaticSamples < 2 || o.initialStaticSamples > n) {
        *error = tr("the initial static period (%1 samples) must lie inside the recording (%2 samples)")
                     .arg(o.initialStaticSamples)
                     .arg(n);
        return std::nullopt;
    }
    MultiPositionResult best;
    best.referenceVarianceNorm = varianceNorm(acc, 0, o.initialStaticSamples);
    if (!(best.referenceVarianceNorm > 0)) {
        *error = tr("the initial static period has zero variance: the threshold cannot be scaled to the noise");
        return std::nullopt;
    }
    double bestCost = std::numeric_limits<double>::infinity();
    std::size_t mostIntervals = 0;
    double mostAt = o.thresholdMultipliers.empty() ? 0.0 : o.thresholdMultipliers.front();
    for (double mult : o.thresholdMultipliers) {
        const double threshold = mult * best.referenceVarianceNorm;
        std::vector<StillInterval> used;
        for (const auto &iv : varianceNormIntervals(acc, o.window, threshold))
            if (iv.size() > o.minIntervalLength) // imu_tk: end − start ≥ N with its inclusive end
                used.push_back(iv);
        MultiPositionResult::Trial trial{mult, used.size(), std::nullopt};
        if (used.size() > mostIntervals) {
            mostIntervals = used.size();
            mostAt = mult;
        }
        if (used.size() < o.minIntervals) {
            best.trials.push_back(trial);
            continue;
        }
        std::vector<Eigen::Vector3d> xs;
        for (const auto &iv : used) {
            if (o.intervalSamples == 0) {
                Eigen::Vector3d m, s;
                meanAndStd(acc, iv.begin, iv.end, m, s);
                xs.push_back(m);
            } else {
                for (std::size_t i = iv.begin; i < std::min(iv.end, iv.begin + o.intervalSamples); ++i)
                    xs.emplace_back(acc[0][i], acc[1][i], acc[2][i]);
            }
        }
        QString fitError;
        const auto fit = normFit(xs, o.g, &fitError);
        if (fit)
            trial.cost = fit->cost;
        best.trials.push_back(trial);
        if (fit && fit->cost < bestCost) {
            bestCost = fit->cost;
            best.fit = *fit;
            best.thresholdMultiplier = mult;
            best.threshold = threshold;
            best.intervals = used;
        }
    }
    if (!std::isfinite(bestCost)) {
        *error = tr("only %1 static interval(s) of at least %2 samples found (at best, with threshold %3 × the "
                    "variance norm %4 of the first %5 samples, in the input unit squared); %6 are needed: start "
                    "with a static period (--init-static) and hold the unit still in more attitudes")
                     .arg(mostIntervals)
                     .arg(o.minIntervalLength)
                     .arg(mostAt)
                     .arg(best.referenceVarianceNorm, 0, 'g', 6)
                     .arg(o.initialStaticSamples)
                     .arg(o.minIntervals);
        return std::nullopt;
    }
    const Channels none;
    for (std::size_t k = 0; k < best.intervals.size(); ++k) {
        Section s{QStringLiteral("static %1").arg(k + 1, 2, 10, QLatin1Char('0')), best.intervals[k].begin, best.intervals[k].end, std::nullopt};
        best.positions.push_back(positionStats(s, acc, none, {}));
    }
    std::vector<Eigen::Vector3d> means;
    for (const auto &pos : best.positions)
        means.push_back(pos.mean);
    best.constraint = poseConstraint(means, best.fit, o.g);
    return best;
}

} // namespace imulab::calibration
