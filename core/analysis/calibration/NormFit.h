#pragma once

#include "analysis/calibration/Calibration.h"
#include "analysis/calibration/StillnessDetector.h"

#include <optional>

namespace imulab::calibration {

/// Multi-position calibration for unknown orientations (imu_tk, Tedaldi et al. 2014; ArduPilot's idea):
/// corrected = T·K·(raw − b) with K = diag(k) and T unit upper-triangular (t_xy, t_xz, t_yz — the
/// "body frame = accelerometer frame" convention, which removes the three rotation freedoms), fitted by
/// Levenberg–Marquardt so that every static sample has ‖corrected‖ = g.
struct NormFitResult
{
    Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
    Eigen::Vector3d scale = Eigen::Vector3d::Ones(); ///< k: m/s² per input unit
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< input unit
    AccelCalibration calibration;  ///< the same model as output = M·true + b, M = (T·K)⁻¹
    /// 1σ from σ̂²·(JᵀJ)⁻¹, σ̂² = Σr²/(N − 9), in the order t_xy, t_xz, t_yz, k_x, k_y, k_z, b_x, b_y, b_z.
    Eigen::Matrix<double, 9, 1> sigma = Eigen::Matrix<double, 9, 1>::Zero();
    double cost = 0;  ///< ½·Σ r², m²/s⁴ (the figure Ceres and imu_tk print)
    double rms = 0;   ///< √(Σr²/N), m/s²
    std::size_t samples = 0;
    int iterations = 0;
    bool converged = false;

    [[nodiscard]] Eigen::Vector3d inverseScale() const { return scale.cwiseInverse(); } ///< input unit per m/s²
};

/// Fits the nine parameters to static samples (raw vectors). Needs ≥ 9 samples spread over several
/// attitudes; fails with a reason when the problem is singular or does not converge.
std::optional<NormFitResult> normFit(const std::vector<Eigen::Vector3d> &samples, double g, QString *error);

/// How well static poses determine the nine parameters at a fitted point: the singular values of the
/// Jacobian with one row per pose (its mean), columns scaled to unit length. The samples of one pose
/// only repeat its equation, so six axis-aligned faces give rank 6, however long each is held: the
/// remaining three directions (misalignment, scale) are then fitted to noise.
struct PoseConstraint
{
    int rank = 0;          ///< singular values above kConditionLimit⁻¹ × the largest
    double condition = 0;  ///< largest / smallest singular value (infinite below 9 poses or rank 9)
    static constexpr double kConditionLimit = 100;
    [[nodiscard]] bool constrained() const { return rank == 9; }
};
PoseConstraint poseConstraint(const std::vector<Eigen::Vector3d> &poseMeans, const NormFitResult &fit, double g);

/// The whole unknown-orientation procedure on a recording: the reference variance of an initial static
/// period, imu_tk's static-interval rule at threshold multipliers (default 2…10), per multiplier the
/// intervals with at least `intervalSamples` samples, their first `intervalSamples` samples (or their
/// means when intervalSamples is 0), the norm fit; the multiplier with the lowest cost wins.
struct MultiPositionOptions
{
    double g = 9.80665;
    std::size_t initialStaticSamples = 0; ///< rows [0, n) of the initial static period
    std::size_t window = 101;
    std::vector<double> thresholdMultipliers{2, 3, 4, 5, 6, 7, 8, 9, 10};
    std::size_t intervalSamples = 100;  ///< imu_tk's default; 0 = fit the interval means
    std::size_t minIntervalLength = 100; ///< shorter static intervals are not used
    std::size_t minIntervals = 12;
};

struct MultiPositionResult
{
    NormFitResult fit;
    double referenceVarianceNorm = 0; ///< ‖var(initial static)‖, input unit²
    double thresholdMultiplier = 0;
    double threshold = 0;             ///< input unit²
    std::vector<StillInterval> intervals; ///< the static intervals used (≥ minIntervalLength), rows [begin, end)
    std::vector<PositionStats> positions; ///< statistics of each used interval
    PoseConstraint constraint;            ///< of the used intervals' means, at the fit
    struct Trial
    {
        double multiplier = 0;
        std::size_t intervals = 0;
        std::optional<double> cost;
    };
    std::vector<Trial> trials; ///< one per multiplier, for the report
};

/// Rows of an initial static period of `seconds` from timestamps, by imu_tk's rule: up to and including the
/// first sample at or after t₀ + seconds.
std::size_t initialStaticSamples(const std::vector<double> &t, double seconds);

std::optional<MultiPositionResult> multiPositionCalibration(const Channels &acc, const MultiPositionOptions &options,
                                                            QString *error);

} // namespace imulab::calibration
