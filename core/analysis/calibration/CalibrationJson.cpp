#include "analysis/calibration/CalibrationJson.h"

#include "analysis/calibration/Calibration.h"

namespace imulab::calibration {

QJsonArray toJson(const Eigen::Vector3d &v) { return {v[0], v[1], v[2]}; }

QJsonArray toJson(const Eigen::Matrix3d &m)
{
    return {toJson(Eigen::Vector3d(m.row(0).transpose())), toJson(Eigen::Vector3d(m.row(1).transpose())),
            toJson(Eigen::Vector3d(m.row(2).transpose()))};
}

QJsonObject sixPositionResultToJson(const SixPositionResult &r)
{
    QJsonObject o;
    o[QStringLiteral("method")] = QStringLiteral("six_position_closed_form");
    o[QStringLiteral("input_units")] = QJsonObject{{QStringLiteral("acc"), QStringLiteral("m/s^2")},
                                                   {QStringLiteral("gyro"), QStringLiteral("rad/s")}};
    o[QStringLiteral("g")] = r.g;
    o[QStringLiteral("bias")] = toJson(r.calibration.bias);
    o[QStringLiteral("bias_all_six")] = toJson(r.biasAllSix);
    if (r.scaleFactor)
        o[QStringLiteral("scale_factor")] = toJson(*r.scaleFactor);
    o[QStringLiteral("M")] = toJson(r.calibration.M);
    o[QStringLiteral("sigma_M")] = toJson(r.sigmaM);
    o[QStringLiteral("sigma_bias")] = toJson(r.sigmaBias);
    o[QStringLiteral("misalignment_convention")] = misalignmentConvention();
    o[QStringLiteral("misalignment_deg")] = toJson(r.misalignment.axisDeg);
    o[QStringLiteral("non_orthogonality_deg")] = toJson(r.misalignment.nonOrthogonalityDeg);
    o[QStringLiteral("residual")] = r.residual;
    if (r.gyro)
        o[QStringLiteral("gyro_bias")] = toJson(r.gyro->bias);
    QJsonObject readBackJson;
    for (const auto &rb : calibration::readBack(r.calibration, r.positions, r.g))
        readBackJson[rb.label] = rb.normError;
    o[QStringLiteral("read_back")] = readBackJson;
    QJsonArray positions;
    for (const auto &p : r.positions)
        positions.append(QJsonObject{{QStringLiteral("label"), p.label},
                                     {QStringLiteral("n"), qint64(p.n)},
                                     {QStringLiteral("mean"), toJson(p.mean)},
                                     {QStringLiteral("std"), toJson(p.std)},
                                     {QStringLiteral("tilt_deg"), p.tiltDeg}});
    o[QStringLiteral("positions")] = positions;
    return o;
}

} // namespace imulab::calibration
