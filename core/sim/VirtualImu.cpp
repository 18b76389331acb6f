#include "sim/VirtualImu.h"

#include "platform/VectorState.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <algorithm>
#include <cmath>

namespace imulab::sim {

Environment Environment::torino()
{
    Environment e;
    e.latitude = units::kTorinoLatitudeDeg * units::kDegree;
    e.gravity = units::normalGravity(e.latitude, units::kTorinoHeightM);
    return e;
}

VirtualImu::VirtualImu(const ImuModel &model, const Environment &env, std::uint64_t seed)
    : m_model(model),
      m_env(env),
      m_earthRateEnu(0, units::kEarthRate * std::cos(env.latitude), units::kEarthRate * std::sin(env.latitude)),
      m_dropRng(streamSeed(seed, 1000)),
      m_tempRng(streamSeed(seed, 1001))
{
    for (std::uint64_t axis = 0; axis < 3; ++axis) {
        m_accNoise.emplace_back(model.accel.noise, model.sampleRate, seed, axis);
        m_gyroNoise.emplace_back(model.gyro.noise, model.sampleRate, seed, 3 + axis);
    }
}

double VirtualImu::time() const { return static_cast<double>(m_index) / m_model.sampleRate; }

void VirtualImu::setPose(const Pose &pose)
{
    m_q = pose.orientation();
    m_moveRemaining = 0;
}

void VirtualImu::moveTo(const Pose &pose, double duration)
{
    const Eigen::Quaterniond target = pose.orientation();
    const auto periods = static_cast<std::uint64_t>(std::llround(duration * m_model.sampleRate));
    if (periods == 0) {
        setPose(pose);
        return;
    }
    // Body-frame increment q⁻¹·target as a rotation vector, spread evenly over the move.
    Eigen::Quaterniond delta = m_q.conjugate() * target;
    if (delta.w() < 0)
        delta.coeffs() = -delta.coeffs(); // shortest way round
    const Eigen::AngleAxisd aa(delta);
    m_moveRate = aa.axis() * aa.angle() / (static_cast<double>(periods) / m_model.sampleRate);
    m_moveRemaining = periods;
    m_moveTarget = target;
}

void VirtualImu::setRotationRate(const Eigen::Vector3d &bodyRate) { m_rate = bodyRate; }

Eigen::Vector3d VirtualImu::trueAngularRate() const
{
    Eigen::Vector3d w = m_rate + m_q.conjugate() * m_earthRateEnu;
    if (m_moveRemaining > 0)
        w += m_moveRate;
    return w;
}

Eigen::Vector3d VirtualImu::trueSpecificForce() const
{
    // A body at rest on the fixture feels the support's reaction: +g along Up.
    Eigen::Vector3d f = m_q.conjugate() * Eigen::Vector3d(0, 0, m_env.gravity);
    const double t = time();
    for (const auto &s : m_vibration)
        f[s.axis] += s.amplitude * std::sin(s.phaseAt(t));
    return f;
}

double SineMotion::frequencyAt(double t) const
{
    const double tau = t - sweepStartS;
    if (sweepRateHzPerS <= 0 || tau <= 0)
        return frequency;
    const double half = std::abs(sweepToHz - frequency) / sweepRateHzPerS, sign = sweepToHz >= frequency ? 1.0 : -1.0;
    if (tau <= half)
        return frequency + sign * sweepRateHzPerS * tau;
    if (!sweepBack)
        return sweepToHz;
    return tau <= 2 * half ? sweepToHz - sign * sweepRateHzPerS * (tau - half) : frequency;
}

double SineMotion::phaseAt(double t) const
{
    // 2π ∫ f dt, piece by piece: the sweep up, the sweep back, then the frequency it ends on.
    const double tau = t - sweepStartS;
    const double twoPi = 2.0 * units::kPi;
    if (sweepRateHzPerS <= 0 || tau <= 0)
        return twoPi * frequency * t + phase;
    const double k = (sweepToHz >= frequency ? 1.0 : -1.0) * sweepRateHzPerS;
    const double half = std::abs(sweepToHz - frequency) / sweepRateHzPerS;
    const double before = twoPi * frequency * sweepStartS + phase;
    if (tau <= half)
        return before + twoPi * (frequency * tau + 0.5 * k * tau * tau);
    const double up = twoPi * (frequency * half + 0.5 * k * half * half);
    const double rest = tau - half;
    if (!sweepBack)
        return before + up + twoPi * sweepToHz * rest;
    if (rest <= half)
        return before + up + twoPi * (sweepToHz * rest - 0.5 * k * rest * rest);
    const double down = twoPi * (sweepToHz * half - 0.5 * k * half * half);
    return before + up + down + twoPi * frequency * (rest - half);
}

std::pair<double, double> VirtualImu::motionResponse(double frequencyHz) const
{
    const double fc = m_model.motion.bandwidthHz;
    if (!(fc > 0))
        return {1.0, 0.0};
    const double r = frequencyHz / fc;
    return {1.0 / std::sqrt(1.0 + r * r * r * r), std::atan2(std::sqrt(2.0) * r, 1.0 - r * r)};
}

Eigen::Vector3d VirtualImu::sensedSpecificForce() const
{
    Eigen::Vector3d f = m_q.conjugate() * Eigen::Vector3d(0, 0, m_env.gravity);
    const double t = time();
    const auto &m = m_model.motion;
    for (const auto &s : m_vibration) {
        // A sweep is slow against the band's settling: the response at the instantaneous frequency.
        const auto [gain, lag] = motionResponse(s.frequencyAt(t));
        const double ph = s.phaseAt(t) - lag;
        const double envelope = 1.0 + m.modulationDepth * std::sin(2.0 * units::kPi * m.modulationHz * t);
        // The harmonic arises in the sensing element, after the front end: a fraction of what it passes.
        f[s.axis] += s.amplitude * envelope * gain * (std::sin(ph) + m.secondHarmonic * std::sin(2 * ph));
    }
    return f;
}

double VirtualImu::trueTemperature(double t) const
{
    const auto &tm = m_model.temperature;
    return tm.ambient + tm.warmup * -std::expm1(-t / tm.warmupTau);
}

double VirtualImu::quantize(double x, double lsb, double range)
{
    if (lsb > 0)
        x = std::nearbyint(x / lsb) * lsb;
    if (range > 0)
        x = std::clamp(x, -range, range);
    return x;
}

void VirtualImu::advanceAttitude()
{
    const double dt = 1.0 / m_model.sampleRate;
    Eigen::Vector3d w = m_rate;
    if (m_moveRemaining > 0)
        w += m_moveRate;
    const double angle = w.norm() * dt;
    if (angle > 0)
        m_q = (m_q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / w.norm()))).normalized();
    if (m_moveRemaining > 0 && --m_moveRemaining == 0)
        m_q = m_moveTarget; // land exactly, without accumulated rounding
}

