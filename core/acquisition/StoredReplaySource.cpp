#include "acquisition/StoredReplaySource.h"

#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QCoreApplication>

#include <limits>

namespace imulab::acquisition {

StoredReplaySource::StoredReplaySource(QString databasePath, qint64 recordingId, double speed, QObject *parent)
    : io::ImuSource(parent), m_path(std::move(databasePath)), m_recording(recordingId), m_speed(speed > 0 ? speed : 1.0),
      m_timer(this)
{
    m_timer.setInterval(25);
    connect(&m_timer, &QTimer::timeout, this, &StoredReplaySource::tick);
}

StoredReplaySource::~StoredReplaySource() = default;

void StoredReplaySource::start()
{
    setState(State::Starting);
    QString error;
    store::OpenOptions o;
    o.create = false;
    o.migrate = false;
    o.recover = false;
    o.readOnly = true; // it only reads, and so works on a read-only lab database too
    m_connection = store::Connection::open(m_path, o, &error);
    std::optional<store::Recording> r;
    if (m_connection)
        r = store::RecordingRepository(*m_connection, store::defaultActor()).byId(m_recording, &error);
    if (!r || !r->tFirst || !r->tLast) {
        Q_EMIT errorOccurred(QCoreApplication::translate("imulab::acquisition::StoredReplaySource", "Cannot replay recording %1: %2")
                                 .arg(m_recording)
                                 .arg(error.isEmpty() ? QCoreApplication::translate("imulab::acquisition::StoredReplaySource", "it has no samples") : error));
        setState(State::Failed);
        return;
    }
    m_t0 = *r->tFirst;
    m_t1 = *r->tLast;
    m_next = m_t0;
    m_counters = {};
    m_clock.start();
    m_timer.start();
    setState(State::Running);
}

void StoredReplaySource::stop()
{
    const bool wasRunning = m_timer.isActive();
    m_timer.stop();
    m_connection.reset();
    if (wasRunning || state() == State::Starting)
        Q_EMIT countersChanged(m_counters);
    if (state() != State::Failed && state() != State::Finished)
        setState(State::Stopped);
}

void StoredReplaySource::tick()
{
    const double due = m_t0 + m_clock.elapsed() / 1000.0 * m_speed;
    if (due <= m_next)
        return;
    QString error;
    const double to = std::min(due, m_t1);
    auto block = store::RecordingReader(*m_connection).read(m_recording, m_next, to, &error);
    if (!block) {
        Q_EMIT errorOccurred(error);
        m_timer.stop();
        setState(State::Failed);
        return;
    }
    // [m_next, to] is inclusive at both ends: drop the sample already sent at m_next
    SampleBlock out;
    out.reserve(block->size(), block->hasTemperature());
    for (std::size_t i = 0; i < block->size(); ++i) {
        if (block->t[i] <= m_next && m_counters.samples > 0)
            continue;
        out.t.push_back(block->t[i] - m_t0);
        // As a decoder delivers them: every motion channel, NaN where the recording has none (an
        // accelerometer-only unit's rates); the recorder stores only the recording's own.
        for (int c = 0; c < 6; ++c)
            out.values(c).push_back(block->values(c).size() == block->size() ? block->values(c)[i]
                                                                             : std::numeric_limits<double>::quiet_NaN());
        if (block->hasTemperature())
            out.temp.push_back(block->temp[i]);
        out.counter.push_back(block->counter[i]);
    }
    m_next = to;
    m_counters.samples += out.size();
    m_counters.frames += out.size();
    const double elapsed = m_clock.elapsed() / 1000.0;
    if (elapsed > 0)
        m_counters.rateHz = m_counters.samples / elapsed;
    if (!out.empty())
        Q_EMIT samplesReady(out);
    if (m_clock.elapsed() - m_lastPublish >= 1000) {
        m_lastPublish = m_clock.elapsed();
        Q_EMIT countersChanged(m_counters);
    }
    if (to >= m_t1) {
        m_timer.stop();
        Q_EMIT countersChanged(m_counters);
        setState(State::Finished);
    }
}

} // namespace imulab::acquisition
