#pragma once

#include "analysis/vibration/Profile.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::vibration {

/// A control spectrum exported by the shaker controller: lines of (f Hz, ASD g²/Hz).
struct ControlSpectrum
{
    QString path;
    std::vector<Breakpoint> lines;
    std::vector<qint64> fileLines; ///< 1-based file line of each spectral line
};

/// Reads a CSV of two columns, f (Hz) and ASD (g²/Hz): an optional header (columns found by name —
/// f, freq, frequency, f_hz, hz; asd, psd, asd_g2_per_hz, g2/hz, g²/hz — else the first two), `#`
/// comments, comma, semicolon, tab or space separated. Nothing is returned from a file with any bad
/// row; `error` then holds every problem, one "FILE:LINE: what" per line (a row that is not numbers,
/// a frequency not positive or not above the previous one, an ASD not positive).
std::optional<ControlSpectrum> readControlSpectrum(const QString &path, QString *error);

/// One line of the control spectrum against the profile.
struct LineCheck
{
    enum class Verdict { Within, Alarm, Abort, Outside };
    double frequencyHz = 0;
    double asd = 0;      ///< control, g²/Hz
    double lowerAsd = 0; ///< the background at f
    double upperAsd = 0; ///< the envelope at f (a narrow band's level inside its range)
    /// dB beyond the reference: 10·log10(asd/upper) above it, 10·log10(asd/lower) below it, 0 between.
    double deviationDb = 0;
    Verdict verdict = Verdict::Within; ///< Outside: not in the profile's frequency range, not judged
    qint64 fileLine = 0;
};

/// Convention for the swept narrow bands: a snapshot of the control spectrum shows each band at one
/// place in its range, so inside a band's range a line may lie anywhere from the background to the
/// band's level; outside the bands the two references coincide and the deviation is the plain
/// 10·log10(control/profile). Likewise the control's g-rms is within tolerance when it lies between
/// the background's g-rms × (1 − tol) and the envelope's × (1 + tol), both over the frequencies
/// control and profile share (the control spectrum integrated log-log between its lines).
struct ControlComparison
{
    std::vector<LineCheck> lines;
    int alarmLines = 0;   ///< beyond ±alarm, within ±abort
    int abortLines = 0;   ///< beyond ±abort
    int outsideLines = 0; ///< outside the profile's range
    double overlapLoHz = 0, overlapHiHz = 0;
    double controlGrms = 0;
    double referenceGrmsLow = 0;  ///< background over the overlap
    double referenceGrmsHigh = 0; ///< envelope over the overlap
    double grmsLowLimit = 0, grmsHighLimit = 0;
    bool grmsWithin = false;
    double worstDeviationDb = 0; ///< the line furthest out, signed
    double worstFrequencyHz = 0;
    QStringList notes; ///< e.g. the control does not cover the whole profile
};

ControlComparison compareControl(const Profile &profile, const ControlSpectrum &control);

} // namespace imulab::vibration
