#include "analysis/calibration/SixPositionProcedure.h"

#include "analysis/calibration/Log.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace imulab::calibration {

namespace {
constexpr double kRadToDeg = 57.29577951308232;

StillnessConfig stillnessFor(const ProcedureConfig &c)
{
    StillnessConfig s;
    s.statistic = StillnessConfig::Statistic::MaxStd;
    s.window = std::max<std::size_t>(11, std::size_t(std::lround(c.windowSeconds * c.sampleRate)));
    s.threshold = c.stillThreshold > 0 ? c.stillThreshold : 1e-6;
    s.hysteresis = std::max(1.0, c.stillHysteresis);
    s.minDwell = std::size_t(std::lround(c.settleSeconds * c.sampleRate));
    return s;
}
} // namespace

ProcedureConfig ProcedureConfig::forSensor(double accNoiseStd, double accResolution, double sampleRate, double gravity)
{
    ProcedureConfig c;
    c.sampleRate = sampleRate;
    c.gravity = gravity;
    const double sigma = std::sqrt(accNoiseStd * accNoiseStd + accResolution * accResolution / 12.0);
    c.stillThreshold = std::max(4.0 * sigma, 1e-5);
    const double w = std::max(11.0, c.windowSeconds * sampleRate);
    c.dwellTiltDeg = std::max(0.05, 20.0 * sigma / std::sqrt(w) / gravity * kRadToDeg);
    return c;
}

QString waitReasonText(WaitReason r)
{
    const char *ctx = "WaitReason";
    switch (r) {
    case WaitReason::None: return QCoreApplication::translate(ctx, "Acquiring");
    case WaitReason::Filling: return QCoreApplication::translate(ctx, "Waiting for data");
    case WaitReason::Moving: return QCoreApplication::translate(ctx, "Moving: hold the unit still");
    case WaitReason::Settling: return QCoreApplication::translate(ctx, "Still: settling before the dwell starts");
    case WaitReason::GravityOff: return QCoreApplication::translate(ctx, "|a| is not local g: check the unit, range, or motion");
    case WaitReason::NoFace: return QCoreApplication::translate(ctx, "No axis is vertical: turn a face up");
    case WaitReason::WrongSide: return QCoreApplication::translate(ctx, "Wrong side up for the fixed order");
    case WaitReason::AlreadyDone: return QCoreApplication::translate(ctx, "This position is already done: turn the next face up, or redo it");
    case WaitReason::Tilted: return QCoreApplication::translate(ctx, "Tilted: level the unit");
    case WaitReason::Ready: return QCoreApplication::translate(ctx, "Still and level: press Start");
    case WaitReason::Paused: return QCoreApplication::translate(ctx, "Stopped: press Go on to continue");
    case WaitReason::AllDone: return QCoreApplication::translate(ctx, "All six positions acquired");
    }
    return {};
}

QString poseStateName(PoseState s)
{
    const char *ctx = "PoseState";
    switch (s) {
    case PoseState::ToDo: return QCoreApplication::translate(ctx, "To do");
    case PoseState::HoldStill: return QCoreApplication::translate(ctx, "Hold still");
    case PoseState::Acquiring: return QCoreApplication::translate(ctx, "Acquiring");
    case PoseState::Done: return QCoreApplication::translate(ctx, "Done");
    case PoseState::NeedsRedo: return QCoreApplication::translate(ctx, "Needs redo");
    }
    return {};
}

void SixPositionProcedure::Accumulator::add(const Sample &s)
{
    ++n;
    const Eigen::Vector3d da = s.acc - accMean;
    accMean += da / double(n);
    accM2 += da.cwiseProduct(s.acc - accMean);
    const Eigen::Vector3d dg = s.gyro - gyroMean;
    gyroMean += dg / double(n);
    gyroM2 += dg.cwiseProduct(s.gyro - gyroMean);
    if (s.hasTemp) {
        tempSum += s.temp;
        ++tempN;
    }
    seconds += s.dt;
}

