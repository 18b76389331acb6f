#pragma once

#include "analysis/vibration/Profile.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::vibration {

// Convention for the swept narrow bands (docs/vibration.md): the profile's *envelope* is the
// broadband background with each narrow band's level replacing it over the band's whole range (a
// plateau), as if the swept band were everywhere at once. The overall g-rms, band-limited g-rms,
// velocity and displacement rms are those of the envelope: the conservative figures, and the ones
// the doc's table gives (paper: 10.95 / 12.17 g rms). The background alone (8.91 g rms for the
// paper) and the instantaneous g-rms of a band of finite width are given beside them.

/// g-rms over [fLoHz, fHiHz] of the envelope.
struct BandFigure
{
    double fLoHz = 0;
    double fHiHz = 0;
    double grms = 0;
};

/// One swept element: the broadband "sweep", a narrow band or a sine sweep.
struct SweepFigure
{
    enum class Kind { Broadband, NarrowBand, Sine };
    Kind kind = Kind::NarrowBand;
    double f1Hz = 0, f2Hz = 0;
    double rate = 0;
    bool octavesPerMinute = false;          ///< rate unit: oct/min, else Hz/s
    double oneWaySeconds = 0;               ///< one pass f1 → f2
    std::optional<double> sweepsPerSection; ///< one-way passes in the section duration
};

/// A sine sweep's own figures: rms, and the peak displacement at its lowest frequency (the stroke it needs).
struct SineFigure
{
    double rmsG = 0;              ///< amplitude/√2
    double peakDisplacementM = 0; ///< A·g/(2πf_min)², zero-to-peak
};

struct ProfileFigures
{
    double grms = 0;             ///< envelope, g rms
    double grmsBroadband = 0;    ///< the breakpoint table alone, g rms
    double velocityRmsMPerS = 0; ///< envelope, m/s rms: sqrt(∫ P·g²/(2πf)² df)
    double displacementRmsM = 0; ///< envelope, m rms: sqrt(∫ P·g²/(2πf)⁴ df)
    /// Peak-to-peak displacement estimate, 3σ each way: 6 × displacementRmsM (Gaussian random; to
    /// check against the shaker's stroke).
    double displacementPeakToPeakM = 0;
    std::vector<BandFigure> bands;   ///< one per narrow band
    std::vector<SweepFigure> sweeps; ///< broadband (if a rate is given), narrow bands, sine sweeps
    std::vector<SineFigure> sines;   ///< one per sine sweep
    std::optional<double> sectionDurationS;
    /// Figures that do not fit together (a sweep that does not fit the section, a partial last pass
    /// over 5 % of the section, a narrow band below the background): shown, never corrected.
    QStringList warnings;
};

/// The figures of a valid profile (validate() first). `sectionDurationS` overrides the profile's own.
ProfileFigures computeFigures(const Profile &p, std::optional<double> sectionDurationS = std::nullopt);

/// g² over [lo, hi] of the envelope (background with narrow-band plateaus).
double envelopeMeanSquare(const Profile &p, double lo, double hi);
/// g-rms over [lo, hi] of the envelope.
double bandGrms(const Profile &p, double lo, double hi);
/// The envelope ASD at f, g²/Hz (the narrow band's level inside a band, else the background).
double envelopeAsdAt(const Profile &p, double f);
/// The g-rms at any one moment if each swept narrow band is `bandwidthHz` wide (at most its range):
/// the background plus, per band, the fraction bandwidth/range of its excess over the background.
double instantaneousGrms(const Profile &p, double bandwidthHz);

/// A figure for people: at most `significant` digits, fixed-point, no trailing zeros (19850, 538.8,
/// 0.1103, 15, 0.1), C locale.
QString formatFigure(double v, int significant = 4);

/// Seconds for one pass of a sweep: |f2 − f1|/rate (Hz/s), or |log2(f2/f1)|/rate·60 (oct/min).
double sweepSeconds(double f1Hz, double f2Hz, double rate, bool octavesPerMinute);

} // namespace imulab::vibration
