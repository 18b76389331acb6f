#pragma once

#include "store/Entities.h"

#include <QElapsedTimer>
#include <QObject>

#include <memory>

class QThread;

namespace imulab::io {
class ImuSource;
class RecordingSink;
} // namespace imulab::io

namespace imulab::ui {

class LabDatabase;

/// Records the connected source into the lab database through the same io::RecordingSink as
/// `imulab-cli record`: samples, link gaps (stored at once as `gap` segments) and link counters reach
/// the sink queued on a recording thread of its own, the sink's writer commits from another. The row
/// is created on the GUI connection; start() waits for the sink's connection to open (milliseconds),
/// stop() returns at once and stopped() follows when everything queued is committed.
class Recorder : public QObject
{
    Q_OBJECT
public:
    explicit Recorder(LabDatabase *database, QObject *parent = nullptr);
    /// Seals a recording still running (closing the application keeps what was recorded).
    ~Recorder() override;

    /// Creates the recording described by `r` (unit, session/step, source, rate) and records what
    /// `source` delivers from now on; `source` lives on its acquisition thread and is only connected to.
    bool start(store::Recording r, io::ImuSource *source, QString *error);
    /// Writes what is queued and closes the recording in the background; stopped() follows.
    void stop();

    [[nodiscard]] bool isRecording() const { return m_sink && !m_stopping; }
    [[nodiscard]] bool isStopping() const { return m_stopping; }
    [[nodiscard]] qint64 recordingId() const { return m_id; }
    [[nodiscard]] qint64 samplesCommitted() const;
    [[nodiscard]] double elapsedSeconds() const;
    /// Approximate size on disk of what was committed, bytes (≈ 8 bytes per channel and sample).
    [[nodiscard]] qint64 approximateBytes() const;

Q_SIGNALS:
    void started(qint64 recordingId);
    /// ok = nothing was lost on the way to the database; `message` says what was otherwise.
    void stopped(bool ok, const QString &message, qint64 recordingId);

private:
    void finishStop(bool ok, const QString &message);

    LabDatabase *m_database;
    QThread *m_thread;                         ///< the recording thread
    QObject *m_home;                           ///< lives on m_thread: the sink's calls run there
    QObject *m_link = nullptr;                 ///< the source → sink connections, child of m_home
    std::shared_ptr<io::RecordingSink> m_sink; ///< used on m_thread only, but samplesCommitted()
    qint64 m_id = 0;
    int m_channels = 7;
    bool m_stopping = false;
    QElapsedTimer m_clock;
    double m_elapsedAtStop = 0;
    qint64 m_committedAtStop = 0;
};

} // namespace imulab::ui
