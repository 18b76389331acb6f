#pragma once

#include "analysis/calibration/SixPosition.h"

#include <Eigen/Core>

#include <QJsonArray>
#include <QJsonObject>

namespace imulab::calibration {

/// [x, y, z] and [[row 0], [row 1], [row 2]]: the JSON of vectors and matrices in every
/// calibration output (the stored result, `imulab-cli calibrate`).
QJsonArray toJson(const Eigen::Vector3d &v);
QJsonArray toJson(const Eigen::Matrix3d &m);

/// The six-position result as the lab database keeps it (a `calibration` result's coefficients):
/// method, input units, g, bias (closed form and of all six), scale factor, M and its 1σ, bias 1σ,
/// misalignment and non-orthogonality (deg) with their convention, residual, gyro bias, the
/// read-back error per position and the positions' statistics. SI units (m/s², rad/s).
QJsonObject sixPositionResultToJson(const SixPositionResult &r);

} // namespace imulab::calibration
