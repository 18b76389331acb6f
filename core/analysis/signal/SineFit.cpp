#include "analysis/signal/SineFit.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <QCoreApplication>

#include <cmath>
#include <algorithm>
#include <complex>
#include <functional>
#include <limits>

namespace imulab::signaltest {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::signaltest::SineFit", s); }

constexpr double kTwoPi = 6.283185307179586476925286766559;

template<typename T>
std::optional<T> failWith(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return std::nullopt;
}

/// Fills rows [first, first + rows of `block`) of the design matrix.
using RowFill = std::function<void(Eigen::Index first, Eigen::Ref<Eigen::MatrixXd> block)>;

/// Solves min |D x − y| by Householder QR, the rows streamed in blocks (TSQR: the triangle of the
/// rows so far is stacked on the next block and factored again), so a 3.6 M-sample record needs a
/// few kilobytes, not a matrix of its size. Nullopt when D is rank-deficient (a frequency of zero,
/// a harmonic at Nyquist, too few distinct times). The residual rms comes with it (|R(k, k)| of
/// the augmented [D | y] is the residual norm).
std::optional<Eigen::VectorXd> solve(Eigen::Index rows, Eigen::Index cols, const RowFill &fill, const std::vector<double> &y,
                                     double *residualRms)
{
    constexpr Eigen::Index kBlock = 2048;
    const Eigen::Index k = cols;
    Eigen::MatrixXd work(k + 1 + kBlock, k + 1);
    Eigen::Index have = 0; // rows of the triangle at the top of `work`
    for (Eigen::Index first = 0; first < rows; first += kBlock) {
        const Eigen::Index b = std::min(kBlock, rows - first);
        fill(first, work.block(have, 0, b, k));
        work.block(have, k, b, 1) = Eigen::Map<const Eigen::VectorXd>(y.data() + first, b);
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(work.topRows(have + b));
        const Eigen::Index r = std::min(have + b, k + 1);
        work.topRows(r) = qr.matrixQR().topRows(r).triangularView<Eigen::Upper>();
        have = r;
    }
    if (have < k)
        return std::nullopt;
    const auto triangle = work.topLeftCorner(k, k);
    double largest = 0;
    for (Eigen::Index i = 0; i < k; ++i)
        largest = std::max(largest, std::abs(triangle(i, i)));
    for (Eigen::Index i = 0; i < k; ++i)
        if (!(std::abs(triangle(i, i)) > 1e-10 * largest))
            return std::nullopt;
    Eigen::VectorXd x = triangle.triangularView<Eigen::Upper>().solve(work.block(0, k, k, 1));
    if (residualRms)
        *residualRms = have > k ? std::abs(work(k, k)) / std::sqrt(double(rows)) : 0.0;
    return x;
}

/// The design [cos φ, sin φ, 1] of a 3-parameter fit at the phases `phase(i)`.
RowFill sineRows(const std::function<double(Eigen::Index)> &phase)
{
    return [phase](Eigen::Index first, Eigen::Ref<Eigen::MatrixXd> block) {
        for (Eigen::Index i = 0; i < block.rows(); ++i) {
            const double ph = phase(first + i);
            block(i, 0) = std::cos(ph);
            block(i, 1) = std::sin(ph);
            block(i, 2) = 1.0;
        }
    };
}

Eigen::VectorXd relativeTimes(const std::vector<double> &t)
{
    Eigen::VectorXd r(Eigen::Index(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i)
        r[Eigen::Index(i)] = t[i] - t.front();
    return r;
}

Eigen::Map<const Eigen::VectorXd> vec(const std::vector<double> &v) { return {v.data(), Eigen::Index(v.size())}; }

QString checkInput(const std::vector<double> &t, const std::vector<double> &y, std::size_t minimum)
{
    if (t.size() != y.size())
        return tr("%1 times for %2 values").arg(t.size()).arg(y.size());
    if (t.size() < minimum)
        return tr("%1 samples are too few for this fit (at least %2)").arg(t.size()).arg(minimum);
    for (std::size_t i = 0; i < t.size(); ++i)
        if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
            return tr("sample %1 is not a finite number").arg(i + 1);
    return {};
}

/// The record's sample period: the median spacing (robust to jitter and gaps).
double medianPeriod(const std::vector<double> &t)
{
    std::vector<double> dt;
    dt.reserve(t.size());
    for (std::size_t i = 1; i < t.size(); ++i)
        dt.push_back(t[i] - t[i - 1]);
    std::nth_element(dt.begin(), dt.begin() + std::ptrdiff_t(dt.size() / 2), dt.end());
    return dt[dt.size() / 2];
}

/// The amplitude of the projection of y (mean removed) on a sine at `w`: a cheap look at the
/// periodogram, for the frequency search before the 4-parameter iteration.
double projection(const Eigen::VectorXd &t, const std::vector<double> &y, double mean, double w)
{
    double c = 0, s = 0;
    for (Eigen::Index i = 0; i < t.size(); ++i) {
        const double ph = w * t[i];
        c += (y[std::size_t(i)] - mean) * std::cos(ph);
        s += (y[std::size_t(i)] - mean) * std::sin(ph);
    }
    return std::hypot(c, s);
}

/// A, B, C at phase φ(t) → the fit's amplitude, phase and offset.
SineFit fromComponents(double a, double b, double c, double frequencyHz, double residualRms)
{
    SineFit f;
    f.frequencyHz = frequencyHz;
    f.amplitude = std::hypot(a, b);
    f.phaseRad = std::atan2(-b, a);
    f.offset = c;
    f.residualRms = residualRms;
    return f;
}

std::optional<SineFit> fitPhase(const std::function<double(Eigen::Index)> &phase, const std::vector<double> &y, double frequencyHz,
                               QString *error)
{
    double rms = 0;
    const auto x = solve(Eigen::Index(y.size()), 3, sineRows(phase), y, &rms);
    if (!x)
        return failWith<SineFit>(error, tr("the sine fit is singular at %1 Hz (too few distinct sample times, or f = 0)").arg(frequencyHz));
    return fromComponents((*x)[0], (*x)[1], (*x)[2], frequencyHz, rms);
}

} // namespace

std::optional<SineFit> fit3(const std::vector<double> &t, const std::vector<double> &y, double frequencyHz, QString *error)
{
    if (const QString why = checkInput(t, y, 3); !why.isEmpty())
        return failWith<SineFit>(error, why);
    if (!(frequencyHz > 0) || !std::isfinite(frequencyHz))
        return failWith<SineFit>(error, tr("the frequency must be a positive number of Hz, not %1").arg(frequencyHz));
    const Eigen::VectorXd tr0 = relativeTimes(t);
    const double w = kTwoPi * frequencyHz;
    return fitPhase([&](Eigen::Index i) { return w * tr0[i]; }, y, frequencyHz, error);
}

std::optional<double> estimateFrequency(const std::vector<double> &t, const std::vector<double> &y, QString *error)
{
    if (const QString why = checkInput(t, y, 16); !why.isEmpty())
        return failWith<double>(error, why);
    const double period = medianPeriod(t);
    if (!(period > 0))
        return failWith<double>(error, tr("the record has no duration"));
    // The samples on the grid of the median period (a gap stays zeros), Hann-windowed, mean removed,
    // zero-padded to a power of two ≥ 2 × the grid (finer bins for the peak pick).
    const std::size_t n = std::size_t(std::llround((t.back() - t.front()) / period)) + 1;
    if (n > (std::size_t(1) << 26))
        return failWith<double>(error, tr("the record spans too many sample periods for a DFT estimate; give a start frequency"));
    std::size_t m = 1;
    while (m < 2 * n)
        m <<= 1;
    const double rate = 1.0 / period;
    const double mean = vec(y).mean();
    std::vector<double> x(m, 0.0);
    for (std::size_t i = 0; i < y.size(); ++i) {
        const std::size_t k = std::min(n - 1, std::size_t(std::llround((t[i] - t.front()) / period)));
        x[k] = (y[i] - mean) * 0.5 * (1 - std::cos(kTwoPi * double(k) / double(n - 1)));
    }
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, x);
    std::size_t peak = 1;
    for (std::size_t k = 2; k < m / 2; ++k)
        if (std::norm(spectrum[k]) > std::norm(spectrum[peak]))
            peak = k;
    if (std::norm(spectrum[peak]) <= 0)
        return failWith<double>(error, tr("the record is constant: no frequency to estimate"));
    // A parabola through the log magnitudes of the peak bin and its neighbours (Gaussian interpolation:
    // close to exact for a Hann window's main lobe); the 4-parameter fit refines it.
    const double l = std::log(std::abs(spectrum[peak - 1]) + 1e-300), c = std::log(std::abs(spectrum[peak])),
                 r = std::log(std::abs(spectrum[peak + 1]) + 1e-300);
    const double curvature = l - 2 * c + r;
    const double delta = curvature < 0 ? 0.5 * (l - r) / curvature : 0.0;
    return (double(peak) + std::clamp(delta, -1.0, 1.0)) * rate / double(m);
}

