#include "analysis/allan/AllanCovariance.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace imulab::allan {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kW[3] = {1.0, -2.0, 1.0}; // second difference x(t + 2τ) − 2x(t + τ) + x(t)

// Pairs of averaging factors up to this sum are summed lag by lag where the differences overlap;
// longer ones are integrated over the lag, piece by piece between the kinks, which is within
// ~1/(m1 + m2)² of the sum.
constexpr std::size_t kExactSpan = 256;
// The flicker term's covariance decays only as 1/lag² outside the two differences' span: its tail
// is followed out to this many spans.
constexpr double kFlickerTailSpans = 16;

// 8-point Gauss–Legendre on [−1, 1]: exact for the degree-7 integrand of the polynomial terms.
constexpr double kGlX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                            0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGlW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                            0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// Generalized autocovariance of the phase for unit level of each term (N, B, K), u in s. Valid for
/// second differences, which cancel any polynomial of degree ≤ 1 in either time.
inline void gcov(double u, double g[3])
{
    const double a = std::abs(u);
    g[0] = -0.5 * a;                                        // white rate: the phase is a random walk
    g[1] = a > 0 ? u * u * std::log(a) / (2 * kPi) : 0.0;   // flicker rate
    g[2] = a * a * a / 12.0;                                // random-walk rate: integrated random walk
}

struct Offsets
{
    double v[9];        // a·m1 − b·m2, in samples
    double weight[9];   // w_a·w_b
};

Offsets offsets(double m1, double m2)
{
    Offsets o{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            o.v[a * 3 + b] = a * m1 - b * m2;
            o.weight[a * 3 + b] = kW[a] * kW[b];
        }
    return o;
}

/// c_t(L) for t = N, B, K: the covariance of the differences d_k(τ1) and d_{k+L}(τ2).
inline void lagCovariance(const Offsets &o, double lag, double tau0, double c[3])
{
    c[0] = c[1] = c[2] = 0;
    double g[3];
    for (int i = 0; i < 9; ++i) {
        gcov(tau0 * (o.v[i] - lag), g);
        for (int t = 0; t < 3; ++t)
            c[t] += o.weight[i] * g[t];
    }
}

/// ln k for the integers the lag-by-lag sums meet (|k| ≤ 4·kExactSpan).
const std::vector<double> &integerLogs()
{
    static const std::vector<double> table = [] {
        std::vector<double> t(4 * kExactSpan + 1, 0.0);
        for (std::size_t k = 1; k < t.size(); ++k)
            t[k] = std::log(double(k));
        return t;
    }();
    return table;
}

/// lagCovariance() at an integer lag, with ln|u| from the table: u = τ0·k, and the ln τ0 part of
/// u² ln|u| is a polynomial the second differences cancel, so only k² ln|k| is left.
inline void integerLagCovariance(const Offsets &o, double lag, double tau0, double c[3])
{
    const auto &logs = integerLogs();
    c[0] = c[1] = c[2] = 0;
    for (int i = 0; i < 9; ++i) {
        const double k = o.v[i] - lag, a = std::abs(k);
        c[0] += o.weight[i] * (-0.5 * a);
        c[1] += o.weight[i] * (a > 0 ? k * k * logs[std::size_t(a)] : 0.0);
        c[2] += o.weight[i] * a * a * a;
    }
    c[0] *= tau0;
    c[1] *= tau0 * tau0 / (2 * kPi);
    c[2] *= tau0 * tau0 * tau0 / 12.0;
}

/// c_Q(L): the white-phase term is a delta, so only lags that line two sampling instants up count.
inline double quantizationCovariance(const Offsets &o, double lag)
{
    double c = 0;
    for (int i = 0; i < 9; ++i)
        if (o.v[i] == lag)
            c += o.weight[i];
    return c;
}

/// Number of (k, l) pairs with l − k = L, 0 ≤ k < M1, 0 ≤ l < M2.
inline double pairCount(double lag, double M1, double M2)
{
    return std::max(0.0, std::min(M1, M2 - lag) - std::max(0.0, -lag));
}

inline int pairIndex(int s, int t) // s ≤ t, over kTypes = 4
{
    return s * 4 - s * (s - 1) / 2 + (t - s);
}

} // namespace

