#pragma once

#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/Coefficients.h"
#include "analysis/allan/NoiseFit.h"

#include <QMetaType>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::allan {

/// One Allan deviation curve as the views show it: which channel of which source, and its results.
struct AllanCurve
{
    QString label;   ///< e.g. "acc_x · static_12h.csv"
    QString channel; ///< the column, e.g. "acc_x"
    allan::Quantity quantity = allan::Quantity::Other;
    std::vector<allan::AllanRow> rows; ///< one estimator, ascending τ
    std::optional<allan::NoiseFit> fit;
    std::optional<allan::BiasInstabilityRegion> region;
};

} // namespace imulab::allan

Q_DECLARE_METATYPE(imulab::allan::AllanCurve)
