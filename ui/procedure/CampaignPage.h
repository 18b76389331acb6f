#pragma once

#include "store/ReportRepository.h"

#include "procedure/Campaign.h"

#include <QElapsedTimer>
#include <QLoggingCategory>
#include <QWidget>

#include <functional>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

Q_DECLARE_LOGGING_CATEGORY(lcCampaign)

namespace imulab::procedure {
class BenchStaticStep;
class CampaignRunJob;
}

namespace imulab::ui {

class CampaignTimeline;
class InterruptionBar;
class PlanEditBar;
class DevicePanel;
class RecordPanel;
class LabDatabase;

/// The Campaign tab: one reliability campaign of one unit, step by step. The header says where it
/// stands (unit, template, status, summary, planned, spent, ETA); the timeline lists the steps; one
/// button runs the next step (on the virtual IMU, on a worker thread, with progress, ETA and Cancel),
/// another every runnable step left. A step is skipped, redone or marked failed with a reason, and an
/// out-of-order start asks for one. New campaigns are made here, existing ones chosen; the last one
/// opened is reopened with its database (resume). Failures go out through problem(), never a dialog.
class CampaignPage : public QWidget
{
    Q_OBJECT
public:
    /// Asks the technician for a reason (title, what it is for); nullopt when they cancel.
    using ReasonPrompt = std::function<std::optional<QString>(const QString &title, const QString &why)>;

    explicit CampaignPage(LabDatabase *database, QWidget *parent = nullptr);
    ~CampaignPage() override;

    /// Opens campaign (session) `sessionId` and remembers it for this database.
    bool openCampaign(qint64 sessionId);
    /// Creates a campaign for `serial` (the unit is added when missing) from template `templateName` and opens it.
    std::optional<qint64> createCampaign(const QString &serial, const QString &templateName);
    [[nodiscard]] qint64 currentSession() const { return m_campaign ? m_campaign->session().id : 0; }
    [[nodiscard]] const procedure::Campaign *campaign() const { return m_campaign ? &*m_campaign : nullptr; }
    [[nodiscard]] CampaignTimeline *timeline() const { return m_timeline; }
    [[nodiscard]] bool isRunning() const;
    /// What the page said last (a refusal, a step's end), as its status line shows it.
    [[nodiscard]] QString lastMessage() const { return m_lastMessage; }
    /// Replaces the reason dialog (tests).
    void setReasonPrompt(ReasonPrompt prompt) { m_prompt = std::move(prompt); }
    /// The row that edits the plan (parameters, custom steps).
    [[nodiscard]] PlanEditBar *planEditor() const { return m_plan; }

    /// Runs the next step (or continues the running one); asks for a reason when it is out of order.
    bool runNext();
    /// Runs every runnable step left, in order.
    bool runAll();
    void cancelRun();
    bool skipStep(int position, const QString &reason);
    bool failStep(int position, const QString &reason);
    /// Starts `position` again (its old results kept, superseded) and runs it when it runs here.
    bool redoStep(int position, const QString &reason);
    /// A step done at the bench (a real device): starts it when it has not (`reason` for an order
    /// exception) and asks for the tool that does it, bound to this unit, session and step.
    bool openBenchTool(int position, const QString &reason = {});
    /// The running bench step is done: refused while it lacks what it must leave (a recording; for a
    /// static recording also its Allan result).
    bool markDone(int position);
    /// Steps a bench tool does: the six positions (the wizard), the static recording and the signal
    /// tests (the Live tab's recorder).
    static bool hasBenchTool(store::StepKind kind);
    /// The bench's recorder and device: with the device connected, a static recording step runs from
    /// here (warm-up, the planned recording, its Allan result, done).
    void setBench(RecordPanel *record, DevicePanel *device);

public Q_SLOTS:
    /// Reads the campaign list and the open campaign again.
    void reload();

    /// Makes the open campaign's PDF report at `path` and records it as issued; says the outcome
    /// on the page (the button asks for the path first).
    std::optional<store::IssuedReport> writeReport(const QString &path);

Q_SIGNALS:
    void reviewRequested(qint64 recordingId);
    /// An Allan result of a step to show as it was stored, with the recording it was computed from.
    void allanResultRequested(qint64 resultId, qint64 recordingId);
    void problem(const QString &message);
    /// Open the tool for step `position` of campaign `sessionId` (unit `serial`), which is running.
    void benchToolRequested(qint64 sessionId, const QString &serial, int position, imulab::store::StepKind kind);

private:
    void buildLayout();
    void databaseOpened();
    /// A comparison result in its own window, with the Allan curves it compared.
    void openComparison(const store::Result &result);
    void fillChooser();
    void refresh();
    void updateActions();
    void say(const QString &message, bool isProblem = false);
    bool begin(bool all);
    bool startRun(int position, bool all, const QString &reason, bool needsStart);
    void runProgress(int position, double fraction, const QString &what);
    void runFinished(bool ok, bool cancelled, const QString &message);
    void updateDemoNote();
    std::optional<QString> askReason(const QString &title, const QString &why);
    void askAndSkip();
    void askAndFail();
    void askAndRedo();
    [[nodiscard]] int actedOnPosition() const;

    LabDatabase *m_database;
    std::optional<procedure::Campaign> m_campaign;
    procedure::CampaignRunJob *m_job;
    procedure::BenchStaticStep *m_benchStep = nullptr; ///< while a static step records at the bench
    RecordPanel *m_record = nullptr;
    DevicePanel *m_device = nullptr;
    /// Runs the running static step `position` on the connected bench device.
    bool runBenchStatic(int position);
    ReasonPrompt m_prompt;
    QString m_lastMessage;
    QString m_lastPhase; ///< what the running step last said it was doing
    QElapsedTimer m_stepClock;   ///< wall-clock time of the step that runs now
    QElapsedTimer m_reloadClock; ///< throttles reloads on progress
    int m_runningPosition = 0;

    QComboBox *m_chooser = nullptr;
    QLineEdit *m_serial = nullptr;
    QComboBox *m_template = nullptr;
    QPushButton *m_new = nullptr;
    QPushButton *m_report = nullptr;
    QLabel *m_title = nullptr;
    QLabel *m_summary = nullptr;
    QLabel *m_times = nullptr;
    QPushButton *m_next = nullptr;
    QPushButton *m_runAll = nullptr;
    QPushButton *m_cancel = nullptr;
    QDoubleSpinBox *m_timeFactor = nullptr;
    QLabel *m_demoNote = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_runStatus = nullptr;
    PlanEditBar *m_plan = nullptr;
    CampaignTimeline *m_timeline = nullptr;
    InterruptionBar *m_interruption = nullptr;
    QPushButton *m_skip = nullptr;
    QPushButton *m_redo = nullptr;
    QPushButton *m_fail = nullptr;
    QPushButton *m_benchTool = nullptr;
    QPushButton *m_done = nullptr;
    QPushButton *m_compare = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace imulab::ui
