#pragma once

#include "io/ReferenceFile.h"
#include "procedure/Campaign.h"
#include "procedure/SignalRun.h"

#include <QJsonObject>
#include <QWidget>

#include <map>
#include <optional>

class QLabel;
class QPushButton;
class QTableWidget;
class QTimer;

namespace imulab::ui {

class DevicePanel;
class LabDatabase;
class RecordPanel;
class RunRecorder;
class SignalRunPlots;

/// A signal-test step (paper §5.3) at the bench, run by run: the step's plan as a list (what to set
/// on the shaker controller, each run's state and figures), one button that records the selected or
/// next run from the bench device for its planned time, and the figures at once when it stops (the
/// fit's amplitude against the commanded one, the window stability, THD, cross-axis ratios, a
/// sweep's flatness) with its waveform and fit, or a sweep's amplitude against frequency. With the
/// virtual device, the virtual unit is shaken as the run commands. Each run's recording is linked to
/// it (`signal_test` in its source) and remembered in the step's state, so the page resumes after a
/// restart; a run recorded again replaces it there (the old recording stays in the store). In an
/// *after* step each run stands beside the same run before the vibration: its amplitude and change in
/// the list, its figures, and its envelope or sweep in the plot. The reference accelerometer beside
/// the unit is recorded with each run when the device is virtual (the virtual one), or attached from
/// the DAQ's file afterwards (*Reference file…*); it is stored as a recording of its own, an input of
/// the run's result, and the run is judged against it too.
class SignalTestPage : public QWidget
{
    Q_OBJECT
public:
    explicit SignalTestPage(LabDatabase *database, QWidget *parent = nullptr);
    ~SignalTestPage() override;

    void setBench(RecordPanel *record, DevicePanel *device);
    /// Shows signal-test step `position` of campaign `sessionId`.
    bool openStep(qint64 sessionId, int position);
    [[nodiscard]] qint64 session() const { return m_campaign ? m_campaign->session().id : 0; }
    [[nodiscard]] int position() const { return m_position; }
    [[nodiscard]] bool isRecording() const { return m_recordingRun >= 0; }
    [[nodiscard]] QTableWidget *runTable() const { return m_table; }
    /// The figures of run `index` (0-based), when it has been recorded and measured.
    [[nodiscard]] const procedure::SignalRunFigures *figures(int index) const;
    [[nodiscard]] QString lastMessage() const { return m_lastMessage; }
    /// The runs compared pair by pair (linearity, frequency dependence, hysteresis), one line.
    [[nodiscard]] QString acrossRuns() const;

    /// Records run `index` (the selected or next one with -1) for its planned time.
    bool startRun(int index = -1);
    void stopRun();
    /// Attaches the reference accelerometer's file to recorded run `index` (a WAV's start relative to
    /// the run's first sample), measures the run again against it and stores the new result.
    bool attachReferenceFile(int index, const QString &path, io::ReferenceFileOptions options);
    [[nodiscard]] SignalRunPlots *plots() const { return m_plots; }

Q_SIGNALS:
    /// A run was recorded (the campaign page shows the step's recordings).
    void recorded(qint64 recordingId);
    void problem(const QString &message);

private:
    void buildLayout();
    void fillTable();
    void showRun(int index);
    void runStored(qint64 recordingId, const QJsonObject &link, bool ok, const QString &message);
    bool measure(int index, qint64 recordingId);
    /// Stores run `index`'s current figures as its result (with its reference when there is one);
    /// `reason` says why it supersedes the run's earlier one.
    void storeResult(int index, qint64 recordingId, const QString &reason = {});
    /// Unlinks run `index`'s reference recording (which stays in the store).
    void forgetReference(int index);
    /// Notes `recordingId` for run `index` under the step state's `key`.
    bool note(const char *key, int index, qint64 recordingId);
    void chooseReferenceFile();
    [[nodiscard]] QString figuresHtml(int index) const;
    void setShaking(const std::optional<procedure::SignalRun> &run);
    void say(const QString &message, bool isProblem = false);
    void updateActions();
    [[nodiscard]] int nextPending() const;
    [[nodiscard]] QJsonObject runRecordings() const;
    [[nodiscard]] QJsonObject runReferences() const;
    [[nodiscard]] QString beforeText(int index) const;

    LabDatabase *m_database;
    RecordPanel *m_record = nullptr;
    DevicePanel *m_device = nullptr;
    RunRecorder *m_recorder;
    QTimer *m_timer;
    std::optional<procedure::Campaign> m_campaign;
    int m_position = 0;
    std::vector<procedure::SignalRun> m_runs;
    std::map<int, procedure::SignalRunFigures> m_figures;
    std::map<int, SampleBlock> m_samples; ///< what the plot draws, per run measured
    std::map<int, QString> m_failures;    ///< a run whose recording gave no figures, and why
    std::map<QString, QJsonObject> m_before; ///< an after step's runs: the same run's figures before the vibration
    std::optional<sim::SineMotion> m_shaking; ///< what the virtual unit is shaken with during a run
    int m_recordingRun = -1;
    QString m_lastMessage;

    QLabel *m_title, *m_instruction, *m_figuresText, *m_status, *m_across;
    QPushButton *m_start, *m_stop, *m_reference;
    QTableWidget *m_table;
    SignalRunPlots *m_plots;
};

} // namespace imulab::ui
