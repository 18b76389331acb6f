#pragma once

#include "analysis/signal/Windows.h"

#include <QString>

#include <optional>
#include <vector>

namespace imulab::signaltest {

/// The IMU against the reference accelerometer beside it (paper §5.3): both read the same motion,
/// each on its own clock (a channel of the same recording, or a file from a DAQ), both in m/s².
struct ReferenceComparison
{
    SineFit reference;         ///< the reference's fit, at the IMU's frequency (a chirp's: with its law)
    double amplitudeError = 0; ///< IMU amplitude / reference amplitude − 1
    double phaseDiffRad = 0;   ///< IMU phase − reference phase at one instant, (−π, π]
    double delayS = 0;         ///< how long the IMU lags the reference: −phase difference / (2πf)
};

/// Compares the IMU's fit `imu` (made with `model`, on a record whose first sample is at `imuT0`)
/// with the reference record (`tRef`, `yRef`), fitted the same way: a sine at the IMU's frequency,
/// a sweep with the same law. Nullopt with why when the reference cannot be fitted.
std::optional<ReferenceComparison> compareWithReference(const SineFit &imu, double imuT0, Model model, const ChirpLaw &law,
                                                        const std::vector<double> &tRef, const std::vector<double> &yRef,
                                                        QString *error);

/// One frequency of the IMU/reference transfer function over a sweep: H1 = G_xy/G_xx (x the
/// reference, y the IMU) from Welch averages (Hann, half-overlapping segments) and the coherence
/// |G_xy|²/(G_xx·G_yy) that says how far to trust it.
struct TransferPoint
{
    double frequencyHz = 0;
    double gain = 0; ///< |H1|
    double phaseRad = 0;
    double coherence = 0;
};

/// H1 and coherence of `imu` against `ref`, the reference read at the IMU's sample times `t`
/// (linearly between its own samples), on segments of `segmentSeconds`; the points between `fLo`
/// and `fHi` Hz. Nullopt with why for a record shorter than two segments or unevenly sampled.
std::optional<std::vector<TransferPoint>> transferFunction(const std::vector<double> &t, const std::vector<double> &imu,
                                                           const std::vector<double> &tRef, const std::vector<double> &yRef,
                                                           double segmentSeconds, double fLo, double fHi, QString *error);

/// The reference's samples at times `t`, linearly between its own; nullopt with why when `t` goes
/// outside the reference's record.
std::optional<std::vector<double>> resampleAt(const std::vector<double> &t, const std::vector<double> &tRef,
                                              const std::vector<double> &yRef, QString *error);

} // namespace imulab::signaltest
