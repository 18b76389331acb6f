#pragma once

#include "model/AcquisitionCounters.h"
#include "model/SampleBlock.h"

#include <QSqlDatabase>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

class QThread;

namespace imulab::store {

class Connection;
struct Recording;

struct WriterOptions
{
    double chunkSeconds = 1.0;       ///< samples per row: this much at the nominal rate
    /// Commit a partial chunk once its oldest sample has waited this long (wall clock). A crash
    /// loses at most this plus one commit (an fsync, which a busy disk can stretch to a few hundred
    /// ms), so live chunks hold about half a second to keep the loss under one second.
    double maxLatencySeconds = 0.5;
    /// synchronous=FULL, for live data a power cut must not take. Off for re-creatable data
    /// (simulation, import), which then writes much faster.
    bool durable = true;
    /// append() waits while this much data (at the nominal rate) is queued: memory stays bounded
    /// when the producer outruns the disk.
    double maxQueuedSeconds = 30.0;
    /// How long a commit waits for other writers' lock before the recording stops (Transaction). Other
    /// recorders hold it for milliseconds; this outlasts a long import or deletion, while samples queue.
    double lockPatienceSeconds = 600.0;
};

/// Appends one recording's samples to the lab database from its own thread and connection.
/// Producers (an acquisition thread) hand over SampleBlock batches with append(), which only queues;
/// the writer commits one chunk (≤ 1 s of data) per transaction, with its overview rows and the
/// recording's counters, so a crash keeps every committed chunk and the file stays consistent.
/// A write error (full disk, I/O) stops the writer with a message; what was committed stays. Other
/// writers' locks are waited for, up to WriterOptions::lockPatienceSeconds.
class RecordingWriter
{
public:
    RecordingWriter(QString databasePath, qint64 recordingId, WriterOptions options = {});
    ~RecordingWriter(); ///< finishes if still running
    RecordingWriter(const RecordingWriter &) = delete;
    RecordingWriter &operator=(const RecordingWriter &) = delete;

    /// Starts the thread, opens its connection and takes the recording's lock; false with a reason.
    bool start(QString *error);
    /// Queues a copy of `block` (any thread). False once the writer has failed or finished.
    bool append(const SampleBlock &block);
    bool append(SampleBlock &&block);
    /// Link statistics from the source (any thread); missing samples and gaps come from the counters.
    void setSourceCounters(const AcquisitionCounters &source);
    /// The source stopped while its link was lost: the recording counts one more gap of `missing`
    /// samples and closes `interrupted` with `reason` instead of `complete`.
    void endInGap(qint64 missing, const QString &reason);
    /// The recording was cut short on purpose (a cancelled step): it closes `interrupted` with `reason`,
    /// its samples kept, no gap counted.
    void endInterrupted(const QString &reason);
    /// Writes what is queued, closes the recording (`complete`, or `interrupted` after an error),
    /// and joins the thread. False with the reason when anything failed.
    bool finish(QString *error);

    [[nodiscard]] QString errorString() const;

    /// Stores `samples` as recording `recordingId`'s chunks (it has none yet), with their overview,
    /// and closes it `complete`: on the caller's connection and thread, in one transaction, nested in
    /// the caller's if there is one (an import is all of it or nothing).
    static bool writeWhole(const QSqlDatabase &db, qint64 recordingId, const SampleBlock &samples, QString *error,
                           double chunkSeconds = 1.0);
    /// Creates `recording` (its row as given) and stores `samples` as all of it, in one transaction
    /// nested in the caller's: all of it or nothing. The new recording's id.
    static std::optional<qint64> storeWhole(const Connection &db, Recording &recording, const SampleBlock &samples, QString *error);
    [[nodiscard]] bool failed() const { return m_failed.load(); }
    [[nodiscard]] qint64 samplesAppended() const { return m_appended.load(); }
    [[nodiscard]] qint64 samplesCommitted() const { return m_committed.load(); }
    [[nodiscard]] qint64 recordingId() const { return m_recordingId; }

private:
    class Worker;
    void run();

    QString m_path;
    qint64 m_recordingId;
    WriterOptions m_options;
    std::unique_ptr<QThread> m_thread;

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_started;
    std::condition_variable m_space;
    std::deque<SampleBlock> m_queue;
    qint64 m_queuedSamples = 0;
    qint64 m_maxQueued = 0; ///< 0 until the rate is known
    bool m_stop = false;
    bool m_startDone = false;
    bool m_finished = false;
    QString m_error;
    std::optional<AcquisitionCounters> m_source; ///< frames, checksum errors, reconnections
    qint64 m_trailingMissing = -1; ///< endInGap(): the samples the final gap lost; endInterrupted(): 0
    bool m_trailingGap = false;    ///< the interruption is a lost link, counted as a gap
    QString m_trailingReason;

    std::atomic<bool> m_failed{false};
    std::atomic<qint64> m_appended{0};
    std::atomic<qint64> m_committed{0};
};

} // namespace imulab::store
