#pragma once

#include "model/SampleBlock.h"
#include "sim/ChannelNoise.h"
#include "sim/ImuModel.h"
#include "sim/Pose.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace imulab::sim {

/// Where the virtual unit is: local gravity and latitude (for the Earth rate).
struct Environment
{
    double gravity = 9.80665; ///< m/s², local |g|
    double latitude = 0;      ///< rad, geodetic
    static Environment torino(); ///< the paper's laboratory: 45.06° N, 240 m, normal gravity
};

/// A sinusoidal linear acceleration of the fixture along a sensor axis (a shaker, a signal test):
/// amplitude·sin(phaseAt(t)). With a sweep rate it is a linear sweep from `frequency` to `sweepToHz`
/// starting at `sweepStartS` (and back again with `sweepBack`, as the paper's 5 → 10 → 5 Hz run),
/// then it stays at the frequency it ended on.
struct SineMotion
{
    int axis = 0;          ///< 0 = x, 1 = y, 2 = z (sensor frame)
    double amplitude = 0;  ///< m/s², peak
    double frequency = 0;  ///< Hz
    double phase = 0;      ///< rad
    double sweepRateHzPerS = 0;
    double sweepToHz = 0;
    bool sweepBack = false;
    double sweepStartS = 0;

    [[nodiscard]] double frequencyAt(double t) const;
    [[nodiscard]] double phaseAt(double t) const; ///< rad, the argument of the sine
};

/// The virtual 6-axis MEMS IMU on a fixture. Deterministic for a given model, environment and seed.
/// True specific force = gravity in sensor axes + commanded motion; true rate = commanded rate +
/// Earth rate. Outputs follow the paper's eqs. (1)–(2) plus the stochastic terms of IEEE 952.
class VirtualImu
{
public:
    VirtualImu(const ImuModel &model, const Environment &env, std::uint64_t seed);

    [[nodiscard]] const ImuModel &model() const { return m_model; }
    [[nodiscard]] const Environment &environment() const { return m_env; }
    [[nodiscard]] double sampleRate() const { return m_model.sampleRate; }
    [[nodiscard]] std::uint64_t samplesGenerated() const { return m_index; } ///< including dropped ones
    [[nodiscard]] std::uint64_t samplesDropped() const { return m_dropped; }
    [[nodiscard]] double time() const; ///< s, time of the next sample

    /// Puts the fixture in `pose` at once.
    void setPose(const Pose &pose);
    /// Turns the fixture to `pose` at constant body rate over `duration` seconds (0 = at once).
    void moveTo(const Pose &pose, double duration);
    [[nodiscard]] bool isMoving() const { return m_moveRemaining > 0; }
    /// A continuous rotation of the fixture, rad/s in sensor axes (a rate table); zero stops it.
    void setRotationRate(const Eigen::Vector3d &bodyRate);
    void setVibration(std::vector<SineMotion> motion) { m_vibration = std::move(motion); }

    /// Simulates `periods` sample periods and appends the samples that reach the host
    /// (dropped ones are skipped; their counter values are missing from the block).
    void generate(std::size_t periods, SampleBlock &out);
    [[nodiscard]] SampleBlock generate(std::size_t periods);

    /// The true specific force and angular rate at the current time (sensor frame, SI).
    [[nodiscard]] Eigen::Vector3d trueSpecificForce() const;
    /// What the accelerometers' front end passes of it: gravity, and the vibration through the
    /// model's motion response (ImuModel::MotionResponse).
    [[nodiscard]] Eigen::Vector3d sensedSpecificForce() const;
    /// The response's gain and phase lag (rad) at `frequencyHz`.
    [[nodiscard]] std::pair<double, double> motionResponse(double frequencyHz) const;
    [[nodiscard]] Eigen::Vector3d trueAngularRate() const;
    [[nodiscard]] Eigen::Quaterniond orientation() const { return m_q; }
    /// Unit temperature at time t (before sensor noise), °C.
    [[nodiscard]] double trueTemperature(double t) const;

private:
    static double quantize(double x, double lsb, double range);
    void advanceAttitude();

    ImuModel m_model;
    Environment m_env;
    Eigen::Vector3d m_earthRateEnu;
    Eigen::Quaterniond m_q = Eigen::Quaterniond::Identity(); // sensor → ENU
    Eigen::Vector3d m_rate = Eigen::Vector3d::Zero();         // commanded body rate
    Eigen::Vector3d m_moveRate = Eigen::Vector3d::Zero();
    std::uint64_t m_moveRemaining = 0;                        // sample periods left in a move
    Eigen::Quaterniond m_moveTarget = Eigen::Quaterniond::Identity();
    std::vector<SineMotion> m_vibration;
    std::vector<ChannelNoise> m_accNoise, m_gyroNoise;
    Rng m_dropRng, m_tempRng;
    std::uint64_t m_index = 0;
    std::uint64_t m_dropped = 0;
};

} // namespace imulab::sim
