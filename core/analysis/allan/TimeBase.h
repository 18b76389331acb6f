#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace imulab::allan {

/// A run of samples taken evenly: the first and last time (s) and how many. A stored recording
/// gives one per chunk (from the chunk index, without reading samples); a time column one per sample.
struct TimeRun
{
    double t0 = 0, t1 = 0;
    long long n = 0;
};

/// The sample period an Allan analysis assumes, and the holes the time base has.
struct TimeBase
{
    double tau0 = 0;           ///< s
    long long gaps = 0;        ///< places where at least one sample is missing
    long long missing = 0;     ///< samples missing there, estimated from the period
    bool nominal = false;      ///< τ0 is the stated rate's, not measured from the times
};

/// The one τ0 rule and the one gap check, for the GUI and the CLI alike:
/// - τ0 is the nominal period when the source states one (a stored recording's rate, --rate,
///   --tau0): a device's clock, which gaps and jitter in the time stamps do not shift; otherwise
///   the mean step (t_last − t_first) / (n − 1) of the times;
/// - a gap is a step between runs longer than 1.5 periods, or a run whose span exceeds (n − 1)
///   periods by more than half a period, with the period the nominal one or else the median step.
/// Times must increase; `error` says where they do not.
std::optional<TimeBase> timeBase(const std::vector<TimeRun> &runs, double nominalPeriod, QString *error);
/// Runs of one sample each from a time column.
std::vector<TimeRun> runsOfTimes(const std::vector<double> &t);
/// "SOURCE: N gap(s) (M samples missing) in the time base; the analysis assumes evenly spaced
/// samples at τ0 = X s", or empty when there is none.
QString gapWarning(const QString &source, const TimeBase &base);

} // namespace imulab::allan
