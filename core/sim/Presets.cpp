#include "sim/Presets.h"

#include "units/Units.h"

namespace imulab::sim {
using namespace units;

namespace {

Eigen::Matrix3d cross(double xy, double xz, double yx, double yz, double zx, double zy)
{
    Eigen::Matrix3d t;
    t << 0, xy, xz, yx, 0, yz, zx, zy, 0;
    return t;
}

// Figures from the paper's Table 5 (±2 g, resolution 1/9 mg, noise 1/12 mg at 100 Hz; ±150 °/s,
// resolution and noise 0.07 °/s) and Table 6 "before" (biases and scale factors). The accelerometers'
// bias instability (1 µg) and random walk are chosen so the Allan curve's √2·σmin region is 416 s wide
// (the paper's §6: 420 s before vibration); DamageModel::paperVibration() widens it to ~925 s (945 s).
ImuModel paperUnit()
{
    ImuModel m;
    m.name = QStringLiteral("paper");
    m.description = QStringLiteral("Resembles the AXIS-AIS402 of De Pasquale & Soma (2010): "
                                   "+/-2 g, 1/12 mg noise, +/-150 deg/s, 100 Hz");
    m.sampleRate = 100.0;
    // The unit's 5 Hz bandwidth at 100 Hz: the 6 and 8 Hz signal-test runs read attenuated.
    m.motion.bandwidthHz = 5.0;

    auto &a = m.accel;
    a.range = 2.0 * kG;
    a.resolution = kMilliG / 9.0;
    a.bias = Eigen::Vector3d(-4.9, -4.4, -4.7) * kMilliG;
    a.sensitivity = TriadModel::sensitivityFrom(Eigen::Vector3d(-0.02, -0.07, -0.05) * 1e-2,
                                                cross(6e-4, -4e-4, 3e-4, 8e-4, -5e-4, 2e-4));
    a.noise.whiteNoise = (kMilliG / 12.0) / std::sqrt(m.sampleRate); // 1/12 mg rms at 100 Hz
    a.noise.biasInstability = 1.0 * kMicroG;
    a.noise.rateRandomWalk = 1.5e-6;  // m/s²/√s
    a.noise.flickerTauMin = 0.2;      // a flicker floor across the whole useful τ range
    a.noise.flickerTauMax = 2e4;

    auto &g = m.gyro;
    g.range = 150.0 * kDegreePerSecond;
    g.resolution = 0.07 * kDegreePerSecond;
    g.bias = Eigen::Vector3d(0.21, -0.34, 0.12) * kDegreePerSecond;
    g.sensitivity = TriadModel::sensitivityFrom(Eigen::Vector3d(0.15, -0.10, 0.20) * 1e-2,
                                                cross(1.0e-3, -0.6e-3, 0.8e-3, 1.2e-3, -0.9e-3, 0.5e-3));
    g.noise.whiteNoise = (0.07 * kDegreePerSecond) / std::sqrt(m.sampleRate); // 0.07 °/s rms at 100 Hz
    g.noise.biasInstability = 25.0 * kDegreePerHour;
    g.noise.rateRandomWalk = 5.0 * kDegreePerHour / 60.0; // 5 °/h/√h
    g.noise.flickerTauMin = 0.2;
    g.noise.flickerTauMax = 2e4;
    m.gyroGSensitivity = Eigen::Matrix3d::Identity() * (0.01 * kDegreePerSecond / kG); // 0.01 °/s/g
    return m;
}

// A typical 2020s 16-bit consumer IMU set to ±4 g and ±500 °/s at 200 Hz. Datasheet-like figures:
// accelerometer noise density 70 µg/√Hz, zero-g offset tens of mg, offset tempco 0.15 mg/°C;
// gyroscope noise density 0.0028 °/s/√Hz, zero-rate offset tenths of °/s, tempco 0.005 °/s/°C,
// linear-acceleration sensitivity 0.1 °/s/g, cross-axis sensitivity around 1 %.
ImuModel consumerUnit()
{
    ImuModel m;
    m.name = QStringLiteral("consumer");
    m.description = QStringLiteral("Modern 16-bit consumer MEMS IMU: +/-4 g, 70 ug/sqrt(Hz), "
                                   "+/-500 deg/s, 0.0028 deg/s/sqrt(Hz), 200 Hz, temperature");
    m.sampleRate = 200.0;

    auto &a = m.accel;
    a.range = 4.0 * kG;
    a.resolution = 8.0 * kG / 65536.0;
    a.bias = Eigen::Vector3d(12.0, -18.0, 25.0) * kMilliG;
    a.sensitivity = TriadModel::sensitivityFrom(Eigen::Vector3d(0.4, -0.3, 0.5) * 1e-2,
                                                cross(4e-3, -6e-3, 5e-3, 3e-3, -7e-3, 6e-3));
    a.noise.whiteNoise = 70.0 * kMicroG;
    a.noise.biasInstability = 40.0 * kMicroG;
    a.noise.rateRandomWalk = 1.5e-5;
    a.noise.flickerTauMin = 1.0;
    a.noise.flickerTauMax = 300.0;
    a.biasTempCoeff = Eigen::Vector3d(0.15, -0.12, 0.20) * kMilliG;
    a.scaleTempCoeff = Eigen::Vector3d::Constant(1e-4);

    auto &g = m.gyro;
    g.range = 500.0 * kDegreePerSecond;
    g.resolution = 1000.0 * kDegreePerSecond / 65536.0;
    g.bias = Eigen::Vector3d(0.30, -0.25, 0.40) * kDegreePerSecond;
    g.sensitivity = TriadModel::sensitivityFrom(Eigen::Vector3d(0.5, -0.4, 0.3) * 1e-2,
                                                cross(8e-3, -5e-3, 6e-3, 9e-3, -4e-3, 7e-3));
    g.noise.whiteNoise = 0.0028 * kDegreePerSecond;
    g.noise.biasInstability = 5.0 * kDegreePerHour;
    g.noise.rateRandomWalk = 20.0 * kDegreePerHour / 60.0; // 20 °/h/√h
    g.noise.flickerTauMin = 1.0;
    g.noise.flickerTauMax = 300.0;
    g.biasTempCoeff = Eigen::Vector3d(0.005, -0.004, 0.006) * kDegreePerSecond;
    g.scaleTempCoeff = Eigen::Vector3d::Constant(2e-4);
    m.gyroGSensitivity = Eigen::Matrix3d::Identity() * (0.1 * kDegreePerSecond / kG);

    m.temperature.enabled = true;
    return m;
}

} // namespace

QStringList presetNames() { return {QStringLiteral("paper"), QStringLiteral("consumer")}; }

QString defaultPresetName() { return QStringLiteral("paper"); }

std::optional<ImuModel> preset(const QString &name)
{
    if (name == QLatin1String("paper"))
        return paperUnit();
    if (name == QLatin1String("consumer"))
        return consumerUnit();
    return std::nullopt;
}

} // namespace imulab::sim
