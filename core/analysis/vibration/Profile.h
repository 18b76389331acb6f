#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::vibration {

/// One point of a random ASD breakpoint table; consecutive points are joined by straight lines on
/// log-log axes (a constant slope in dB/oct between them).
struct Breakpoint
{
    double frequencyHz = 0;
    double asd = 0; ///< acceleration spectral density, g²/Hz
};

/// A swept narrow band of random on the broadband background (MIL-STD-810E/F "narrowband random on
/// random"): over [fLoHz, fHiHz] its level replaces the background (see ProfileFigures.h).
struct NarrowBand
{
    double fLoHz = 0;
    double fHiHz = 0;
    double asd = 0;             ///< g²/Hz
    double sweepRateHzPerS = 0; ///< the band's sweep rate, Hz/s
};

enum class SweepMode { Linear, Logarithmic };

/// A sine sweep f1 → f2. The rate is Hz/s for a linear sweep and octaves per minute for a
/// logarithmic one, the units the standards write them in.
struct SineSweep
{
    double f1Hz = 0;
    double f2Hz = 0;
    double amplitudeG = 0; ///< g peak
    double rate = 0;       ///< Hz/s (Linear) or oct/min (Logarithmic)
    SweepMode mode = SweepMode::Logarithmic;
};

/// The controller's limits: ASD alarm and abort lines at ±alarmDb and ±abortDb around the profile,
/// and the overall g-rms within ±grmsFraction (MIL-STD-810 style defaults).
struct Tolerances
{
    double alarmDb = 3;
    double abortDb = 6;
    double grmsFraction = 0.10;
};

/// A vibration profile as it is stored in a step's parameters: numbers as given, nothing derived.
struct Profile
{
    QString name;
    QString description;
    std::vector<Breakpoint> breakpoints;
    /// A "sweep rate" of the broadband background, Hz/s, when the source gives one (the paper does).
    /// Random broadband is not normally swept; the value is kept as given and only its consequences
    /// are shown (ProfileFigures::warnings).
    std::optional<double> broadbandSweepRateHzPerS;
    std::vector<NarrowBand> narrowBands;
    std::vector<SineSweep> sineSweeps;
    Tolerances tolerances;
    /// The section length the profile was written for (s), for sweeps per section; a plan's section
    /// passes its own planned duration instead.
    std::optional<double> sectionDurationS;

    [[nodiscard]] double fMinHz() const { return breakpoints.empty() ? 0 : breakpoints.front().frequencyHz; }
    [[nodiscard]] double fMaxHz() const { return breakpoints.empty() ? 0 : breakpoints.back().frequencyHz; }
};

/// Everything wrong with `p`, one sentence each (empty: valid): at least two breakpoints,
/// frequencies positive and increasing, ASD levels positive, narrow bands inside the breakpoint
/// range and not overlapping, rates and amplitudes positive, 0 < alarm ≤ abort, 0 < g-rms fraction < 1.
QStringList validate(const Profile &p);

/// "f:P,f:P,…" (Hz:g²/Hz) into breakpoints; nullopt and the reason for a malformed item.
std::optional<std::vector<Breakpoint>> parseBreakpoints(const QString &text, QString *error);

} // namespace imulab::vibration
