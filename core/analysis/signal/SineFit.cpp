#include "analysis/signal/SineFit.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <QCoreApplication>

#include <cmath>
#include <algorithm>
#include <complex>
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

/// Solves min |D x − y| by Householder QR; nullopt when D is rank-deficient (a frequency of zero,
/// too few distinct times). The residual rms comes with it.
std::optional<Eigen::VectorXd> solve(const Eigen::MatrixXd &d, const Eigen::VectorXd &y, double *residualRms)
{
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(d);
    if (qr.rank() < d.cols())
        return std::nullopt;
    Eigen::VectorXd x = qr.solve(y);
    if (residualRms)
        *residualRms = std::sqrt((d * x - y).squaredNorm() / double(y.size()));
    return x;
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

/// The residual rms of the 3-parameter fit at `w` (the 4-parameter fit's cost).
double residualAt(const Eigen::VectorXd &t, const std::vector<double> &y, double w)
{
    Eigen::MatrixXd d(t.size(), 3);
    const Eigen::ArrayXd phase = (w * t).array();
    d.col(0) = phase.cos().matrix();
    d.col(1) = phase.sin().matrix();
    d.col(2).setOnes();
    double rms = std::numeric_limits<double>::infinity();
    solve(d, vec(y), &rms);
    return rms;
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

std::optional<SineFit> fitPhase(const Eigen::VectorXd &phase, const std::vector<double> &y, double frequencyHz, QString *error)
{
    Eigen::MatrixXd d(phase.size(), 3);
    d.col(0) = phase.array().cos().matrix();
    d.col(1) = phase.array().sin().matrix();
    d.col(2).setOnes();
    double rms = 0;
    const auto x = solve(d, vec(y), &rms);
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
    return fitPhase(kTwoPi * frequencyHz * relativeTimes(t), y, frequencyHz, error);
}

std::optional<double> estimateFrequency(const std::vector<double> &t, const std::vector<double> &y, QString *error)
{
    if (const QString why = checkInput(t, y, 16); !why.isEmpty())
        return failWith<double>(error, why);
    const double period = medianPeriod(t);
    if (!(period > 0))
        return failWith<double>(error, tr("the record has no duration"));
    // The samples on the grid of the median period (a gap stays zeros), Hann-windowed, mean removed,
    // zero-padded to a power of two ≥ 4 × the grid (finer bins for the peak pick).
    const std::size_t n = std::size_t(std::llround((t.back() - t.front()) / period)) + 1;
    if (n > (std::size_t(1) << 26))
        return failWith<double>(error, tr("the record spans too many sample periods for a DFT estimate; give a start frequency"));
    std::size_t m = 1;
    while (m < 4 * n)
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
    // Within the DFT's resolution 1/T the cost has one minimum but flat shoulders: the periodogram's
    // peak over ±1 bin, sampled at quarter bins, is where the iteration starts.
    const double mean = vec(y).mean(), bin = kTwoPi / span;
    double w = kTwoPi * *startHz, best = projection(tr0, y, mean, w);
    const double w0 = w;
    for (int k = -4; k <= 4; ++k) {
        const double wk = w0 + 0.25 * k * bin;
        if (wk <= 0 || wk >= kTwoPi * nyquist)
            continue;
        if (const double p = projection(tr0, y, mean, wk); p > best) {
            best = p;
            w = wk;
        }
    }
    auto start = fitPhase(w * tr0, y, w / kTwoPi, error);
    if (!start)
        return std::nullopt;
    double a = start->amplitude * std::cos(start->phaseRad), b = -start->amplitude * std::sin(start->phaseRad);
    double cost = start->residualRms;
    Eigen::MatrixXd d(tr0.size(), 4);
    for (int it = 1; it <= maxIterations; ++it) {
        const Eigen::ArrayXd phase = (w * tr0).array();
        const Eigen::ArrayXd c = phase.cos(), s = phase.sin();
        d.col(0) = c.matrix();
        d.col(1) = s.matrix();
        d.col(2).setOnes();
        d.col(3) = ((-a * s + b * c) * tr0.array()).matrix();
        const auto x = solve(d, vec(y), nullptr);
        if (!x)
            return failWith<SineFit>(error, tr("the 4-parameter fit became singular at %1 Hz").arg(w / kTwoPi));
        // Gauss–Newton, its step bounded by half a bin and halved until the cost does not rise.
        double dw = std::clamp((*x)[3], -0.5 * bin, 0.5 * bin);
        double next = residualAt(tr0, y, w + dw);
        for (int halving = 0; halving < 30 && !(next <= cost * (1 + 1e-12)); ++halving) {
            dw *= 0.5;
            next = residualAt(tr0, y, w + dw);
        }
        w += dw;
        cost = std::min(cost, next);
        if (!(w > 0) || w / kTwoPi >= nyquist || !std::isfinite(w))
            return failWith<SineFit>(error, tr("the 4-parameter fit left 0…%1 Hz (from a start at %2 Hz): give a closer start "
                                               "frequency")
                                                .arg(nyquist)
                                                .arg(*startHz));
        auto at = fitPhase(w * tr0, y, w / kTwoPi, error); // A, B for the next linearisation
        if (!at)
            return std::nullopt;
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
    Eigen::VectorXd phase(Eigen::Index(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double tau = t[i] - law.startS;
        phase[Eigen::Index(i)] = kTwoPi * (law.f0Hz * tau + 0.5 * law.rateHzPerS * tau * tau);
    }
    return fitPhase(phase, y, law.frequencyAt(0.5 * (t.front() + t.back())), error);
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
    Eigen::MatrixXd d(tr0.size(), 2 * count + 1);
    d.col(0).setOnes();
    for (int k = 1; k <= count; ++k) {
        const Eigen::ArrayXd phase = (kTwoPi * k * frequencyHz * tr0).array();
        d.col(2 * k - 1) = phase.cos().matrix();
        d.col(2 * k) = phase.sin().matrix();
    }
    Harmonics h;
    const auto x = solve(d, vec(y), &h.residualRms);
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

} // namespace imulab::signaltest