std::optional<SineFit> fit4(const std::vector<double> &t, const std::vector<double> &y, std::optional<double> startHz, QString *error,
                            int maxIterations)
{
    if (const QString why = checkInput(t, y, 5); !why.isEmpty())
        return failWith<SineFit>(error, why);
    const bool given = startHz.has_value();
    if (!startHz) {
        startHz = estimateFrequency(t, y, error);
        if (!startHz)
            return std::nullopt;
    }
    const Eigen::VectorXd tr0 = relativeTimes(t);
    const double span = tr0[tr0.size() - 1];
    const double nyquist = 0.5 / medianPeriod(t);
    if (!(*startHz > 0) || *startHz >= nyquist)
        return failWith<SineFit>(error, tr("the start frequency %1 Hz is not within 0…%2 Hz").arg(*startHz).arg(nyquist));
    // Within the DFT's resolution 1/T the cost has one minimum but flat shoulders: from a start the
    // caller gives, the periodogram's peak over ±1 bin, sampled at quarter bins, is where the
    // iteration starts.
    const double mean = vec(y).mean(), bin = kTwoPi / span;
    double w = kTwoPi * *startHz, best = projection(tr0, y, mean, w);
    const double w0 = w;
    for (int k = given ? -4 : 1; k <= (given ? 4 : 0); ++k) { // the interpolated DFT is closer than that already
        const double wk = w0 + 0.25 * k * bin;
        if (wk <= 0 || wk >= kTwoPi * nyquist)
            continue;
        if (const double p = projection(tr0, y, mean, wk); p > best) {
            best = p;
            w = wk;
        }
    }
    auto start = fitPhase([&](Eigen::Index i) { return w * tr0[i]; }, y, w / kTwoPi, error);
    if (!start)
        return std::nullopt;
    double a = start->amplitude * std::cos(start->phaseRad), b = -start->amplitude * std::sin(start->phaseRad);
    double cost = start->residualRms;
    for (int it = 1; it <= maxIterations; ++it) {
        const auto x = solve(tr0.size(), 4,
                             [&](Eigen::Index first, Eigen::Ref<Eigen::MatrixXd> block) {
                                 for (Eigen::Index i = 0; i < block.rows(); ++i) {
                                     const double ti = tr0[first + i], c = std::cos(w * ti), s = std::sin(w * ti);
                                     block(i, 0) = c;
                                     block(i, 1) = s;
                                     block(i, 2) = 1.0;
                                     block(i, 3) = (-a * s + b * c) * ti;
                                 }
                             },
                             y, nullptr);
        if (!x)
            return failWith<SineFit>(error, tr("the 4-parameter fit became singular at %1 Hz").arg(w / kTwoPi));
        // Gauss–Newton, its step bounded by half a bin and halved until the cost does not rise; the
        // 3-parameter fit that measures the cost is the next linearisation's A and B.
        double dw = std::clamp((*x)[3], -0.5 * bin, 0.5 * bin);
        std::optional<SineFit> at;
        bool descended = false;
        for (int halving = 0; halving <= 30 && !descended; ++halving) {
            if (halving > 0)
                dw *= 0.5;
            const double wt = w + dw;
            if (!(wt > 0) || wt / kTwoPi >= nyquist || !std::isfinite(wt))
                continue;
            at = fitPhase([&](Eigen::Index i) { return wt * tr0[i]; }, y, wt / kTwoPi, error);
            if (!at)
                return std::nullopt;
            descended = at->residualRms <= cost * (1 + 1e-12);
        }
        if (at && !descended) { // no step lowers the cost: w is the minimum
            at = fitPhase([&](Eigen::Index i) { return w * tr0[i]; }, y, w / kTwoPi, error);
            if (at)
                at->iterations = it;
            return at;
        }
        if (!at)
            return failWith<SineFit>(error, tr("the 4-parameter fit left 0…%1 Hz (from a start at %2 Hz): give a closer start "
                                               "frequency")
                                                .arg(nyquist)
                                                .arg(*startHz));
        w += dw;
        cost = std::min(cost, at->residualRms);
        a = at->amplitude * std::cos(at->phaseRad);
        b = -at->amplitude * std::sin(at->phaseRad);
        if (std::abs(dw) <= 1e-12 * w) {
            at->iterations = it;
            return at;
        }
    }
    return failWith<SineFit>(error, tr("the 4-parameter fit did not converge in %1 iterations (from %2 Hz, at %3 Hz)")
                                        .arg(maxIterations)
                                        .arg(*startHz)
                                        .arg(w / kTwoPi));
}

