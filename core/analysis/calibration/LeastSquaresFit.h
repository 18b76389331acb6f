#pragma once

#include "analysis/calibration/Calibration.h"
#include "analysis/calibration/Position.h"
#include "analysis/calibration/SixPosition.h"

#include <optional>

namespace imulab::calibration {

/// Linear least squares over N ≥ 6 static poses of known orientation (tumble table, wedges):
/// l_kᵀ = [g·n_kᵀ 1]·X with X = [Mᵀ; bᵀ], solved by QR, with the residual and the 1σ of every
/// parameter from σ̂² = ‖Y − A·X̂‖²_F / (3N − 12) and Cov(column j of X̂) = σ̂²·(AᵀA)⁻¹ (the three output
/// channels are assumed to share one noise level). With the six standard poses it gives the
/// six-position M and the mean-of-six bias.
struct LeastSquaresResult
{
    AccelCalibration calibration;
    Eigen::Matrix3d sigmaM = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sigmaBias = Eigen::Vector3d::Zero();
    double residual = 0; ///< σ̂, input unit
    int degreesOfFreedom = 0;
    std::vector<Eigen::Vector3d> residuals; ///< l_k − (M·u_k + b), per pose, input unit
};

/// Every pose needs `up` (sensor-frame unit vector pointing up). Fails with a reason when there are
/// fewer than 6 poses or when their orientations do not span three dimensions.
std::optional<LeastSquaresResult> leastSquaresFit(const std::vector<PositionStats> &poses, double g, QString *error);

/// The gyroscope figures of the same poses, by the same least squares: ω_k − Ω·sinφ·u_k = G·(g·u_k) + b_g,
/// so G (rate per m/s² of specific force) and b_g mean what the six-position ones mean and equal them
/// on the six standard poses of equal length. The vertical Earth rate is removed when `latitude` is
/// given. Nullopt when a pose has no gyroscope mean or the poses do not span three dimensions.
std::optional<GyroStatic> gyroLeastSquares(const std::vector<PositionStats> &poses, double g, std::optional<double> latitude);

} // namespace imulab::calibration
