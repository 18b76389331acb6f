#include "acquisition/RecordingSink.h"

#include "io/TimeMapper.h"
#include "store/RecordingRepository.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QLoggingCategory>

#include <cmath>

Q_LOGGING_CATEGORY(lcRecordingSink, "imulab.acquisition.record", QtInfoMsg)

namespace imulab::acquisition {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::acquisition::RecordingSink", s); }
} // namespace

RecordingSink::RecordingSink(QString databasePath, qint64 recordingId, store::WriterOptions options, Rate rate)
    : m_path(std::move(databasePath)), m_recordingId(recordingId), m_options(options), m_rate(rate)
{
}

RecordingSink::~RecordingSink() { close(nullptr); }

bool RecordingSink::start(QString *error)
{
    store::OpenOptions open;
    open.create = false;
    open.migrate = false;
    open.recover = false;
    open.lockPatienceSeconds = m_options.lockPatienceSeconds; // its gap segments wait like the samples
    m_connection = store::Connection::open(m_path, open, error);
    if (!m_connection)
        return false;
    const auto r = store::RecordingRepository(*m_connection, store::defaultActor()).byId(m_recordingId, error);
    if (!r)
        return error && !error->isEmpty() ? false : store::fail(error, tr("no recording with id %1").arg(m_recordingId));
    m_period = r->sampleRate > 0 && m_rate == Rate::AsRecorded ? 1.0 / r->sampleRate : 0.0;
    if (m_rate == Rate::AsRecorded && !startWriter(0)) {
        store::fail(error, m_error);
        return false;
    }
    return true;
}

bool RecordingSink::startWriter(double rate)
{
    QString e;
    if (rate > 0 && !store::RecordingRepository(*m_connection, store::defaultActor()).setNominalRate(m_recordingId, rate, &e)) {
        setError(e);
        return false;
    }
    auto writer = std::make_unique<store::RecordingWriter>(m_path, m_recordingId, m_options);
    if (!writer->start(&e)) {
        setError(e);
        return false;
    }
    m_writer = std::move(writer);
    if (rate > 0)
        m_period = 1.0 / rate;
    for (auto &b : m_held) {
        spreadStacked(b);
        m_writer->append(std::move(b));
    }
    m_held.clear();
    return true;
}

void RecordingSink::consume(const SampleBlock &block)
{
    if (m_finished || !m_error.isEmpty())
        return;
    m_received += static_cast<qint64>(block.size());
    if (m_writer) {
        SampleBlock b = block;
        spreadStacked(b);
        m_writer->append(std::move(b)); // false once the writer failed: errorString() says why
    } else {
        m_held.push_back(block);
    }
}

void RecordingSink::spreadStacked(SampleBlock &b)
{
    // Only the opening burst: with no device clock and no period measured yet, what the port held
    // arrives stamped with one instant. Later runs of equal stamps come from a device clock outrunning
    // the host's, whose spacing TimeMapper keeps and this must not touch.
    constexpr double kSameInstant = 1e-9; // TimeMapper keeps equal times apart by one ulp
    const bool opening = !std::isfinite(m_lastT);
    if (!b.empty())
        m_lastT = b.t.back();
    if (!opening || m_period <= 0)
        return;
    std::size_t n = 1;
    while (n < b.size() && b.t[n] - b.t[n - 1] < kSameInstant)
        ++n;
    if (n < 2)
        return;
    const double last = b.t[n - 1];
    for (std::size_t k = 0; k < n; ++k)
        b.t[k] = last - double(n - 1 - k) * m_period;
    store::Segment s{0, m_recordingId, b.t[0], last,
                     tr("%1 samples the port held came stamped with one instant; spread at %2 Hz").arg(n).arg(1.0 / m_period, 0, 'g', 6),
                     store::SegmentKind::Burst};
    QString e;
    if (m_connection && !store::RecordingRepository(*m_connection, store::defaultActor()).addSegment(s, &e))
        qCWarning(lcRecordingSink) << "recording" << m_recordingId << ": the burst was not noted:" << e;
    qCInfo(lcRecordingSink).noquote() << s.label;
}

void RecordingSink::gap(const io::GapEvent &g)
{
    if (m_finished) // a call queued before the recording closed
        return;
    m_gaps.push_back(g);
    if (g.untilStop)
        m_endsInGap = true;
    if (!m_connection)
        return;
    // Written at once, not at the end, so a crash later keeps where the link was lost.
    store::Segment s{0, m_recordingId, g.start, std::max(g.start, g.end), QString::number(g.missingSamples),
                     store::SegmentKind::Gap};
    QString e;
    if (!store::RecordingRepository(*m_connection, store::defaultActor()).addSegment(s, &e))
        qCWarning(lcRecordingSink) << "recording" << m_recordingId << ": the gap at" << g.start << "s was not stored:" << e;
}

void RecordingSink::counters(const AcquisitionCounters &c)
{
    if (m_finished)
        return;
    m_counters = c;
    if (!m_writer && m_error.isEmpty() && !m_finished && c.rateSettled && c.rateHz > 0)
        startWriter(io::nominalRate(c.rateHz));
    if (m_writer)
        m_writer->setSourceCounters(c);
}

void RecordingSink::interrupt(const QString &reason)
{
    if (m_writer)
        m_writer->endInterrupted(reason);
}

void RecordingSink::finish()
{
    if (m_finished)
        return;
    m_finished = true;
    // A source that stopped before it measured its rate: estimate it from the held samples' times.
    if (!m_writer && m_error.isEmpty() && m_connection) {
        double rate = 1;
        std::size_t n = 0;
        double t0 = 0, t1 = 0;
        for (const auto &b : m_held) {
            if (b.empty())
                continue;
            if (n == 0)
                t0 = b.t.front();
            t1 = b.t.back();
            n += b.size();
        }
        if (n > 1 && t1 > t0)
            rate = io::nominalRate(double(n - 1) / (t1 - t0));
        if (startWriter(rate))
            m_writer->setSourceCounters(m_counters);
    }
    if (m_writer && m_endsInGap) {
        const io::GapEvent &g = m_gaps.back();
        m_writer->endInGap(static_cast<qint64>(g.missingSamples),
                           tr("the device was lost at %1 s (%2) and had not come back when the recording stopped, %3 s later")
                               .arg(g.start, 0, 'f', 1).arg(g.reason).arg(g.duration(), 0, 'f', 1));
    }
    QString e;
    if (m_writer && !m_writer->finish(&e))
        setError(e);
}

bool RecordingSink::close(QString *error)
{
    finish();
    m_connection.reset();
    m_closed = true;
    return m_error.isEmpty() || store::fail(error, m_error);
}

QString RecordingSink::errorString() const
{
    if (!m_error.isEmpty())
        return m_error;
    return m_writer ? m_writer->errorString() : QString();
}

void RecordingSink::setError(const QString &e)
{
    if (m_error.isEmpty())
        m_error = e;
}

} // namespace imulab::acquisition