void SixPositionProcedure::Accumulator::merge(const Accumulator &o)
{
    if (o.n == 0)
        return;
    if (n == 0) {
        *this = o;
        return;
    }
    const double na = double(n), nb = double(o.n), nt = na + nb;
    const Eigen::Vector3d da = o.accMean - accMean, dg = o.gyroMean - gyroMean;
    accM2 += o.accM2 + da.cwiseProduct(da) * na * nb / nt;
    gyroM2 += o.gyroM2 + dg.cwiseProduct(dg) * na * nb / nt;
    accMean += da * nb / nt;
    gyroMean += dg * nb / nt;
    n += o.n;
    tempSum += o.tempSum;
    tempN += o.tempN;
    seconds += o.seconds;
}

SixPositionProcedure::SixPositionProcedure(const ProcedureConfig &config, QObject *parent)
    : QObject(parent), m_config(config), m_still(stillnessFor(config))
{
    m_status.remainingSeconds = m_config.effectiveDwell();
}

std::size_t SixPositionProcedure::windowSamples() const { return m_still.config().window; }

void SixPositionProcedure::setFixedOrder(bool on)
{
    m_config.fixedOrder = on;
    notifyIfChanged();
}

void SixPositionProcedure::push(const SampleBlock &block)
{
    const bool temp = block.hasTemperature();
    for (std::size_t i = 0; i < block.size(); ++i) {
        Sample s;
        s.t = block.t[i];
        s.acc = {block.acc[0][i], block.acc[1][i], block.acc[2][i]};
        s.gyro = {block.gyro[0][i], block.gyro[1][i], block.gyro[2][i]};
        if (!s.acc.allFinite() || !s.gyro.allFinite())
            continue;
        s.hasTemp = temp && std::isfinite(block.temp[i]);
        s.temp = s.hasTemp ? block.temp[i] : 0.0;
        // A sample stands for the time since the previous one, at most two nominal periods (a gap
        // does not count as dwell).
        const double period = 1.0 / m_config.sampleRate;
        s.dt = m_haveT ? std::clamp(s.t - m_lastT, 0.0, 2.0 * period) : period;
        m_lastT = s.t;
        m_haveT = true;
        step(s);
    }
    notifyIfChanged();
}

void SixPositionProcedure::recognise()
{
    const Eigen::Vector3d &m = m_status.mean;
    if (m.norm() <= 0) {
        m_status.faceUp.reset();
        return;
    }
    if (m_status.faceUp) {
        const Level l = levelOf(m, m_status.faceUp->up());
        if (l.signOk && l.tiltDeg <= m_config.recogniseDeg + m_config.recogniseHysteresisDeg)
            return;
    }
    Eigen::Index axis = 0;
    m.cwiseAbs().maxCoeff(&axis);
    const Orientation o{int(axis), m[axis] >= 0 ? 1 : -1};
    if (levelOf(m, o.up()).tiltDeg <= m_config.recogniseDeg)
        m_status.faceUp = o;
    else
        m_status.faceUp.reset();
}

std::optional<int> SixPositionProcedure::fixedTarget() const
{
    for (int i = 0; i < 6; ++i)
        if (!m_poses[std::size_t(i)])
            return i;
    return std::nullopt;
}

