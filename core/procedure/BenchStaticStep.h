#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

class QTimer;

namespace imulab::acquisition {
class Recorder;
}
namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

class AllanJob;
class Campaign;
struct AllanCurves;

/// The static recording step at the bench, with the device connected there: the warm-up countdown
/// (the unit powered, nothing kept), the recording for the planned duration through the bench's one
/// recording path, then the Allan deviation with intervals and the IEEE 952 fit on a worker thread,
/// stored as the step's result (a redo's supersedes the earlier one), and the step done. On the GUI
/// thread; nothing here opens a dialog. A failure or a cancel leaves the step running, with what was
/// recorded kept.
class BenchStaticStep : public QObject
{
    Q_OBJECT
public:
    /// `startRecording` starts the bench recorder's recording bound to this step (the record panel
    /// does that); `recorder` is the recorder it uses.
    BenchStaticStep(const store::Connection &db, acquisition::Recorder *recorder, std::function<bool(QString *)> startRecording,
                    QObject *parent = nullptr);
    ~BenchStaticStep() override;

    /// Runs the running static step `position` of `campaign` (which outlives the run).
    bool start(Campaign &campaign, int position, QString *error);
    void cancel();
    [[nodiscard]] bool isRunning() const { return m_phase != Phase::Idle; }

Q_SIGNALS:
    /// 0…1 of the step, what it is doing, and the wall-clock seconds left in this phase.
    void progress(double fraction, const QString &what, double secondsLeft);
    void finished(bool ok, const QString &message);

private:
    enum class Phase { Idle, WarmUp, Recording, Analysing };
    void tick();
    void beginRecording();
    void recordingStopped(bool ok, const QString &message, qint64 recordingId);
    void analysed(const AllanCurves &curves);
    void end(bool ok, const QString &message);

    const store::Connection &m_db;
    acquisition::Recorder *m_recorder;
    std::function<bool(QString *)> m_startRecording;
    QTimer *m_timer;
    AllanJob *m_job;
    Campaign *m_campaign = nullptr;
    int m_position = 0;
    Phase m_phase = Phase::Idle;
    double m_warmup = 0, m_duration = 0; ///< s
    QElapsedTimer m_clock;               ///< since the phase began
    qint64 m_recordingId = 0;
    std::vector<qint64> m_joined; ///< recordings before this one, analysed with it
    bool m_cancelled = false;
};

} // namespace imulab::procedure
