#pragma once

#include "procedure/VirtualStepRunner.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

class QThread;

namespace imulab::procedure {

/// Runs campaign steps on the virtual IMU on a thread of its own, with a connection and a Campaign of
/// its own (a store::Connection serves one thread). The first step must already be running (the page
/// starts it on the GUI connection, with the reason an out-of-order start needs); with `runAll` the
/// job then starts and runs each later runnable step that may start in order, and stops at the first
/// that needs a reason or cannot run here (the comparison). Progress and the end arrive on the GUI
/// thread; nothing here asks the user anything.
class CampaignRunJob : public QObject
{
    Q_OBJECT
public:
    struct Request
    {
        QString databasePath;
        qint64 sessionId = 0;
        int firstPosition = 0;
        bool runAll = false;
        QString actor;
        procedure::VirtualRunOptions options;
    };

    explicit CampaignRunJob(QObject *parent = nullptr);
    ~CampaignRunJob() override;

    /// False (and nothing changes) while a run is busy.
    bool start(const Request &request);
    /// Stops at the step's next progress report; the step stays running, and a later run goes on from it.
    void cancel();
    [[nodiscard]] bool isRunning() const { return m_thread != nullptr; }

Q_SIGNALS:
    /// `fraction` 0…1 of step `position`, what it is doing; at most about five a second.
    void progress(int position, double fraction, const QString &what);
    /// A step ended (done); the GUI reloads its Campaign.
    void stepFinished(int position);
    /// The run is over: `ok` false with `message` on failure; `cancelled` when the user stopped it.
    void finished(bool ok, bool cancelled, const QString &message);

private:
    QThread *m_thread = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

} // namespace imulab::procedure