void SixPositionProcedure::step(const Sample &s)
{
    m_still.push(s.acc);
    m_status.time = s.t;
    m_status.mean = m_still.windowMean();
    m_status.norm = m_status.mean.norm();
    m_status.stillStatistic = m_still.statistic();
    m_status.still = m_still.state() == StillnessDetector::State::Still;

    switch (m_status.phase) {
    case Phase::Waiting:
    case Phase::Paused:
    case Phase::Complete:
        recognise();
        evaluateWaiting(s);
        break;
    case Phase::Acquiring: {
        if (!m_started) { // the dwell's first sample: where its stored segment begins
            m_dwellStart = s.t;
            m_started = true;
        }
        m_delay.push_back(s);
        const Orientation target = Orientation::fromIndex(*m_current);
        const Level l = levelOf(m_status.mean, target.up());
        m_status.tiltDeg = l.tiltDeg;
        m_status.signOk = l.signOk;
        const bool moving = m_still.state() == StillnessDetector::State::Moving;
        if (m_rearm != Rearm::No) {
            if (m_status.still) {
                if (m_rearm == Rearm::Include)
                    m_startMean = m_status.mean;
                const bool exclude = m_rearm == Rearm::Exclude;
                m_rearm = Rearm::No;
                if (exclude && !levelAgainstStart()) {
                    // Still again, but no longer where the dwell began: ask again.
                    m_status.phase = Phase::Disturbed;
                    m_disturbStart = m_delay.front().t;
                    for (const Sample &d : m_delay)
                        m_pending.add(d);
                    m_delay.clear();
                    Q_EMIT disturbanceDetected(*m_current, m_disturbStart);
                    break;
                }
                m_status.reason = WaitReason::None;
            } else {
                m_status.reason = WaitReason::Moving;
            }
            while (m_delay.size() > windowSamples()) {
                if (m_rearm == Rearm::Include)
                    m_clean.add(m_delay.front());
                else if (m_rearm == Rearm::Exclude && !m_spans.empty())
                    m_spans.back().tEnd = m_delay.front().t;
                m_delay.pop_front();
            }
        } else if (moving || !levelAgainstStart()) {
            qCInfo(lcCalibration) << "disturbance during" << target.name() << "at" << s.t << "s:"
                                  << (moving ? "motion" : "tilt");
            m_status.phase = Phase::Disturbed;
            m_status.reason = moving ? WaitReason::Moving : WaitReason::Tilted;
            m_disturbStart = m_delay.front().t;
            for (const Sample &d : m_delay)
                m_pending.add(d);
            m_delay.clear();
            Q_EMIT disturbanceDetected(*m_current, m_disturbStart);
        } else {
            while (m_delay.size() > windowSamples()) {
                m_clean.add(m_delay.front());
                m_delay.pop_front();
            }
            double held = 0; // the samples still in the window count once the dwell is complete
            for (const Sample &d : m_delay)
                held += d.dt;
            if (m_clean.seconds + held >= m_config.effectiveDwell() - 1e-9) {
                for (const Sample &d : m_delay)
                    m_clean.add(d);
                m_delay.clear();
                finishDwell();
                return;
            }
        }
        double held = 0;
        if (m_rearm == Rearm::No && m_status.phase == Phase::Acquiring)
            for (const Sample &d : m_delay)
                held += d.dt;
        m_status.acquiredSeconds = m_clean.seconds + held;
        m_status.remainingSeconds = std::max(0.0, m_config.effectiveDwell() - m_status.acquiredSeconds);
        break;
    }
    case Phase::Disturbed:
        m_pending.add(s);
        break;
    }
}

bool SixPositionProcedure::levelAgainstStart() const
{
    if (m_startMean.norm() <= 0)
        return true;
    return levelOf(m_status.mean, m_startMean.normalized()).tiltDeg <= m_config.dwellTiltDeg;
}

void SixPositionProcedure::evaluateWaiting(const Sample &s)
{
    Status &st = m_status;
    if (st.phase == Phase::Complete) {
        st.reason = WaitReason::AllDone;
        st.target.reset();
        return;
    }
    // What would be acquired, and how it sits.
    std::optional<Orientation> target;
    if (m_config.fixedOrder) {
        if (auto i = fixedTarget())
            target = Orientation::fromIndex(*i);
    } else {
        target = st.faceUp;
    }
    st.target = target;
    const std::optional<Orientation> shown = target ? target : st.faceUp;
    if (shown) {
        const Level l = levelOf(st.mean, shown->up());
        st.tiltDeg = l.tiltDeg;
        st.signOk = l.signOk;
    } else {
        Eigen::Index axis = 0;
        st.mean.cwiseAbs().maxCoeff(&axis);
        st.tiltDeg = levelOf(st.mean, Orientation{int(axis), 1}.up()).tiltDeg;
        st.signOk = true;
    }
    st.acquiredSeconds = 0;
    st.remainingSeconds = m_config.effectiveDwell();

    const auto state = m_still.state();
    if (st.phase == Phase::Paused)
        st.reason = WaitReason::Paused;
    else if (state == StillnessDetector::State::Filling)
        st.reason = WaitReason::Filling;
    else if (state == StillnessDetector::State::Moving)
        st.reason = WaitReason::Moving;
    else if (std::abs(st.norm - m_config.gravity) > m_config.gravityTolerance * m_config.gravity)
        st.reason = WaitReason::GravityOff;
    else if (!st.faceUp)
        st.reason = WaitReason::NoFace;
    else if (m_config.fixedOrder && !(*st.faceUp == *target))
        st.reason = WaitReason::WrongSide;
    else if (m_poses[std::size_t(target->index())])
        st.reason = WaitReason::AlreadyDone;
    else if (st.tiltDeg > m_config.maxTiltDeg)
        st.reason = WaitReason::Tilted;
    else if (state != StillnessDetector::State::Still)
        st.reason = WaitReason::Settling;
    else if (!m_config.autoStart)
        st.reason = WaitReason::Ready;
    else
        beginDwell(target->index(), s.t);
}