std::optional<SineFit> fitChirp(const std::vector<double> &t, const std::vector<double> &y, const ChirpLaw &law, QString *error)
{
    if (const QString why = checkInput(t, y, 3); !why.isEmpty())
        return failWith<SineFit>(error, why);
    const auto phase = [&](Eigen::Index i) {
        const double tau = t[std::size_t(i)] - law.startS;
        return kTwoPi * (law.f0Hz * tau + 0.5 * law.rateHzPerS * tau * tau);
    };
    return fitPhase(phase, y, law.frequencyAt(0.5 * (t.front() + t.back())), error);
}

std::optional<double> estimateChirpStart(const std::vector<double> &t, const std::vector<double> &y, double f0Hz,
                                         double rateHzPerS, double durationS, QString *error)
{
    if (const QString why = checkInput(t, y, 16); !why.isEmpty())
        return failWith<double>(error, why);
    if (!(durationS > 0) || !(rateHzPerS != 0) || !(f0Hz > 0))
        return failWith<double>(error, tr("a sweep needs a start frequency, a rate and a duration"));
    // The sweep may stick out of the record by a tenth of its length at either end.
    const double first = t.front() - 0.1 * durationS, last = t.back() - 0.9 * durationS;
    if (last < first)
        return failWith<double>(error, tr("a record of %1 s cannot hold a sweep of %2 s").arg(t.back() - t.front()).arg(durationS));
    const auto span = [&](double start) {
        const auto lo = std::size_t(std::lower_bound(t.begin(), t.end(), start) - t.begin());
        const auto hi = std::size_t(std::upper_bound(t.begin(), t.end(), start + durationS) - t.begin());
        return std::pair{lo, hi};
    };
    const auto phaseAt = [&](double time, double start) {
        const double tau = time - start;
        return kTwoPi * (f0Hz * tau + 0.5 * rateHzPerS * tau * tau);
    };
    // Coarse: the projection on the law over the candidate's span, mean removed.
    const auto projectionAt = [&](double start) {
        const auto [lo, hi] = span(start);
        if (hi < lo + 16)
            return 0.0;
        double mean = 0;
        for (std::size_t i = lo; i < hi; ++i)
            mean += y[i];
        mean /= double(hi - lo);
        double c = 0, s = 0;
        for (std::size_t i = lo; i < hi; ++i) {
            const double ph = phaseAt(t[i], start);
            c += (y[i] - mean) * std::cos(ph);
            s += (y[i] - mean) * std::sin(ph);
        }
        return 2 * std::hypot(c, s) / double(hi - lo);
    };
    const double step = 0.25 / (std::fabs(rateHzPerS) * durationS);
    double best = first, bestScore = -1;
    for (double start = first; start <= last + 1e-12; start += step)
        if (const double score = projectionAt(start); score > bestScore) {
            bestScore = score;
            best = start;
        }
    // Fine: the chirp fit's residual on a fixed set of samples, which is smooth in the start: the
    // candidate's span less the search radius at each end, so that every sample is inside the sweep
    // (one outside would pull the fit); twice, the second time on the refined span.
    double radius = step;
    std::optional<SineFit> fit;
    for (int pass = 0; pass < 2; ++pass, radius = step / 4) {
        const auto lo = std::size_t(std::lower_bound(t.begin(), t.end(), best + radius) - t.begin());
        const auto hi = std::size_t(std::upper_bound(t.begin(), t.end(), best + durationS - radius) - t.begin());
        if (hi < lo + 16)
            return failWith<double>(error, tr("too few samples in the sweep's span"));
        const std::vector<double> ts(t.begin() + std::ptrdiff_t(lo), t.begin() + std::ptrdiff_t(hi));
        const std::vector<double> ys(y.begin() + std::ptrdiff_t(lo), y.begin() + std::ptrdiff_t(hi));
        const auto fitness = [&](double start) { // least squares: the start that leaves the least
            const auto f = fitChirp(ts, ys, ChirpLaw{f0Hz, rateHzPerS, start}, nullptr);
            return f ? -f->residualRms : -1e300;
        };
        constexpr double kGolden = 0.6180339887498949;
        double a = best - radius, b = best + radius;
        double c = b - kGolden * (b - a), d = a + kGolden * (b - a), fc = fitness(c), fd = fitness(d);
        while (b - a > 1e-9 * std::max(1.0, std::fabs(best))) {
            if (fc > fd) {
                b = d, d = c, fd = fc;
                c = b - kGolden * (b - a), fc = fitness(c);
            } else {
                a = c, c = d, fc = fd;
                d = a + kGolden * (b - a), fd = fitness(d);
            }
        }
        best = 0.5 * (a + b);
        fit = fitChirp(ts, ys, ChirpLaw{f0Hz, rateHzPerS, best}, nullptr);
    }
    if (!fit || fit->amplitude / std::sqrt(2.0) < fit->residualRms)
        return failWith<double>(error, tr("no sweep from %1 Hz at %2 Hz/s stands above the noise").arg(f0Hz).arg(rateHzPerS));
    return best;
}

