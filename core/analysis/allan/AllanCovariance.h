#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <vector>

namespace imulab::allan {

/// Squared IEEE 952 coefficients of the random terms, in the signal's units (see NoiseFit):
/// quantization Q² (u²·s²), white noise N² (u²·s), bias instability B² (u²), random walk K² (u²/s),
/// rate ramp R² (u²/s²). The ramp is deterministic; it adds scatter only through its cross term
/// with the noise, (R/M)·Σ d_k.
struct NoiseLevels
{
    double q2 = 0, n2 = 0, b2 = 0, k2 = 0, r2 = 0;
};

/// The covariance between the overlapping Allan variance estimates of one record at several τ, for
/// Gaussian noise made of the IEEE 952 random terms. Each estimate averages squared second
/// differences of the phase; two second differences are jointly Gaussian with a covariance that the
/// terms' generalized autocovariances give exactly (white phase Q²·δ(u), random-walk phase −N²|u|/2,
/// flicker B²u²ln|u|/2π, integrated random walk K²|u|³/12), so cov(σ̂²(τ1), σ̂²(τ2)) is a sum over
/// the lags between the two sets of differences. The sums depend only on the grid, so they are
/// computed once per term pair and the matrix for any levels is a cheap weighted sum of them.
class AllanCovariance
{
public:
    /// One row of the curve: averaging factor m, number of terms (Stable32's #) and τ = m·τ0.
    struct Point
    {
        std::size_t m = 1;
        std::size_t terms = 1;
        double tau = 0;
    };

    explicit AllanCovariance(std::vector<Point> points);

    /// Covariance matrix of σ̂²(τ_i), for these levels.
    [[nodiscard]] Eigen::MatrixXd matrix(const NoiseLevels &levels) const;
    [[nodiscard]] std::size_t size() const { return m_points.size(); }

private:
    static constexpr int kTypes = 4; // the random terms Q, N, B, K
    struct PairSums
    {
        std::array<double, kTypes *(kTypes + 1) / 2> quadratic{}; // Σ count·c_s·c_t, s ≤ t
        std::array<double, kTypes> linear{};                      // Σ count·c_t, for the ramp
    };
    static PairSums lagSums(const Point &a, const Point &b, double tau0);

    std::vector<Point> m_points;
    std::vector<PairSums> m_sums; // upper triangle, row-major
};

} // namespace imulab::allan