void SixPositionProcedure::beginDwell(int index, double t)
{
    qCInfo(lcCalibration) << "dwell on" << Orientation::fromIndex(index).name() << "from" << t << "s for"
                          << m_config.effectiveDwell() << "s";
    m_current = index;
    m_clean = {};
    m_pending = {};
    m_delay.clear();
    m_spans.clear();
    m_rearm = Rearm::No;
    m_startMean = m_status.mean;
    m_dwellStart = t;
    m_started = false;
    m_status.phase = Phase::Acquiring;
    m_status.reason = WaitReason::None;
    m_status.target = Orientation::fromIndex(index);
    m_status.acquiredSeconds = 0;
    m_status.remainingSeconds = m_config.effectiveDwell();
    Q_EMIT acquisitionStarted(index, t);
}

void SixPositionProcedure::finishDwell()
{
    const int i = *m_current;
    const Orientation o = Orientation::fromIndex(i);
    AcquiredPose p;
    PositionStats &ps = p.stats;
    ps.label = o.name();
    ps.up = o.up();
    ps.n = m_clean.n;
    ps.end = m_clean.n;
    ps.mean = m_clean.accMean;
    const double dof = m_clean.n > 1 ? double(m_clean.n - 1) : 1.0;
    ps.std = (m_clean.accM2 / dof).cwiseSqrt();
    ps.gyroMean = m_clean.gyroMean;
    ps.gyroStd = (m_clean.gyroM2 / dof).cwiseSqrt();
    if (m_clean.tempN > 0)
        ps.temperature = m_clean.tempSum / double(m_clean.tempN);
    const Level l = levelOf(ps.mean, o.up());
    ps.tiltDeg = l.tiltDeg;
    ps.signOk = l.signOk;
    p.tStart = m_dwellStart;
    p.tEnd = m_status.time;
    p.disturbances = m_spans;
    m_poses[std::size_t(i)] = p;
    m_redo[std::size_t(i)] = false;
    m_current.reset();
    m_clean = {};
    m_status.acquiredSeconds = 0;
    m_status.remainingSeconds = m_config.effectiveDwell();
    m_status.phase = doneCount() == 6 ? Phase::Complete : Phase::Waiting;
    m_status.reason = doneCount() == 6 ? WaitReason::AllDone : WaitReason::AlreadyDone;
    qCInfo(lcCalibration) << "position" << o.name() << "done:" << ps.n << "samples, tilt" << ps.tiltDeg << "deg";
    Q_EMIT poseCompleted(i);
}

void SixPositionProcedure::abortDwell()
{
    m_current.reset();
    m_clean = {};
    m_pending = {};
    m_delay.clear();
    m_spans.clear();
    m_rearm = Rearm::No;
    m_status.acquiredSeconds = 0;
    m_status.remainingSeconds = m_config.effectiveDwell();
}

bool SixPositionProcedure::startNow(QString *why)
{
    if (m_status.phase == Phase::Waiting
        && (m_status.reason == WaitReason::Ready || m_status.reason == WaitReason::Settling) && m_status.target) {
        beginDwell(m_status.target->index(), m_status.time);
        notifyIfChanged();
        return true;
    }
    if (why)
        *why = m_status.phase == Phase::Waiting ? waitReasonText(m_status.reason)
                                                : tr("A dwell is already running or the test is paused");
    return false;
}

