#include "io/ReplaySource.h"

#include "io/TimeMapper.h"
#include "io/protocol/TextLineDecoder.h"

#include <QCoreApplication>

#include <cmath>
#include <vector>

namespace imulab::io {

namespace {
constexpr qint64 kChunk = 64 * 1024;
constexpr std::size_t kSettledIntervals = 50; // intervals before the capture's rate is named

/// Moves samples [0, n) of `from` to the end of `to`.
void takeFront(SampleBlock &from, std::size_t n, SampleBlock &to)
{
    const auto move = [n](auto &src, auto &dst) {
        dst.insert(dst.end(), src.begin(), src.begin() + std::ptrdiff_t(n));
        src.erase(src.begin(), src.begin() + std::ptrdiff_t(n));
    };
    move(from.t, to.t);
    move(from.counter, to.counter);
    move(from.temp, to.temp);
    for (int k = 0; k < 3; ++k) {
        move(from.acc[k], to.acc[k]);
        move(from.gyro[k], to.gyro[k]);
    }
}
} // namespace

ReplaySource::ReplaySource(const QString &path, std::unique_ptr<protocol::FrameDecoder> decoder, QObject *parent)
    : ImuSource(parent), m_path(path), m_decoder(std::move(decoder)), m_file(path), m_timer(this) // a child: moves with the source to its thread
{
    connect(&m_timer, &QTimer::timeout, this, &ReplaySource::tick);
}

std::unique_ptr<ReplaySource> ReplaySource::csv(const QString &path, QObject *parent)
{
    protocol::TextLineDecoder::Options o;
    o.accUnit = 1.0;
    o.gyroUnit = 1.0;
    // Columns come from the header line (t,acc_x,...); the simulate format is SI throughout.
    return std::make_unique<ReplaySource>(path, std::make_unique<protocol::TextLineDecoder>(o), parent);
}

void ReplaySource::start()
{
    if (state() == State::Running)
        return;
    if (!m_file.open(QIODevice::ReadOnly)) {
        Q_EMIT errorOccurred(QCoreApplication::translate("imulab::io::ReplaySource", "cannot read '%1': %2")
                                 .arg(m_path, m_file.errorString()));
        setState(State::Failed);
        return;
    }
    m_clock.start();
    setState(State::Running);
    m_timer.start(m_speed > 0 ? 20 : 0);
}

void ReplaySource::stop()
{
    if (state() != State::Running)
        return;
    m_timer.stop();
    publishCounters();
    setState(State::Stopped);
}

void ReplaySource::tick()
{
    // Read ahead only as far as needed: one chunk per tick unpaced, or until the due time is covered.
    const double due = m_clock.nsecsElapsed() * 1e-9 * m_speed;
    while (!m_eof && (m_speed <= 0 ? m_pending.size() < 4096
                                   : (m_pending.empty() || !m_haveT0 || m_pending.t.back() - m_t0 < due + 0.1))) {
        const QByteArray chunk = m_file.read(kChunk);
        const std::size_t from = m_pending.size();
        if (chunk.isEmpty()) {
            m_eof = true;
            m_decoder->finish(m_pending); // the frames a header cut off by the end of the file held back
        } else {
            m_decoder->feed(chunk.constData(), std::size_t(chunk.size()), m_pending);
        }
        for (std::size_t i = from; i < m_pending.size(); ++i)
            if (!std::isfinite(m_pending.t[i]))
                m_pending.t[i] = double(m_pending.counter[i]) / m_nominalRate;
        if (!m_haveT0 && !m_pending.empty()) {
            m_t0 = m_pending.t[0];
            m_haveT0 = true;
        }
        if (m_eof || m_speed <= 0)
            break;
    }
    emitDue();
    if (m_eof && m_pending.empty()) {
        m_timer.stop();
        publishCounters();
        setState(State::Finished);
    }
}

void ReplaySource::emitDue()
{
    // Batches of about 25 ms of recorded time, as a live device would deliver them.
    const double due = m_speed > 0 ? m_clock.nsecsElapsed() * 1e-9 * m_speed : 1e300;
    while (!m_pending.empty()) {
        std::size_t n = 0;
        const double start = m_pending.t[0];
        while (n < m_pending.size() && m_pending.t[n] - start < 0.025 && m_pending.t[n] - m_t0 <= due)
            ++n;
        if (n == 0)
            break;
        SampleBlock b;
        takeFront(m_pending, n, b);
        for (auto &t : b.t)
            t -= m_t0; // seconds since the start, like every source
        noteIntervals(b);
        Q_EMIT samplesReady(b);
    }
    publishCounters();
}

void ReplaySource::noteIntervals(const SampleBlock &b)
{
    // The rate the capture was recorded at, from its own sample times (not the replay's pace): the
    // median of the first intervals, which a gap in the capture does not move.
    constexpr std::size_t kEnough = 1000;
    static_assert(kSettledIntervals <= kEnough);
    for (std::size_t i = 0; i < b.size() && m_intervals.size() < kEnough; ++i) {
        if (m_lastT && b.t[i] > *m_lastT)
            m_intervals.push_back(b.t[i] - *m_lastT);
        m_lastT = b.t[i];
    }
    if (m_intervals.size() >= 10 && (m_rateHz == 0 || m_intervals.size() < kEnough))
        m_rateHz = 1.0 / median(m_intervals);
}

void ReplaySource::publishCounters()
{
    AcquisitionCounters c = m_decoder->counters();
    c.rateHz = m_rateHz;
    c.rateSettled = m_intervals.size() >= kSettledIntervals;
    Q_EMIT countersChanged(c);
}

} // namespace imulab::io
