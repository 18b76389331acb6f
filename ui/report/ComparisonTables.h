#pragma once

#include "report/ReportDocument.h"

#include <QColor>
#include <QJsonObject>

namespace imulab::report {

/// A stored comparison (a `comparison` result's coefficients) as the tables people read: the
/// comparison window shows them and the report prints them, so both say the same digits.
struct ComparisonTables
{
    Table criteria;     ///< criterion, outcome, value and limit; shaded by outcome
    Table calibration;  ///< Table 6: per axis bias and S before, after, change; the spreads
    Table matrix;       ///< M, misalignment, non-orthogonality, gyro biases: before, after, change
    Table allan;        ///< per channel the c·σ_min region before and after, change, z
    Table coefficients; ///< IEEE 952 coefficients before ± 1σ, after ± 1σ, change, z
    Table signal;       ///< per signal-test run the amplitude, THD, reference error and lag
    QString gravity;    ///< the corrected-gravity check in one sentence
};

ComparisonTables comparisonTables(const QJsonObject &comparison);

/// The shade of a criterion's outcome ("pass", "fail", anything else: inconclusive).
QColor outcomeColour(const QString &outcome);
/// The shade of a summary row (a spread, a mean).
QColor summaryColour();

} // namespace imulab::report
