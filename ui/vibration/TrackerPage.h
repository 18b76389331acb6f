#pragma once

#include "procedure/Campaign.h"
#include "procedure/vibration/Tracker.h"
#include "procedure/vibration/VirtualShaker.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;

namespace imulab::ui {

class AsdPlot;
class DevicePanel;
class LabDatabase;
class RecordPanel;
class RunRecorder;

/// The vibration step of a campaign at the shaker: the nine sections as a timeline (axis × section)
/// with their credited time, the running clock of the current run, large Start / Pause / Resume /
/// Abort… / Note… buttons (and Decision… after an overtest), the event log, and the current section's
/// profile with its figures. Every press is one event in the append-only log (procedure/vibration),
/// checked against the schedule first; a refusal is said on the page, never in a dialog.
///
/// The virtual shaker stands in for the controller: it runs the plan at a time factor and logs what
/// a controller would, on the schedule's own clock, which then runs ahead of the wall's (a demo).
class TrackerPage : public QWidget
{
    Q_OBJECT
public:
    explicit TrackerPage(LabDatabase *database, QWidget *parent = nullptr);
    ~TrackerPage() override;

    /// The bench's recorder and device: functional sections then record the IMU, one recording per
    /// run, linked to it (`vibration_run` in its source: axis, section, run, start_event).
    void setBench(RecordPanel *record, DevicePanel *device);
    /// Whether functional sections record the IMU (on by default; endurance sections never do).
    void setRecordFunctional(bool on);
    [[nodiscard]] qint64 recordingInProgress() const;

    /// Shows the vibration step of campaign `sessionId`; false (and said) when it has none.
    bool openSession(qint64 sessionId);
    [[nodiscard]] qint64 session() const;

    // What the buttons do, each one event at clock(); false with the reason shown on the page.
    bool start();
    bool pause();
    bool resume();
    bool abort(procedure::vibration::Reason reason, std::optional<double> levelDb, const QString &text);
    bool note(const QString &text);
    bool decide(const QString &text);

    /// Runs the plan on the virtual shaker at `timeFactor` schedule seconds per wall-clock second.
    void runVirtualShaker(double timeFactor, std::vector<procedure::vibration::Injection> injections = {});
    /// Stops the virtual shaker; a run it had going is aborted (an operator stop, an undertest that the
    /// next run goes on from), so the log never claims shaker time that did not run.
    void stopVirtualShaker();
    /// Changes the virtual shaker's speed from now on.
    void setTimeFactor(double timeFactor);
    [[nodiscard]] bool shakerRunning() const { return m_shaker != nullptr; }

    /// Draws a controller's control spectrum (CSV: f Hz, ASD g²/Hz) over the current section's profile
    /// and says how many lines are beyond alarm and abort; false with the reason shown.
    bool showControlSpectrum(const QString &path);
    [[nodiscard]] const AsdPlot *asdPlot() const { return m_asd; }

    /// Now on the schedule's clock: the wall's, or ahead of it once the virtual shaker has run.
    [[nodiscard]] QDateTime clock() const;
    [[nodiscard]] procedure::vibration::ScheduleState state() const;
    [[nodiscard]] const std::vector<procedure::vibration::Event> &events() const;
    /// The last refusal or failure shown, empty after a success.
    [[nodiscard]] QString lastMessage() const { return m_lastMessage; }

Q_SIGNALS:
    /// An event was logged (the campaign page reloads).
    void logged();

private:
    bool log(procedure::vibration::Event e);
    /// The section a press acts on: the open run's, else the next one not complete.
    [[nodiscard]] std::optional<int> target() const;
    void tick();
    /// Logs what the virtual shaker has due up to now, before anything else is logged.
    void flushShaker();
    void refresh();
    void refreshLog();
    void showProfile(int section);
    void say(const QString &text, bool problem);
    /// Starts or stops the bench recording that follows a functional section's run.
    void followWithRecording(const procedure::vibration::Event &e);
    /// Notes a run's stored recording in the log.
    void runRecorded(qint64 recordingId, const QJsonObject &link, bool ok, const QString &message);
    void askAbort();
    void askNote();
    void askDecision();

    LabDatabase *m_database;
    std::optional<procedure::Campaign> m_campaign;
    int m_position = 0;
    std::optional<procedure::vibration::Tracker> m_tracker;
    std::unique_ptr<procedure::vibration::VirtualShaker> m_shaker;
    double m_timeFactor = 1;
    QDateTime m_shakerOrigin;   ///< the schedule's time at the last start or change of speed
    QDateTime m_shakerBegin;    ///< the schedule's time when the virtual shaker started
    QElapsedTimer m_shakerWall; ///< wall time since then
    qint64 m_aheadMs = 0;       ///< how far the schedule's clock runs ahead of the wall's
    int m_profileShown = -1;
    QString m_shownProfileName; ///< the profile on the plot
    QString m_controlProfile;   ///< the profile the control spectrum shown was compared with
    QString m_lastMessage;
    RunRecorder *m_runs;

    QLabel *m_title, *m_clock, *m_overall, *m_message, *m_warnings, *m_figures, *m_demo;
    std::vector<QProgressBar *> m_bars;
    std::vector<QLabel *> m_axisLabels;
    QPushButton *m_start, *m_pause, *m_resume, *m_abort, *m_note, *m_decision, *m_virtual, *m_control;
    QLabel *m_controlText;
    QDoubleSpinBox *m_factor;
    QCheckBox *m_recordFunctional;
    QTableWidget *m_log;
    AsdPlot *m_asd;
    QTimer *m_timer;
};

} // namespace imulab::ui
