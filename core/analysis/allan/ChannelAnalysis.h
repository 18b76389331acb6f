#pragma once

#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/Coefficients.h"
#include "analysis/allan/NoiseFit.h"

#include <QString>

#include <optional>
#include <vector>

namespace imulab::allan {

/// What one analysis of one channel asks for: the GUI's curves and `imulab-cli allan` use the same.
struct ChannelSettings
{
    AllanOptions analysis;       ///< estimators, τ grid, intervals
    bool phase = false;          ///< the values are phase (time error), not rate
    /// The IEEE 952 noise fit on the curve: none, when it can be made (a curve is still a result
    /// without it, the GUI's case), or required (a failed fit is an error, `allan --fit`).
    enum class Fit { No, IfPossible, Required } fit = Fit::IfPossible;
    double c = 1.4142135623730951; ///< bias-instability region factor (paper: √2)
};

/// One channel's results: every estimator's rows, and on the curve the fit and the region are
/// taken from (OADEV when asked for, else the first estimator) the noise fit and the region.
struct ChannelResult
{
    QString name;
    Quantity quantity = Quantity::Other;
    AllanResult result;
    std::vector<AllanRow> curve; ///< the fitted estimator's rows, ascending τ
    std::optional<BiasInstabilityRegion> region;
    std::optional<NoiseFit> fit;
};

/// The one computation of a channel's Allan deviation. `values` (rate unless settings.phase) are
/// consumed: the phase is made in place. `source` names the input in errors ("recording 12",
/// a file). Returns nothing with `error` set when the channel cannot be analysed (too few samples
/// for an estimator, a non-finite deviation, a required fit that fails), or with `error` empty if
/// `progress` cancelled.
std::optional<ChannelResult> analyseChannel(const QString &source, const QString &name, std::vector<double> values,
                                            double tau0, const ChannelSettings &settings, QString *error,
                                            const ProgressCallback &progress = {});

} // namespace imulab::allan
