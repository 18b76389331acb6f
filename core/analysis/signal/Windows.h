#pragma once

#include "analysis/signal/SineFit.h"

#include <vector>

namespace imulab::signaltest {

/// Which fit a record (and each of its windows) gets.
enum class Model { ThreeParameter, FourParameter, Chirp };

/// One window of a record: its start time (the record's clock) and its fit. A 3-parameter window
/// is fitted at the record's frequency, a 4-parameter one from it, a chirp window with the law; its
/// phase refers to the record's first sample, so a steady sine has the same phase in every window.
struct WindowFit
{
    double tStart = 0;
    double tCentre = 0;
    SineFit fit;
};

/// Windows of a whole number of cycles (the integer nearest `seconds`·f, at least one) of the
/// frequency `frequencyHz` (a chirp's: the law's at the window's start), stepped by (1 − overlap)
/// of their length, over the record; a window with fewer than 8 samples (a gap) is left out.
/// Nullopt with why when a window's fit fails or no window fits in the record.
std::optional<std::vector<WindowFit>> windowFits(const std::vector<double> &t, const std::vector<double> &y, Model model,
                                                 double frequencyHz, const ChirpLaw &law, double seconds, double overlap,
                                                 QString *error);

/// How steady the windows' amplitude, phase and offset are (paper §5.3, output stability).
struct Stability
{
    double mean = 0;               ///< amplitude, the data's unit
    double cv = 0;                 ///< standard deviation / mean
    double peakToPeak = 0;         ///< max − min amplitude
    double driftPercentPerMin = 0; ///< least-squares slope of amplitude over time, % of the mean per minute
    double phaseDriftRadPerMin = 0;
    double offsetStd = 0;
};
/// Over at least two windows; all zero for fewer.
Stability stability(const std::vector<WindowFit> &windows);

} // namespace imulab::signaltest