void VirtualImu::generate(std::size_t periods, SampleBlock &out)
{
    platform::clearUpperVectorState();
    const auto &acc = m_model.accel;
    const auto &gyr = m_model.gyro;
    const auto &tm = m_model.temperature;
    const bool withTemp = tm.enabled;
    out.reserve(out.size() + periods, withTemp);

    for (std::size_t i = 0; i < periods; ++i) {
        const double t = time();
        const Eigen::Vector3d f = sensedSpecificForce();
        const Eigen::Vector3d w = trueAngularRate();

        // Without a modelled temperature the unit sits at the reference temperature.
        const double temp = withTemp ? trueTemperature(t) : tm.reference;
        const double dT = temp - tm.reference;

        Eigen::Vector3d a = acc.sensitivity * f + acc.bias;
        Eigen::Vector3d g = gyr.sensitivity * w + gyr.bias + m_model.gyroGSensitivity * f;
        if (dT != 0) {
            a += (acc.scaleTempCoeff.array() * (acc.sensitivity * f).array()).matrix() * dT + acc.biasTempCoeff * dT;
            g += (gyr.scaleTempCoeff.array() * (gyr.sensitivity * w).array()).matrix() * dT + gyr.biasTempCoeff * dT;
        }
        for (int k = 0; k < 3; ++k) {
            a[k] += m_accNoise[k].next();
            g[k] += m_gyroNoise[k].next();
        }
        const double tempNoise = withTemp ? tm.noise * m_tempRng.gaussian() : 0.0;
        const bool dropped = m_model.dropProbability > 0 && m_dropRng.uniform() < m_model.dropProbability;

        if (dropped) {
            ++m_dropped;
        } else {
            out.t.push_back(t);
            out.counter.push_back(m_index);
            for (int k = 0; k < 3; ++k) {
                out.acc[k].push_back(quantize(a[k], acc.resolution, acc.range));
                out.gyro[k].push_back(quantize(g[k], gyr.resolution, gyr.range));
            }
            if (withTemp)
                out.temp.push_back(quantize(temp + tempNoise, tm.resolution, 0));
        }
        ++m_index;
        advanceAttitude();
    }
}

SampleBlock VirtualImu::generate(std::size_t periods)
{
    SampleBlock b;
    generate(periods, b);
    return b;
}

} // namespace imulab::sim