std::optional<Harmonics> harmonics(const std::vector<double> &t, const std::vector<double> &y, double frequencyHz, int count,
                                   QString *error)
{
    if (count < 1)
        return failWith<Harmonics>(error, tr("at least the fundamental: 1 harmonic or more"));
    if (const QString why = checkInput(t, y, std::size_t(2 * count + 2)); !why.isEmpty())
        return failWith<Harmonics>(error, why);
    if (!(frequencyHz > 0) || count * frequencyHz >= 0.5 / medianPeriod(t))
        return failWith<Harmonics>(error, tr("harmonic %1 of %2 Hz is at or above the Nyquist frequency %3 Hz")
                                              .arg(count)
                                              .arg(frequencyHz)
                                              .arg(0.5 / medianPeriod(t)));
    const Eigen::VectorXd tr0 = relativeTimes(t);
    Harmonics h;
    const auto x = solve(tr0.size(), 2 * count + 1,
                         [&](Eigen::Index first, Eigen::Ref<Eigen::MatrixXd> block) {
                             for (Eigen::Index i = 0; i < block.rows(); ++i) {
                                 block(i, 0) = 1.0;
                                 const double ph = kTwoPi * frequencyHz * tr0[first + i];
                                 // Harmonic k from k − 1 by one complex rotation, not two more trig calls.
                                 const std::complex<double> step(std::cos(ph), std::sin(ph));
                                 std::complex<double> z = step;
                                 for (int k = 1; k <= count; ++k, z *= step) {
                                     block(i, 2 * k - 1) = z.real();
                                     block(i, 2 * k) = z.imag();
                                 }
                             }
                         },
                         y, &h.residualRms);
    if (!x)
        return failWith<Harmonics>(error, tr("the harmonic fit is singular: harmonic %1 of %2 Hz is at or above the Nyquist frequency, "
                                             "or the record is too short")
                                              .arg(count)
                                              .arg(frequencyHz));
    double higher = 0;
    for (int k = 1; k <= count; ++k) {
        const double r = std::hypot((*x)[2 * k - 1], (*x)[2 * k]);
        h.amplitudes.push_back(r);
        if (k > 1)
            higher += r * r;
    }
    h.thd = h.amplitudes.front() > 0 ? std::sqrt(higher) / h.amplitudes.front() : 0;
    return h;
}

