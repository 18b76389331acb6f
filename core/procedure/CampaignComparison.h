#pragma once

#include "analysis/allan/AllanCurve.h"
#include "analysis/comparison/Verdict.h"
#include "store/Entities.h"

#include <QJsonObject>

#include <optional>
#include <vector>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

class Campaign;

/// The stored results a before/after comparison reads (any of them may be missing).
struct ComparisonInputs
{
    std::optional<store::Result> calibrationBefore, calibrationAfter, allanBefore, allanAfter;
    std::vector<std::pair<store::Result, store::Result>> signalRuns; ///< the same run before and after
    /// Curves computed from files rather than stored (allanBefore/After then stay empty), and the
    /// files a result or curve came from when it is not a stored one (named in the JSON instead of an id).
    std::optional<QVector<allan::AllanCurve>> allanCurvesBefore, allanCurvesAfter;
    QString calibrationBeforeFile, calibrationAfterFile, allanBeforeFile, allanAfterFile;
};

/// The comparison as computed: the JSON of `imulab-cli compare` (keys calibration, gravity, allan,
/// signal_tests, criteria, verdict), the assessment it came to, and what it read.
struct ComparisonReport
{
    QJsonObject json;
    comparison::Assessment assessment;
    std::vector<qint64> resultIds;    ///< the results compared
    std::vector<qint64> recordingIds; ///< the recordings they came from (the gravity check reads them)
};

/// The current results of campaign `c`'s steps before and after the vibration: six-position,
/// static (Allan), and each signal-test run that has both.
ComparisonInputs campaignInputs(const Campaign &c);

/// Compares `inputs` under `criteria` (paper §6): Table 6 and the spreads, the corrected-gravity check
/// on the first `gravitySeconds` of each static recording (raw and with the same phase's
/// calibration), each channel's Allan deviation (the c·σ_min region with its uncertainty, the IEEE 952
/// coefficients' changes), the signal-test runs, the criteria and the verdict. Nullopt with why when
/// a stored result cannot be read.
std::optional<ComparisonReport> compareResults(const store::Connection &db, const ComparisonInputs &inputs,
                                               const comparison::Criteria &criteria, QString *error, double gravitySeconds = 900);

/// The comparison step's criteria: its parameters' `criteria` over the defaults, `c` as the
/// region factor; nullopt with why for a wrong one.
std::optional<comparison::Criteria> stepCriteria(const QJsonObject &parameters, QString *error);

/// Runs comparison step `position` of `campaign` (running): compares the campaign's current results
/// under the step's criteria and stores the comparison as the step's result (kind `comparison`: the
/// criteria and the results compared in parameters, the comparison in coefficients, the recordings
/// it read as inputs; a redo supersedes the step's earlier one). The new result's id.
std::optional<qint64> runComparisonStep(const store::Connection &db, Campaign &campaign, int position, QString *error);

} // namespace imulab::procedure
