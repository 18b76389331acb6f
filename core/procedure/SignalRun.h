#pragma once

#include "analysis/signal/Windows.h"
#include "model/SampleBlock.h"
#include "model/TimeSeries.h"
#include "sim/VirtualImu.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace imulab::procedure {

/// One run of a signal-test step (paper §5.3), as its parameters plan it: a sine or a one-way
/// linear sweep along one axis of the unit, at a commanded peak acceleration. SI inside.
struct SignalRun
{
    enum class Kind { Sine, Sweep };
    QString name;
    Kind kind = Kind::Sine;
    int axis = 0;              ///< 0 = x, 1 = y, 2 = z
    double amplitude = 0;      ///< m/s², peak
    double frequencyHz = 0;    ///< a sine's
    double f1Hz = 0, f2Hz = 0; ///< a sweep's, from and to
    double rateHzPerS = 0;
    double durationS = 0;
    bool sweepBack = false; ///< a run planned before sweeps went one way: f1 → f2 → f1 in its duration

    /// A run of a step's `runs`; nullopt with why for one the step's check would refuse.
    static std::optional<SignalRun> fromJson(const QJsonObject &run, QString *error);
    /// What the technician sets on the shaker controller, with units ("Sine along x: 0.3 g peak
    /// (2.942 m/s²) at 6 Hz, for 30 s").
    [[nodiscard]] QString instruction() const;
    /// The same motion for the virtual unit, starting at `t0` on its clock.
    [[nodiscard]] sim::SineMotion motion(double t0) const;
};

/// What one run's recording shows, on the excited axis unless said otherwise.
/// A run against the reference accelerometer beside the unit (paper §5.3), when its record is given.
struct ReferenceFigures
{
    double amplitude = 0;             ///< the reference's, m/s² (a sweep's: the mean of its windows)
    double amplitudeErrorPercent = 0; ///< the unit's amplitude against the reference's
    double phaseDiffRad = 0;          ///< the unit's phase − the reference's (a sweep's: at its middle frequency)
    double delayS = 0;                ///< how long the unit lags the reference (a sweep's: the difference of their starts)
};

struct SignalRunFigures
{
    signaltest::SineFit fit;          ///< a sine's 4-parameter fit (the record's), a sweep's mean window
    double amplitudeErrorPercent = 0; ///< fitted against commanded amplitude
    double frequencyErrorPpm = 0;     ///< a sine's fitted frequency against the commanded one
    double thd = 0;                   ///< a sine's, 5 harmonics by least squares
    double sinadDb = 0;
    signaltest::ResidualFigures residual; ///< a sine's THD+N, NRMSE and peak residual
    signaltest::Stability stability;  ///< over windows of whole cycles (about 1 s)
    std::vector<signaltest::WindowFit> windows;
    std::array<double, 3> crossAxis{}; ///< other axes' amplitude at the run's frequency / the excited one's (0 for itself)
    double flatnessDb = 0;             ///< a sweep's: 20·log10(max/min window amplitude)
    double sweepStartS = 0;            ///< a sweep's start, estimated (the recording's clock, s)
    std::optional<ReferenceFigures> reference;
    /// A sweep's windows: their fitted frequency and amplitude, in time order.
    [[nodiscard]] QJsonObject toJson(const SignalRun &run) const;
};

/// The figures of `run` from its recording `b`, and against the reference accelerometer's record
/// `reference` (m/s² on the recording's clock) when one is given; nullopt with why (too short, no
/// sine where one was commanded: "the unit did not see the motion"; a reference that reads none).
std::optional<SignalRunFigures> analyseSignalRun(const SignalRun &run, const SampleBlock &b, QString *error,
                                                 const TimeSeries *reference = nullptr);

/// What a step's runs show taken together (paper §5.3), for each pair of runs that differ in one
/// thing only: linearity (two levels of a sine, same axis and frequency: the ratio of the measured
/// amplitudes to that of the commanded ones, − 1), frequency dependence (two frequencies, same axis
/// and level: the measured amplitude's change, dB) and a sweep's up/down hysteresis (the same band
/// both ways: the largest difference of the amplitude at the same frequency, dB).
struct SignalComparison
{
    enum class Kind { Linearity, FrequencyDependence, Hysteresis } kind = Kind::Linearity;
    int axis = 0;
    QString first, second; ///< the runs' names
    double value = 0;      ///< Linearity: a fraction; the others: dB
    [[nodiscard]] QString describe() const; ///< "linearity z, 0.3 → 0.6 g: +0.12 %"
};
std::vector<SignalComparison> compareSignalRuns(const std::vector<SignalRun> &runs,
                                                const std::vector<const SignalRunFigures *> &figures);

} // namespace imulab::procedure
