#include "analysis/calibration/LeastSquaresFit.h"

#include <QCoreApplication>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "units/Units.h"

#include <cmath>

namespace imulab::calibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::calibration", s); }

std::vector<const PositionStats *> posesWithUp(const std::vector<PositionStats> &poses)
{
    std::vector<const PositionStats *> used;
    for (const auto &p : poses)
        if (p.up && p.n > 0)
            used.push_back(&p);
    return used;
}

/// Rows [g·u_kᵀ 1]: the design shared by the accelerometer and the gyroscope fits.
Eigen::MatrixXd design(const std::vector<const PositionStats *> &used, double g)
{
    Eigen::MatrixXd A(Eigen::Index(used.size()), 4);
    for (std::size_t k = 0; k < used.size(); ++k)
        A.row(Eigen::Index(k)) << g * used[k]->up->normalized().transpose(), 1.0;
    return A;
}

bool spansThreeDimensions(const Eigen::MatrixXd &A)
{
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
    const auto sv = svd.singularValues();
    return sv(sv.size() - 1) >= 1e-6 * sv(0);
}
} // namespace

std::optional<GyroStatic> gyroLeastSquares(const std::vector<PositionStats> &poses, double g, std::optional<double> latitude)
{
    const auto used = posesWithUp(poses);
    if (used.size() < 6 || !(g > 0))
        return std::nullopt;
    for (const auto *p : used)
        if (!p->gyroMean)
            return std::nullopt;
    const Eigen::MatrixXd A = design(used, g);
    if (!spansThreeDimensions(A))
        return std::nullopt;
    GyroStatic gs;
    if (latitude) {
        gs.earthRateRemoved = true;
        gs.earthRateVertical = units::kEarthRate * std::sin(*latitude);
    }
    Eigen::MatrixXd W(A.rows(), 3);
    for (std::size_t k = 0; k < used.size(); ++k)
        W.row(Eigen::Index(k)) = (*used[k]->gyroMean - gs.earthRateVertical * used[k]->up->normalized()).transpose();
    const Eigen::MatrixXd X = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(A).solve(W); // 4×3
    gs.gSensitivity = X.topRows(3).transpose();
    gs.bias = X.row(3).transpose();
    return gs;
}

std::optional<LeastSquaresResult> leastSquaresFit(const std::vector<PositionStats> &poses, double g, QString *error)
{
    const auto used = posesWithUp(poses);
    const int N = int(used.size());
    if (N < 6) {
        *error = tr("least squares needs at least 6 static poses of known orientation, got %1: record more poses").arg(N);
        return std::nullopt;
    }
    if (!(g > 0)) {
        *error = tr("local gravity must be positive");
        return std::nullopt;
    }
    const Eigen::MatrixXd A = design(used, g);
    Eigen::MatrixXd Y(N, 3);
    for (int k = 0; k < N; ++k)
        Y.row(k) = used[k]->mean.transpose();
    if (!spansThreeDimensions(A)) {
        *error = tr("the pose orientations do not span three dimensions (the fit is singular): add poses with "
                    "other axes up");
        return std::nullopt;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    const Eigen::MatrixXd X = qr.solve(Y); // 4×3
    LeastSquaresResult r;
    r.calibration.M = X.topRows(3).transpose();
    r.calibration.bias = X.row(3).transpose();
    const Eigen::MatrixXd E = Y - A * X;
    r.degreesOfFreedom = 3 * N - 12;
    r.residual = r.degreesOfFreedom > 0 ? std::sqrt(E.squaredNorm() / r.degreesOfFreedom) : 0.0;
    const Eigen::Matrix4d AtA = A.transpose() * A;
    const Eigen::Matrix4d cov = AtA.inverse() * (r.residual * r.residual);
    for (int j = 0; j < 3; ++j) { // output channel j
        for (int i = 0; i < 3; ++i)
            r.sigmaM(j, i) = std::sqrt(cov(i, i));
        r.sigmaBias[j] = std::sqrt(cov(3, 3));
    }
    for (int k = 0; k < N; ++k)
        r.residuals.push_back(E.row(k).transpose());
    return r;
}

} // namespace imulab::calibration
