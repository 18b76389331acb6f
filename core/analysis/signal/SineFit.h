#pragma once

#include <QString>

#include <optional>
#include <vector>

/// Sine fits of IEEE Std 1057 (also 1241) for the signal tests of the paper's §5.3: a known motion
/// read by the IMU. Any time base (uneven sampling and gaps allowed); times are taken relative to
/// the first sample, and every least-squares problem is solved by QR, not normal equations.
///
/// Convention: y(t) ≈ R·cos(2πf·t + θ) + C = A·cos(2πf·t) + B·sin(2πf·t) + C, with R = √(A²+B²),
/// θ = atan2(−B, A), t from the first sample. Units of R, C and the residual are the data's.
namespace imulab::signaltest {

struct SineFit
{
    double frequencyHz = 0;
    double amplitude = 0; ///< R
    double phaseRad = 0;  ///< θ, in (−π, π]
    double offset = 0;    ///< C
    double residualRms = 0;
    int iterations = 0; ///< of the 4-parameter fit (0 for the others)
};

/// The 3-parameter fit at a known frequency; nullopt with why (too few samples, a singular problem).
std::optional<SineFit> fit3(const std::vector<double> &t, const std::vector<double> &y, double frequencyHz, QString *error);

/// The 4-parameter fit (frequency unknown), Gauss–Newton from `startHz` (or, without one, from the
/// interpolated-DFT estimate) until the frequency step is below 1e-12 of it; nullopt with why when
/// it does not converge within `maxIterations` or the frequency leaves (0, Nyquist).
std::optional<SineFit> fit4(const std::vector<double> &t, const std::vector<double> &y, std::optional<double> startHz,
                            QString *error, int maxIterations = 100);

/// The strongest sinusoid's frequency from the DFT of the record (on the grid of its median period,
/// Hann window, zero-padded ×2), interpolated between bins; a start for fit4, within a fraction of the DFT's
/// resolution 1/T. Nullopt with why for too short or constant a record.
std::optional<double> estimateFrequency(const std::vector<double> &t, const std::vector<double> &y, QString *error);

/// A linear sweep's phase law: f(t) = f0 + rate·(t − start), t on the record's own clock (not
/// relative to the first sample).
struct ChirpLaw
{
    double f0Hz = 0;
    double rateHzPerS = 0;
    double startS = 0;
    [[nodiscard]] double frequencyAt(double t) const { return f0Hz + rateHzPerS * (t - startS); }
};

/// The 3-parameter fit with a known sweep law: y ≈ A·cos φ(t) + B·sin φ(t) + C, φ = 2π(f0·τ + rate·τ²/2),
/// τ = t − start. Its θ is relative to φ; `frequencyHz` is the law's at the record's middle.
std::optional<SineFit> fitChirp(const std::vector<double> &t, const std::vector<double> &y, const ChirpLaw &law, QString *error);

/// Where a sweep of known f0 and signed rate began when no trigger says so: the start S (on the
/// record's clock) whose law, fitted over the sweep's own span [S, S + duration], explains the most
/// amplitude. A scan in steps of a quarter of the main lobe's half-width 1/(|rate|·duration), then a
/// golden-section search for the chirp fit's least residual. Nullopt with why when the record cannot
/// hold the whole sweep (a tenth of it may fall outside) or no sweep shows above the noise.
std::optional<double> estimateChirpStart(const std::vector<double> &t, const std::vector<double> &y, double f0Hz,
                                         double rateHzPerS, double durationS, QString *error);

/// The multi-harmonic least-squares fit at a known fundamental: R_k for k = 1…H, and THD =
/// √(Σ_{k≥2} R_k²)/R_1 (least squares, not an FFT: no leakage on a non-integer number of cycles).
struct Harmonics
{
    std::vector<double> amplitudes; ///< R_1 … R_H
    double thd = 0;
    double residualRms = 0;         ///< what the H harmonics and the offset leave (noise)
};
std::optional<Harmonics> harmonics(const std::vector<double> &t, const std::vector<double> &y, double frequencyHz, int count,
                                   QString *error);

/// What a fit leaves, sample by sample (y − the fitted sine; a chirp's with its `law`): THD+N, all
/// that is not the fundamental against it, residual rms/(R/√2); the NRMSE, residual rms over the
/// record's range (max − min); and the peak residual, where clipping or a shock shows first.
struct ResidualFigures
{
    double thdPlusNoise = 0;
    double nrmse = 0;
    double peak = 0; ///< the data's unit
};
ResidualFigures residualFigures(const std::vector<double> &t, const std::vector<double> &y, const SineFit &fit,
                                const ChirpLaw *law = nullptr);

/// SINAD = 20·log10((R/√2)/residual rms), dB (infinite for a zero residual).
double sinadDb(double amplitude, double residualRms);
/// ENOB = log2(FSR/(residual rms·√12)) for a full-scale range FSR in the data's unit; nullopt for a
/// zero residual or no range.
std::optional<double> enob(double fullScaleRange, double residualRms);

} // namespace imulab::signaltest