double sinadDb(double amplitude, double residualRms)
{
    return residualRms > 0 ? 20 * std::log10(amplitude / std::sqrt(2.0) / residualRms) : std::numeric_limits<double>::infinity();
}

std::optional<double> enob(double fullScaleRange, double residualRms)
{
    if (!(fullScaleRange > 0) || !(residualRms > 0))
        return std::nullopt;
    return std::log2(fullScaleRange / (residualRms * std::sqrt(12.0)));
}

ResidualFigures residualFigures(const std::vector<double> &t, const std::vector<double> &y, const SineFit &fit, const ChirpLaw *law)
{
    ResidualFigures r;
    if (t.empty() || t.size() != y.size())
        return r;
    const double twoPi = 2 * std::acos(-1.0);
    double sum = 0, lo = y.front(), hi = y.front();
    for (std::size_t i = 0; i < t.size(); ++i) {
        double phase;
        if (law) {
            const double tau = t[i] - law->startS;
            phase = twoPi * (law->f0Hz * tau + 0.5 * law->rateHzPerS * tau * tau);
        } else {
            phase = twoPi * fit.frequencyHz * (t[i] - t.front());
        }
        const double e = y[i] - (fit.amplitude * std::cos(phase + fit.phaseRad) + fit.offset);
        sum += e * e;
        r.peak = std::max(r.peak, std::fabs(e));
        lo = std::min(lo, y[i]);
        hi = std::max(hi, y[i]);
    }
    const double rms = std::sqrt(sum / double(t.size()));
    r.thdPlusNoise = fit.amplitude > 0 ? rms / (fit.amplitude / std::sqrt(2.0)) : 0;
    r.nrmse = hi > lo ? rms / (hi - lo) : 0;
    return r;
}

} // namespace imulab::signaltest
