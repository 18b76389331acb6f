#include "sim/ImuModel.h"

#include "units/Units.h"

namespace imulab::sim {

Eigen::Matrix3d TriadModel::sensitivityFrom(const Eigen::Vector3d &scale, const Eigen::Matrix3d &crossCoupling)
{
    Eigen::Matrix3d m = crossCoupling;
    m.diagonal() = Eigen::Vector3d::Ones() + scale;
    return m;
}

namespace {
void damageTriad(TriadModel &t, const Eigen::Vector3d &biasShift, const Eigen::Vector3d &scaleChange,
                 const Eigen::Matrix3d &crossChange, double bFactor, double kFactor)
{
    t.bias += biasShift;
    Eigen::Matrix3d cross = crossChange;
    cross.diagonal() = scaleChange;
    t.sensitivity += cross;
    t.noise.biasInstability *= bFactor;
    t.noise.rateRandomWalk *= kFactor;
}
} // namespace

ImuModel DamageModel::apply(const ImuModel &before) const
{
    ImuModel after = before;
    damageTriad(after.accel, accelBiasShift, accelScaleChange, accelCrossChange, biasInstabilityFactor,
                randomWalkFactor);
    damageTriad(after.gyro, gyroBiasShift, gyroScaleChange, gyroCrossChange, biasInstabilityFactor,
                randomWalkFactor);
    after.motion.secondHarmonic += motionHarmonic;
    after.motion.modulationDepth += motionModulation;
    return after;
}

DamageModel DamageModel::scaled(double fraction) const
{
    DamageModel d;
    d.accelBiasShift = accelBiasShift * fraction;
    d.gyroBiasShift = gyroBiasShift * fraction;
    d.accelScaleChange = accelScaleChange * fraction;
    d.gyroScaleChange = gyroScaleChange * fraction;
    d.accelCrossChange = accelCrossChange * fraction;
    d.gyroCrossChange = gyroCrossChange * fraction;
    d.biasInstabilityFactor = 1.0 + (biasInstabilityFactor - 1.0) * fraction;
    d.randomWalkFactor = 1.0 + (randomWalkFactor - 1.0) * fraction;
    d.motionHarmonic = motionHarmonic * fraction;
    d.motionModulation = motionModulation * fraction;
    return d;
}

DamageModel DamageModel::paperVibration()
{
    using namespace units;
    DamageModel d;
    d.accelBiasShift = Eigen::Vector3d(-1.9, -3.9, 2.1) * kMilliG;
    d.accelScaleChange = Eigen::Vector3d(-0.12, 0.08, -0.09) * 1e-2;
    // The frame deformation the paper found changes axis orthogonality: a few tenths of a milliradian.
    d.accelCrossChange << 0, 4e-4, -3e-4, 2e-4, 0, 5e-4, -4e-4, 3e-4, 0;
    d.gyroBiasShift = Eigen::Vector3d(0.05, -0.08, 0.03) * kDegreePerSecond;
    d.gyroScaleChange = Eigen::Vector3d(0.10, -0.05, 0.08) * 1e-2;
    d.gyroCrossChange = d.accelCrossChange;
    // §6: the region of the curve below √2·σmin widens by 125 % (420 → 945 s). A flicker floor 3.5×
    // higher with 10 % more random walk does that to the paper preset (416 → ~925 s).
    d.biasInstabilityFactor = 3.5;
    d.randomWalkFactor = 1.1;
    // The paper judged the after-vibration waveforms by eye as less regular (Figs. 9–12): 2 % second
    // harmonic and a 3 % slow amplitude modulation make that measurable.
    d.motionHarmonic = 0.02;
    d.motionModulation = 0.03;
    return d;
}

} // namespace imulab::sim
