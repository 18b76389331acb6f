#pragma once

#include "analysis/allan/AllanAnalysis.h"

#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::allan {

/// One fitted IEEE 952 coefficient, in the signal's own unit system ("u" = the input's unit).
struct Coefficient
{
    double value = 0;
    double sigma = 0;       ///< 1σ; for a term not resolved, its 95 % upper bound (= upperBound)
    bool atZero = false;    ///< not resolved: the curve does not support this term, value is 0
    double upperBound = 0;  ///< 95 % one-sided upper bound when not resolved, else 0
    int dominantPoints = 0; ///< τ points where this term is the largest contribution
    bool fewPoints = false; ///< fewer than 3 such points: the value is poorly constrained
    [[nodiscard]] bool resolved() const { return !atZero; }
};

/// The IEEE Std 952 / 1293 five-term model
///   σ²(τ) = 3Q²/τ² + N²/τ + (2 ln2/π)·B² + K²τ/3 + R²τ²/2,
/// fitted by generalized least squares on σ² with the full covariance of the overlapping estimates
/// (AllanCovariance, from the model itself, iterated), non-negative. Only the terms the curve
/// supports are kept: of all term subsets, the one with the least χ² + kTermPenalty × terms; the
/// others are "not resolved" and get a 95 % upper bound. The 1σ of each kept term is from the GLS
/// covariance, scaled up by the reduced χ² when the model does not explain the curve.
/// Also the classic single readings: the −½ line at τ = 1 s, σ_min/0.664 with its τ, the +½ line at τ = 3 s.
struct NoiseFit
{
    Coefficient Q; ///< quantization, u·s
    Coefficient N; ///< white noise (velocity / angle random walk), u/√Hz = u·√s
    Coefficient B; ///< bias instability, u
    Coefficient K; ///< rate (acceleration) random walk, u/√s
    Coefficient R; ///< rate ramp, u/s
    double sigmaMin = 0; ///< u, the curve's minimum
    double tauMin = 0;   ///< s, where it is (the τ_B of datasheets)

    std::optional<double> readingN; ///< u/√Hz, the −½ line's value at τ = 1 s
    std::optional<double> readingB; ///< u, σ_min / 0.664
    std::optional<double> readingK; ///< u/√s, the +½ line's value at τ = 3 s
    QStringList warnings;           ///< one line each, for people

    /// The model's Allan deviation at τ.
    [[nodiscard]] double model(double tau) const;
};

/// χ² a term must save to be kept (an information criterion stricter than AIC's 2: a term that is
/// not there enters in about 2 % of records instead of 16 %).
inline constexpr double kTermPenalty = 5.4;

/// Fits rows of one OADEV (or ADEV) curve that carry an EDF. Needs at least 5 rows.
std::optional<NoiseFit> fitNoiseModel(const std::vector<AllanRow> &rows, QString *error = nullptr);

/// The paper's bias-instability region (§6): the τ interval where the curve stays below c·σ_min,
/// both ends interpolated on the log-log curve. An end the curve never climbs past is open.
struct BiasInstabilityRegion
{
    double c = 0;
    double level = 0;  ///< c·σ_min, u
    double tauLo = 0;  ///< s
    double tauHi = 0;  ///< s
    double width = 0;  ///< s, tauHi − tauLo
    bool openLo = false;
    bool openHi = false;
};
std::optional<BiasInstabilityRegion> biasInstabilityRegion(const std::vector<AllanRow> &rows, double c);

} // namespace imulab::allan
