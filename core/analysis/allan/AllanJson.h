#pragma once

#include "analysis/allan/AllanCurve.h"

#include <QJsonObject>
#include <QJsonValue>

namespace imulab::allan {

/// The one JSON form of the Allan results, written by `imulab-cli allan --json` and kept in the lab
/// database as an `allan` result alike, and read back from both (results stored before these
/// fields existed included). Non-finite numbers are null.
QJsonValue jsonNumber(double v);
double numberFrom(const QJsonValue &v); ///< null → NaN

/// value, sigma, resolved, points; at_zero and upper_bound for a term not resolved; few_points.
QJsonObject coefficientToJson(const Coefficient &c);
Coefficient coefficientFromJson(const QJsonObject &o);
/// Q, N, B, K, R, tau_B, units, datasheet (in the quantity's usual units), readings, sigma_min,
/// tau_min, warnings.
QJsonObject noiseFitToJson(const NoiseFit &f, Quantity q);
NoiseFit noiseFitFromJson(const QJsonObject &o);
QJsonObject regionToJson(const BiasInstabilityRegion &r);
BiasInstabilityRegion regionFromJson(const QJsonObject &o);
/// A curve as the lab database keeps it: channel, label, quantity, estimator, rows
/// [m, τ, n, dev, α, α source, EDF, lo, hi], fit, region.
QJsonObject curveToJson(const AllanCurve &c);
AllanCurve curveFromJson(const QJsonObject &o);

} // namespace imulab::allan
