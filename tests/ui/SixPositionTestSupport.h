#pragma once
// What the six-position wizard tests share: a unit with a known error model and white noise only, and
// the check of a stored calibration result against it within the noise bound.

#include "sim/ImuModel.h"
#include "sim/Presets.h"
#include "store/Entities.h"
#include "units/Units.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace imulab::test {

/// The paper's unit with white noise only and no temperature effects, and a known error model.
inline sim::ImuModel knownUnit()
{
    auto m = *sim::preset(QStringLiteral("paper"));
    for (auto *t : {&m.accel, &m.gyro}) {
        t->noise.biasInstability = 0;
        t->noise.rateRandomWalk = 0;
        t->noise.quantization = 0;
        t->noise.rateRamp = 0;
        t->resolution = 0;
        t->range = 0;
        t->biasTempCoeff.setZero();
        t->scaleTempCoeff.setZero();
    }
    m.temperature.enabled = false;
    m.name = QStringLiteral("known");
    m.accel.bias = {-0.048, -0.043, 0.046};
    Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
    cross(0, 1) = 1.0e-3;
    cross(1, 2) = -2.0e-3;
    cross(2, 0) = 1.5e-3;
    m.accel.sensitivity = sim::TriadModel::sensitivityFrom({-2e-4, -7e-4, 5e-4}, cross);
    m.gyro.bias = {1e-3, -2e-3, 5e-4};
    return m;
}

inline Eigen::Vector3d vec(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

/// Empty when the bias, scale factor and two cross-couplings of `r` equal the truth within 5σ of a
/// position mean of `samplesPerPose` samples plus what a placement tilt of `tiltDeg` can shift;
/// otherwise what differs.
inline QString differenceFromTruth(const store::Result &r, const sim::ImuModel &truth, double samplesPerPose,
                                   double tiltDeg)
{
    const double sigma = truth.accel.noise.whiteNoise * std::sqrt(truth.sampleRate); // per sample
    const double sigmaMean = sigma / std::sqrt(samplesPerPose);
    const double tiltBound = 9.81 * (1 - std::cos(tiltDeg * units::kDegree));
    const double bound = 5 * sigmaMean / std::sqrt(2.0) + tiltBound;
    const Eigen::Vector3d bias = vec(r.coefficients.value(QStringLiteral("bias")));
    const Eigen::Vector3d S = vec(r.coefficients.value(QStringLiteral("scale_factor")));
    for (int a = 0; a < 3; ++a) {
        if (!(std::abs(bias[a] - truth.accel.bias[a]) < bound))
            return QStringLiteral("bias %1: %2 vs %3 m/s²").arg(a).arg(bias[a]).arg(truth.accel.bias[a]);
        if (!(std::abs(S[a] - truth.accel.scaleFactors()[a]) < bound / 9.8))
            return QStringLiteral("S %1: %2 vs %3").arg(a).arg(S[a]).arg(truth.accel.scaleFactors()[a]);
    }
    // Cross-coupling: the placement tilt enters to first order.
    const QJsonArray M = r.coefficients.value(QStringLiteral("M")).toArray();
    const double crossBound = tiltDeg * units::kDegree + 5 * sigmaMean / 9.8;
    if (!(std::abs(vec(M[0])[1] - truth.accel.sensitivity(0, 1)) < crossBound))
        return QStringLiteral("M01: %1 vs %2").arg(vec(M[0])[1]).arg(truth.accel.sensitivity(0, 1));
    if (!(std::abs(vec(M[1])[2] - truth.accel.sensitivity(1, 2)) < crossBound))
        return QStringLiteral("M12: %1 vs %2").arg(vec(M[1])[2]).arg(truth.accel.sensitivity(1, 2));
    if (r.coefficients.value(QStringLiteral("read_back")).toObject().size() != 6)
        return QStringLiteral("the read-back has not six positions");
    return {};
}

} // namespace imulab::test
