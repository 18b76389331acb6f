#pragma once

#include <Eigen/Core>
#include <QString>

namespace imulab::sim {

/// Stochastic error coefficients of one sensor triad, in the signal's own unit system
/// ("u" = m/s² for accelerometers, rad/s for gyroscopes), as IEEE Std 952 / 1293 define them.
struct NoiseParams
{
    double quantization = 0;    ///< Q, u·s   (Allan variance 3Q²/τ²)
    double whiteNoise = 0;      ///< N, u/√Hz (velocity / angle random walk; AVAR N²/τ)
    double biasInstability = 0; ///< B, u     (flicker floor; AVAR (2 ln2/π)·B²)
    double rateRandomWalk = 0;  ///< K, u/√s  (AVAR K²τ/3)
    double rateRamp = 0;        ///< R, u/s   (AVAR R²τ²/2)
    /// The flicker floor is built from Gauss–Markov processes whose correlation times span this range:
    /// the Allan deviation is flat at 0.664·B (within ±15 %) between about 5·tauMin and tauMax/2.
    double flickerTauMin = 1.0;    ///< s
    double flickerTauMax = 1000.0; ///< s
};

/// The systematic and stochastic errors of one triad, after the paper's eq. (1)/(2):
/// output = M·truth + b + noise, with M = I + S (scale factors, diagonal) + T (cross-coupling).
struct TriadModel
{
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();            ///< u
    Eigen::Matrix3d sensitivity = Eigen::Matrix3d::Identity(); ///< M, dimensionless
    NoiseParams noise;
    Eigen::Vector3d biasTempCoeff = Eigen::Vector3d::Zero();  ///< u/°C, about TemperatureModel::reference
    Eigen::Vector3d scaleTempCoeff = Eigen::Vector3d::Zero(); ///< 1/°C
    double range = 0;      ///< full scale ±range, u; 0 = no clipping
    double resolution = 0; ///< output step (LSB), u; 0 = no quantisation

    /// Builds M from per-axis scale-factor errors S (fractions) and cross-coupling T (off-diagonal
    /// fractions ≈ radians; the diagonal of `crossCoupling` is ignored).
    static Eigen::Matrix3d sensitivityFrom(const Eigen::Vector3d &scale, const Eigen::Matrix3d &crossCoupling);
    [[nodiscard]] Eigen::Vector3d scaleFactors() const { return sensitivity.diagonal().array() - 1.0; }
};

/// Temperature of the unit: warm-up towards a plateau (the paper powers the unit ~1 h first) plus sensor noise.
struct TemperatureModel
{
    bool enabled = false;
    double ambient = 23.0;     ///< °C at power-on
    double warmup = 6.0;       ///< °C of self-heating at the plateau
    double warmupTau = 900.0;  ///< s, time constant of the self-heating
    double noise = 0.02;       ///< °C rms per sample
    double resolution = 1.0 / 256.0; ///< °C per LSB
    double reference = 25.0;   ///< °C at which bias and sensitivity hold exactly
};

/// A complete virtual 6-axis IMU.
struct ImuModel
{
    QString name;
    QString description;
    double sampleRate = 100.0; ///< Hz
    TriadModel accel;          ///< u = m/s²
    TriadModel gyro;           ///< u = rad/s
    Eigen::Matrix3d gyroGSensitivity = Eigen::Matrix3d::Zero(); ///< (rad/s) per (m/s²)
    TemperatureModel temperature;
    double dropProbability = 0; ///< chance that a sample is lost on the link (its counter still advances)
    /// How the accelerometers follow a vibration of the fixture (a signal test): a second-order
    /// Butterworth low-pass at `bandwidthHz` (0: flat), and, as a damaged unit reads a sine less
    /// regularly, a second harmonic (fraction of the fundamental) and an amplitude modulation
    /// (depth, at `modulationHz`).
    struct MotionResponse
    {
        double bandwidthHz = 0;
        double secondHarmonic = 0;
        double modulationDepth = 0;
        double modulationHz = 0.2;
    } motion;
};

/// What a vibration campaign does to a unit (paper §6): bias shifts, scale and cross-coupling changes,
/// more bias instability and random walk. Applying it gives the "after" unit of a before/after test.
struct DamageModel
{
    Eigen::Vector3d accelBiasShift = Eigen::Vector3d::Zero(); ///< m/s²
    Eigen::Vector3d gyroBiasShift = Eigen::Vector3d::Zero();  ///< rad/s
    Eigen::Vector3d accelScaleChange = Eigen::Vector3d::Zero(); ///< added to S, fraction
    Eigen::Vector3d gyroScaleChange = Eigen::Vector3d::Zero();
    Eigen::Matrix3d accelCrossChange = Eigen::Matrix3d::Zero(); ///< added to T, off-diagonal
    Eigen::Matrix3d gyroCrossChange = Eigen::Matrix3d::Zero();
    double biasInstabilityFactor = 1.0; ///< multiplies B
    double randomWalkFactor = 1.0;      ///< multiplies K
    double motionHarmonic = 0;          ///< added to the second harmonic of a sensed vibration
    double motionModulation = 0;        ///< added to its amplitude-modulation depth

    [[nodiscard]] ImuModel apply(const ImuModel &before) const;
    /// The changes the paper measured on its unit (Table 6, accelerometers): bias −4.9→−6.8, −4.4→−8.3,
    /// −4.7→−2.6 mg; S −0.02→−0.14, −0.07→+0.01, −0.05→−0.14 %; a wider bias-instability region.
    static DamageModel paperVibration();
    /// The damage of a fraction (0…1) of the exposure: shifts scaled, factors interpolated from 1. A
    /// campaign whose vibration credited half its endurance time damages its virtual unit half as much.
    [[nodiscard]] DamageModel scaled(double fraction) const;
};

} // namespace imulab::sim