void SixPositionProcedure::continueDwell()
{
    if (m_status.phase != Phase::Disturbed)
        return;
    m_spans.push_back({m_disturbStart, m_status.time, false});
    m_clean.merge(m_pending);
    m_pending = {};
    m_rearm = Rearm::Include;
    m_status.phase = Phase::Acquiring;
    notifyIfChanged();
}

void SixPositionProcedure::excludeDisturbance()
{
    if (m_status.phase != Phase::Disturbed)
        return;
    m_spans.push_back({m_disturbStart, m_status.time, true});
    m_pending = {};
    m_rearm = Rearm::Exclude;
    m_status.phase = Phase::Acquiring;
    notifyIfChanged();
}

void SixPositionProcedure::restartPose()
{
    if (!m_current)
        return;
    abortDwell();
    m_status.phase = Phase::Waiting;
    m_status.reason = WaitReason::Moving;
    notifyIfChanged();
}

bool SixPositionProcedure::redo(int index)
{
    if (index < 0 || index >= 6)
        return false;
    if (m_current == index) {
        restartPose();
        return true;
    }
    if (!m_poses[std::size_t(index)])
        return false;
    m_poses[std::size_t(index)].reset();
    m_redo[std::size_t(index)] = true;
    if (m_status.phase == Phase::Complete)
        m_status.phase = Phase::Waiting;
    Q_EMIT poseWithdrawn(index);
    notifyIfChanged();
    return true;
}

void SixPositionProcedure::cancel()
{
    abortDwell();
    m_status.phase = Phase::Paused;
    m_status.reason = WaitReason::Paused;
    notifyIfChanged();
}

void SixPositionProcedure::resume()
{
    if (m_status.phase != Phase::Paused)
        return;
    m_status.phase = doneCount() == 6 ? Phase::Complete : Phase::Waiting;
    m_status.reason = doneCount() == 6 ? WaitReason::AllDone : WaitReason::Filling;
    notifyIfChanged();
}

void SixPositionProcedure::restore(int index, const AcquiredPose &pose)
{
    if (index < 0 || index >= 6)
        return;
    m_poses[std::size_t(index)] = pose;
    m_redo[std::size_t(index)] = false;
    if (doneCount() == 6 && m_status.phase == Phase::Waiting) {
        m_status.phase = Phase::Complete;
        m_status.reason = WaitReason::AllDone;
    }
    notifyIfChanged();
}

int SixPositionProcedure::doneCount() const
{
    return int(std::count_if(m_poses.begin(), m_poses.end(), [](const auto &p) { return p.has_value(); }));
}

std::vector<PositionStats> SixPositionProcedure::positions() const
{
    std::vector<PositionStats> out;
    if (doneCount() != 6)
        return out;
    for (const auto &p : m_poses)
        out.push_back(p->stats);
    return out;
}

PoseState SixPositionProcedure::poseState(int index) const
{
    const auto i = std::size_t(index);
    if (m_current == index && (m_status.phase == Phase::Acquiring || m_status.phase == Phase::Disturbed))
        return PoseState::Acquiring;
    if (m_poses[i])
        return PoseState::Done;
    if (m_status.phase == Phase::Waiting && m_status.target && m_status.target->index() == index
        && (m_status.reason == WaitReason::Moving || m_status.reason == WaitReason::Settling
            || m_status.reason == WaitReason::Tilted || m_status.reason == WaitReason::Ready))
        return PoseState::HoldStill;
    if (m_redo[i])
        return PoseState::NeedsRedo;
    return PoseState::ToDo;
}

void SixPositionProcedure::notifyIfChanged()
{
    m_status.done = doneCount();
    QString sig = QString::number(int(m_status.phase)) + QLatin1Char(':') + QString::number(int(m_status.reason))
        + QLatin1Char(':') + QString::number(m_status.target ? m_status.target->index() : -1) + QLatin1Char(':')
        + QString::number(m_status.faceUp ? m_status.faceUp->index() : -1) + QLatin1Char(':')
        + QString::number(int(m_rearm));
    for (int i = 0; i < 6; ++i)
        sig += QString::number(int(poseState(i)));
    if (sig != m_signature) {
        m_signature = sig;
        Q_EMIT changed();
    }
}

} // namespace imulab::calibration