AllanCovariance::AllanCovariance(std::vector<Point> points) : m_points(std::move(points))
{
    const std::size_t n = m_points.size();
    m_sums.resize(n * (n + 1) / 2);
    const double tau0 = n ? m_points.front().tau / double(m_points.front().m) : 1.0;
    // Rows of the upper triangle dealt round the cores: the pairs are independent.
    const unsigned workers = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
    auto rows = [&](unsigned first) {
        for (std::size_t i = first; i < n; i += workers) {
            std::size_t k = i * n - i * (i - 1) / 2; // index of (i, i) in the row-major upper triangle
            for (std::size_t j = i; j < n; ++j)
                m_sums[k++] = lagSums(m_points[i], m_points[j], tau0);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < workers; ++w)
        pool.emplace_back(rows, w);
    rows(0);
    for (auto &t : pool)
        t.join();
}

AllanCovariance::PairSums AllanCovariance::lagSums(const Point &p1, const Point &p2, double tau0)
{
    PairSums s{};
    const double m1 = double(p1.m), m2 = double(p2.m), M1 = double(p1.terms), M2 = double(p2.terms);
    const Offsets o = offsets(m1, m2);
    const double span = 2 * (m1 + m2);
    // Lags where the covariance can be non-zero: the differences overlap, plus the flicker tail;
    // and where pairs exist at all.
    const double lo = std::max(-M1, -2 * m2 - kFlickerTailSpans * span);
    const double hi = std::min(M2, 2 * m1 + kFlickerTailSpans * span);
    auto accumulate = [&](double lag, double weight, double q, bool integer = false) {
        double c[3];
        if (integer)
            integerLagCovariance(o, lag, tau0, c);
        else
            lagCovariance(o, lag, tau0, c);
        const double all[4] = {q, c[0], c[1], c[2]};
        for (int a = 0; a < kTypes; ++a) {
            s.linear[std::size_t(a)] += weight * all[a];
            for (int b = a; b < kTypes; ++b)
                s.quadratic[std::size_t(pairIndex(a, b))] += weight * all[a] * all[b];
        }
    };

    // Where the differences overlap, the polynomial terms change slope at every lag that lines two
    // instants up; summed lag by lag while that is cheap, else integrated piece by piece.
    const double coreLo = std::max(lo, -2 * m2), coreHi = std::min(hi, 2 * m1);
    const bool exact = p1.m + p2.m <= kExactSpan;
    if (exact)
        for (double lag = std::ceil(coreLo); lag <= coreHi; ++lag) {
            const double count = pairCount(lag, M1, M2);
            if (count > 0)
                accumulate(lag, count, quantizationCovariance(o, lag), true);
        }

    // Kinks of the integrand: where two sampling instants coincide, where the pair count bends, and
    // a geometric grid over the flicker tails.
    std::vector<double> knots(o.v, o.v + 9);
    knots.insert(knots.end(), {0.0, M2 - M1, lo, hi});
    for (double w = span / 4; w < kFlickerTailSpans * span; w *= 2) {
        knots.push_back(2 * m1 + w);
        knots.push_back(-2 * m2 - w);
    }
    std::sort(knots.begin(), knots.end());
    knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        double a = std::max(lo, knots[i]), b = std::min(hi, knots[i + 1]);
        if (exact) { // the core is summed already: only the tails, from the first lag past it
            if (b <= coreHi + 1 && a >= coreLo - 1)
                continue;
            if (a < coreHi + 1 && b > coreHi + 1)
                a = coreHi + 1;
            if (b > coreLo - 1 && a < coreLo - 1)
                b = coreLo - 1;
            // The sum from an integer lag on, as an integral: half a lag more at the near end.
            if (a >= coreHi + 1)
                a -= 0.5;
            if (b <= coreLo - 1)
                b += 0.5;
        }
        if (!(b > a))
            continue;
        // Inside the differences' span two sub-pieces (the flicker term has a log kink at each
        // knot); the tails are smooth, and only flicker lives there.
        const bool tail = a >= 2 * m1 || b <= -2 * m2;
        const int halves = tail ? 1 : 2;
        for (int half = 0; half < halves; ++half) {
            const double pa = a + (b - a) * half / halves, pb = a + (b - a) * (half + 1) / halves;
            const double mid = 0.5 * (pa + pb), rad = 0.5 * (pb - pa);
            for (int g = 0; g < 8; ++g) {
                const double lag = mid + rad * kGlX[g];
                accumulate(lag, rad * kGlW[g] * pairCount(lag, M1, M2), 0.0);
            }
        }
    }
    if (exact)
        return s;
    // The white-phase term only at the lags that line two instants up (integers here).
    std::vector<double> qLags(o.v, o.v + 9);
    std::sort(qLags.begin(), qLags.end());
    qLags.erase(std::unique(qLags.begin(), qLags.end()), qLags.end());
    for (double lag : qLags) {
        const double count = pairCount(lag, M1, M2);
        const double q = quantizationCovariance(o, lag);
        if (count <= 0 || q == 0)
            continue;
        double c[3];
        lagCovariance(o, lag, tau0, c);
        s.linear[0] += count * q;
        s.quadratic[std::size_t(pairIndex(0, 0))] += count * q * q;
        for (int t = 0; t < 3; ++t)
            s.quadratic[std::size_t(pairIndex(0, t + 1))] += count * q * c[t];
    }
    return s;
}

Eigen::MatrixXd AllanCovariance::matrix(const NoiseLevels &levels) const
{
    const auto n = Eigen::Index(m_points.size());
    Eigen::MatrixXd cov(n, n);
    const double lv[kTypes] = {levels.q2, levels.n2, levels.b2, levels.k2};
    std::size_t k = 0;
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i; j < n; ++j, ++k) {
            const auto &s = m_sums[k];
            double quadratic = 0, linear = 0;
            for (int a = 0; a < kTypes; ++a) {
                linear += lv[a] * s.linear[std::size_t(a)];
                for (int b = a; b < kTypes; ++b)
                    quadratic += (a == b ? 1.0 : 2.0) * lv[a] * lv[b] * s.quadratic[std::size_t(pairIndex(a, b))];
            }
            const Point &p1 = m_points[std::size_t(i)], &p2 = m_points[std::size_t(j)];
            const double MM = double(p1.terms) * double(p2.terms);
            // σ̂² = Σ (Rτ² + d)²/(2τ²M) and cov(d², d'²) = 2·cov(d, d')² for jointly Gaussian d, d'.
            cov(i, j) = cov(j, i) = quadratic / (2.0 * p1.tau * p1.tau * p2.tau * p2.tau * MM) + levels.r2 * linear / MM;
        }
    return cov;
}

} // namespace imulab::allan
