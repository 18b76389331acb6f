#include "io/SimulatedSource.h"

#include "platform/VectorState.h"

#include <cmath>

namespace imulab::io {

SimulatedSource::SimulatedSource(const sim::ImuModel &model, const sim::Environment &env, std::uint64_t seed, QObject *parent)
    : ImuSource(parent), m_imu(model, env, seed), m_timer(this) // a child: moves with the source to its thread
{
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SimulatedSource::tick);
}

void SimulatedSource::start()
{
    if (state() == State::Running)
        return;
    m_clock.start();
    setState(State::Running);
    m_timer.start(m_speed > 0 ? m_batchMs : 0);
}

void SimulatedSource::stop()
{
    if (state() != State::Running)
        return;
    m_timer.stop();
    publishCounters();
    setState(State::Stopped);
}

void SimulatedSource::setPose(const sim::Pose &pose) { m_imu.setPose(pose); }
void SimulatedSource::moveTo(const sim::Pose &pose, double duration) { m_imu.moveTo(pose, duration); }
void SimulatedSource::setRotationRate(const Eigen::Vector3d &bodyRate) { m_imu.setRotationRate(bodyRate); }
void SimulatedSource::setVibration(const std::vector<sim::SineMotion> &motion) { m_imu.setVibration(motion); }

void SimulatedSource::tick()
{
    platform::clearUpperVectorState();
    const double rate = m_imu.sampleRate();
    const auto generated = m_imu.samplesGenerated();
    // How many periods are due: by the host clock when paced, one batch per tick when not.
    std::uint64_t due;
    if (m_speed > 0) {
        const double simNow = double(m_clock.nsecsElapsed()) * 1e-9 * m_speed;
        due = std::uint64_t(std::floor(simNow * rate));
    } else {
        due = generated + std::uint64_t(std::ceil(rate * m_batchMs * 1e-3));
    }
    if (m_duration > 0)
        due = std::min<std::uint64_t>(due, std::uint64_t(std::llround(m_duration * rate)));
    // A long stall (a suspended laptop) is caught up in batches, not in one giant block.
    const auto maxBatch = std::uint64_t(std::ceil(rate * 0.05)) * 20;
    while (due > m_imu.samplesGenerated()) {
        const auto n = std::min<std::uint64_t>(due - m_imu.samplesGenerated(), maxBatch);
        SampleBlock b = m_imu.generate(std::size_t(n));
        if (!b.empty())
            Q_EMIT samplesReady(b);
    }
    const double t = m_imu.time();
    if (m_lastPublish < 0 || t - m_lastPublish >= 1.0) {
        m_lastPublish = t;
        publishCounters();
    }
    if (m_duration > 0 && m_imu.samplesGenerated() >= std::uint64_t(std::llround(m_duration * rate))) {
        m_timer.stop();
        publishCounters();
        setState(State::Finished);
    }
}

void SimulatedSource::publishCounters()
{
    AcquisitionCounters c;
    c.samples = m_imu.samplesGenerated() - m_imu.samplesDropped();
    c.frames = c.samples;
    c.missingSamples = m_imu.samplesDropped();
    c.rateHz = m_imu.sampleRate();
    c.rateSettled = true; // the generator's own rate
    Q_EMIT countersChanged(c);
}

} // namespace imulab::io
