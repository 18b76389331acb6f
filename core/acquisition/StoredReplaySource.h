#pragma once

#include "io/ImuSource.h"

#include <QElapsedTimer>
#include <QTimer>

#include <memory>

namespace imulab::store {
class Connection;
}

namespace imulab::acquisition {

/// A recording of the lab database played back as a live device, paced at `speed` × real time.
/// Lives on the acquisition thread and reads there on a connection of its own (range reads of one
/// batch at a time), so the GUI never waits for it. Sample times restart at 0.
class StoredReplaySource : public io::ImuSource
{
    Q_OBJECT
public:
    StoredReplaySource(QString databasePath, qint64 recordingId, double speed = 1.0, QObject *parent = nullptr);
    ~StoredReplaySource() override;

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    void tick();
    QString m_path;
    qint64 m_recording;
    double m_speed;
    std::unique_ptr<store::Connection> m_connection;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_t0 = 0, m_t1 = 0, m_next = 0;
    AcquisitionCounters m_counters;
    qint64 m_lastPublish = 0;
};

} // namespace imulab::acquisition
