#pragma once

#include <QObject>
#include <QPointer>

#include <memory>

class QThread;

namespace imulab::io {
class ImuSource;
} // namespace imulab::io

namespace imulab::live {
class LiveBuffer;
} // namespace imulab::live

namespace imulab::acquisition {

/// Runs one source on a thread of its own, whatever the source is (serial, replay, virtual, stored
/// replay): the source is moved there, started there, fills the live buffer there, and is stopped
/// and deleted there. The owner (the device panel, `imulab-cli record`) talks to it only through
/// queued signals, so a busy owner never holds up the device. One source per host at a time.
class SourceHost : public QObject
{
    Q_OBJECT
public:
    explicit SourceHost(QObject *parent = nullptr);
    /// Stops a running source and waits (bounded) for its thread to end.
    ~SourceHost() override;

    /// Takes `source`, moves it to a new thread and starts it there; `buffer`, when given, is fed
    /// from that thread. Returns the source, to connect to (its signals arrive queued). False with
    /// nothing done when a source is still running.
    io::ImuSource *start(std::unique_ptr<io::ImuSource> source, std::shared_ptr<live::LiveBuffer> buffer = {});
    /// Stops the source on its thread; the thread then ends and deletes it. Returns at once; the
    /// source's last batch and its final state are queued to their receivers before it goes.
    void stop();
    /// stop(), then waits up to `ms` for the thread to end. False if it did not in time.
    bool stopAndWait(int ms = 3000);

    [[nodiscard]] io::ImuSource *source() const { return m_source; }
    [[nodiscard]] bool isRunning() const { return m_source != nullptr; }

private:
    io::ImuSource *m_source = nullptr; ///< set from start() to stop(); deleted on its thread
    QPointer<QThread> m_thread;
};

} // namespace imulab::acquisition
