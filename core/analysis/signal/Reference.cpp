#include "analysis/signal/Reference.h"

#include <QCoreApplication>

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>

namespace imulab::signaltest {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::signaltest::Reference", s); }

constexpr double kPi = 3.14159265358979323846;

double wrap(double a)
{
    a = std::remainder(a, 2 * kPi);
    return a <= -kPi ? a + 2 * kPi : a;
}

template <typename T> std::optional<T> failWith(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return std::nullopt;
}

} // namespace

std::optional<ReferenceComparison> compareWithReference(const SineFit &imu, double imuT0, Model model, const ChirpLaw &law,
                                                        const std::vector<double> &tRef, const std::vector<double> &yRef,
                                                        QString *error)
{
    if (tRef.size() < 3 || tRef.size() != yRef.size())
        return failWith<ReferenceComparison>(error, tr("the reference holds %1 samples: too few to fit").arg(tRef.size()));
    QString why;
    const auto ref = model == Model::Chirp ? fitChirp(tRef, yRef, law, &why) : fit3(tRef, yRef, imu.frequencyHz, &why);
    if (!ref)
        return failWith<ReferenceComparison>(error, tr("the reference: %1").arg(why));
    if (!(ref->amplitude / std::sqrt(2.0) > ref->residualRms))
        return failWith<ReferenceComparison>(error, tr("the reference reads no motion at %1 Hz (%2 fitted under %3 rms of noise)")
                                                        .arg(imu.frequencyHz)
                                                        .arg(ref->amplitude, 0, 'g', 3)
                                                        .arg(ref->residualRms, 0, 'g', 3));
    ReferenceComparison c;
    c.reference = *ref;
    c.amplitudeError = imu.amplitude / ref->amplitude - 1;
    // Each phase refers to its own record's first sample (a chirp's to its law, one clock for both).
    const double w = 2 * kPi * imu.frequencyHz;
    c.phaseDiffRad = model == Model::Chirp ? wrap(imu.phaseRad - ref->phaseRad)
                                           : wrap((imu.phaseRad - w * imuT0) - (ref->phaseRad - w * tRef.front()));
    c.delayS = -c.phaseDiffRad / w;
    return c;
}

std::optional<std::vector<double>> resampleAt(const std::vector<double> &t, const std::vector<double> &tRef,
                                              const std::vector<double> &yRef, QString *error)
{
    if (tRef.size() < 2 || tRef.size() != yRef.size())
        return failWith<std::vector<double>>(error, tr("the reference holds %1 samples").arg(tRef.size()));
    if (t.empty() || t.front() < tRef.front() || t.back() > tRef.back())
        return failWith<std::vector<double>>(
            error, tr("the reference (%1 … %2 s) does not cover the IMU's record (%3 … %4 s)")
                       .arg(tRef.front()).arg(tRef.back()).arg(t.empty() ? 0 : t.front()).arg(t.empty() ? 0 : t.back()));
    std::vector<double> out(t.size());
    std::size_t j = 1;
    for (std::size_t i = 0; i < t.size(); ++i) {
        while (j + 1 < tRef.size() && tRef[j] < t[i])
            ++j;
        const double a = tRef[j - 1], b = tRef[j];
        out[i] = b > a ? yRef[j - 1] + (yRef[j] - yRef[j - 1]) * (t[i] - a) / (b - a) : yRef[j];
    }
    return out;
}

std::optional<std::vector<TransferPoint>> transferFunction(const std::vector<double> &t, const std::vector<double> &imu,
                                                           const std::vector<double> &tRef, const std::vector<double> &yRef,
                                                           double segmentSeconds, double fLo, double fHi, QString *error)
{
    if (t.size() < 8 || imu.size() != t.size())
        return failWith<std::vector<TransferPoint>>(error, tr("%1 samples are too few for a transfer function").arg(t.size()));
    const double dt = (t.back() - t.front()) / double(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i)
        if (std::fabs(t[i] - t[i - 1] - dt) > 0.01 * dt)
            return failWith<std::vector<TransferPoint>>(error, tr("the IMU's record is not evenly sampled (at %1 s): a transfer "
                                                                  "function needs one rate")
                                                                   .arg(t[i]));
    const auto x = resampleAt(t, tRef, yRef, error);
    if (!x)
        return std::nullopt;
    const auto n = static_cast<std::size_t>(std::llround(segmentSeconds / dt));
    if (n < 8 || 2 * n > t.size())
        return failWith<std::vector<TransferPoint>>(error, tr("segments of %1 s need a record of at least twice that").arg(segmentSeconds));
    std::vector<double> hann(n);
    for (std::size_t i = 0; i < n; ++i)
        hann[i] = 0.5 - 0.5 * std::cos(2 * kPi * double(i) / double(n));
    const std::size_t bins = n / 2 + 1;
    std::vector<std::complex<double>> gxy(bins);
    std::vector<double> gxx(bins), gyy(bins);
    Eigen::FFT<double> fft;
    std::vector<double> xs(n), ys(n);
    std::vector<std::complex<double>> X, Y;
    for (std::size_t from = 0; from + n <= t.size(); from += n / 2) {
        double mx = 0, my = 0;
        for (std::size_t i = 0; i < n; ++i) {
            mx += (*x)[from + i];
            my += imu[from + i];
        }
        mx /= double(n);
        my /= double(n);
        for (std::size_t i = 0; i < n; ++i) {
            xs[i] = ((*x)[from + i] - mx) * hann[i];
            ys[i] = (imu[from + i] - my) * hann[i];
        }
        fft.fwd(X, xs);
        fft.fwd(Y, ys);
        for (std::size_t k = 0; k < bins; ++k) {
            gxy[k] += std::conj(X[k]) * Y[k];
            gxx[k] += std::norm(X[k]);
            gyy[k] += std::norm(Y[k]);
        }
    }
    std::vector<TransferPoint> out;
    for (std::size_t k = 1; k < bins; ++k) {
        const double f = double(k) / (double(n) * dt);
        if (f < fLo || f > fHi || !(gxx[k] > 0) || !(gyy[k] > 0))
            continue;
        const std::complex<double> h = gxy[k] / gxx[k];
        out.push_back({f, std::abs(h), std::arg(h), std::norm(gxy[k]) / (gxx[k] * gyy[k])});
    }
    return out;
}

} // namespace imulab::signaltest
