#pragma once

#include "acquisition/RecordingSink.h"
#include "store/Entities.h"

#include <QElapsedTimer>
#include <QMutex>
#include <QObject>

#include <memory>

class QThread;

namespace imulab::io {
class ImuSource;
} // namespace imulab::io

namespace imulab::store {
class Connection;
} // namespace imulab::store

namespace imulab::acquisition {

/// The one recording path of the application, for the device panel and `imulab-cli record` alike:
/// creates the recording row on the caller's connection, then records what a source delivers
/// through a RecordingSink on a recording thread of its own (the sink's writer commits from
/// another). Samples, link gaps (stored at once as `gap` segments) and link counters reach the sink
/// queued, in order. The recording ends on stop(), when the source ends (stopped, finished, failed:
/// the sink's finish() runs first, so a link still lost is stored as a gap up to the stop), or when
/// writing fails; stopped() follows once everything queued is committed.
class Recorder : public QObject
{
    Q_OBJECT
public:
    /// A snapshot of a running recording, safe to take from any thread.
    struct Progress
    {
        qint64 received = 0;  ///< samples the sink was given
        qint64 committed = 0; ///< samples in the database
        AcquisitionCounters counters; ///< the link's, as the source last sent them
        qint64 gaps = 0;      ///< link gaps so far
    };

    explicit Recorder(QObject *parent = nullptr);
    /// Seals a recording still running (closing the application keeps what was recorded).
    ~Recorder() override;

    /// Creates the recording `r` (unit, session/step, source, rate) on `connection` and records what
    /// `source` delivers from now on. `source` lives on its acquisition thread and is only connected
    /// to. With Rate::Measured the row's provisional rate is replaced by the one the source measures.
    /// Waits for the sink's connection to open (milliseconds).
    bool start(store::Connection &connection, store::Recording r, io::ImuSource *source, QString *error,
               RecordingSink::Rate rate = RecordingSink::Rate::AsRecorded);
    /// Writes what is queued and closes the recording in the background; stopped() follows. With an
    /// `interruption` (why it was cut short before its planned end) it closes `interrupted`, its samples kept.
    void stop(const QString &interruption = {});

    [[nodiscard]] bool isRecording() const { return m_sink && !m_stopping; }
    [[nodiscard]] bool isStopping() const { return m_stopping; }
    [[nodiscard]] qint64 recordingId() const { return m_id; }
    [[nodiscard]] qint64 samplesCommitted() const;
    [[nodiscard]] Progress progress() const;
    [[nodiscard]] double elapsedSeconds() const;
    /// Approximate size on disk of what was committed, bytes (≈ 8 bytes per channel and sample).
    [[nodiscard]] qint64 approximateBytes() const;

Q_SIGNALS:
    void started(qint64 recordingId);
    /// ok = nothing was lost on the way to the database; `message` says what was otherwise.
    void stopped(bool ok, const QString &message, qint64 recordingId);

private:
    /// On the recording thread: closes the sink and reports back.
    void closeOnRecordingThread(const std::shared_ptr<RecordingSink> &sink, QObject *link);
    void finishStop(bool ok, const QString &message);
    void updateProgress(const RecordingSink &sink);

    QThread *m_thread;                     ///< the recording thread
    QObject *m_home;                       ///< lives on m_thread: the sink's calls run there
    QObject *m_link = nullptr;             ///< the source → sink connections, child of m_home
    std::shared_ptr<RecordingSink> m_sink; ///< used on m_thread only, but samplesCommitted()
    qint64 m_id = 0;
    int m_channels = 7;
    bool m_stopping = false;
    QElapsedTimer m_clock;
    double m_elapsedAtStop = 0;
    qint64 m_committedAtStop = 0;
    mutable QMutex m_progressLock;
    Progress m_progress; ///< written on m_thread, read anywhere under m_progressLock (committed: live)
};

} // namespace imulab::acquisition
