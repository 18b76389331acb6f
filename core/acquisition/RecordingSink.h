#pragma once

// The adapter lives in core/acquisition, above both io and store: the store knows recordings, chunks
// and a writer, and is used without any acquisition (import, simulate, the GUI's reader); io knows
// sources and decoders and nothing of the store. Acquisition joins them.

#include "io/SampleSink.h"
#include "store/Database.h"
#include "store/RecordingWriter.h"

#include <QString>

#include <memory>
#include <limits>
#include <vector>

namespace imulab::acquisition {

/// Records a source into the lab database: batches go to a store::RecordingWriter (which commits on
/// its own thread), link counters (frames, checksum errors, reconnections) go into the recording row
/// with every chunk, and each link gap becomes a `gap` segment of the recording, spanning its duration
/// with the number of missing samples as its label. The missing-sample and gap totals of the row come
/// from the device counter in the samples, which SerialSource advances across a gap.
///
/// Used from one thread (the one connectSink() delivers on): start(), the SampleSink calls, close().
class RecordingSink : public io::SampleSink
{
public:
    /// Where the recording's nominal rate comes from. A serial device streams at whatever rate it was
    /// configured to; with `Measured` the first samples are held (about a second) until the source has
    /// measured it, and the row's provisional rate is replaced before the writer starts, since the
    /// writer sizes its chunks from it and analyses read it back.
    enum class Rate { AsRecorded, Measured };

    RecordingSink(QString databasePath, qint64 recordingId, store::WriterOptions options = {}, Rate rate = Rate::AsRecorded);
    ~RecordingSink() override;

    /// Opens this thread's connection (for segments) and, when the rate is known, the writer.
    bool start(QString *error);

    void consume(const SampleBlock &block) override;
    void gap(const io::GapEvent &g) override;
    void counters(const AcquisitionCounters &c) override;
    void finish() override;
    /// The recording is cut short on purpose: it will close `interrupted` with `reason`.
    void interrupt(const QString &reason);

    /// Finishes the writer if finish() has not, and returns its verdict: false with one message when
    /// anything was lost on the way to the database (the committed part is kept either way).
    bool close(QString *error);

    [[nodiscard]] bool finished() const { return m_finished; }
    [[nodiscard]] bool closed() const { return m_closed; }
    [[nodiscard]] bool failed() const { return !m_error.isEmpty() || (m_writer && m_writer->failed()); }
    [[nodiscard]] QString errorString() const;
    [[nodiscard]] qint64 recordingId() const { return m_recordingId; }
    [[nodiscard]] qint64 samplesCommitted() const { return m_writer ? m_writer->samplesCommitted() : 0; }
    [[nodiscard]] qint64 samplesReceived() const { return m_received; }
    [[nodiscard]] const AcquisitionCounters &lastCounters() const { return m_counters; }
    [[nodiscard]] const std::vector<io::GapEvent> &gaps() const { return m_gaps; }

private:
    bool startWriter(double rate);
    /// Spreads samples that share one instant (several in one read, with no device clock and no
    /// period yet) back from the last of them at the nominal rate, and records a `burst` segment.
    void spreadStacked(SampleBlock &b);
    void setError(const QString &e);

    QString m_path;
    qint64 m_recordingId;
    store::WriterOptions m_options;
    Rate m_rate;
    std::unique_ptr<store::Connection> m_connection;
    std::unique_ptr<store::RecordingWriter> m_writer;
    std::vector<SampleBlock> m_held; ///< before the rate is known (about a second)
    std::vector<io::GapEvent> m_gaps;
    bool m_endsInGap = false; ///< the link was lost when the source stopped
    AcquisitionCounters m_counters;
    qint64 m_received = 0;
    double m_period = 0;           ///< 1 / the nominal rate, once known
    double m_lastT = -std::numeric_limits<double>::infinity();
    bool m_finished = false;
    bool m_closed = false;
    QString m_error;
};

} // namespace imulab::acquisition
