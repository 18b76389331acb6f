#pragma once

#include <QLoggingCategory>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QTableWidget;

Q_DECLARE_LOGGING_CATEGORY(lcUnits)

namespace imulab::store {
class Connection;
}

namespace imulab::ui {

class LabDatabase;
class NotesEditor;
class RecordingsModel;
class SessionsModel;
class StepsModel;
class UnitsModel;

/// The Units tab: search the units (serial, model, manufacturer, notes), a unit's sessions, a session's
/// steps, its recordings with their steps and positions, and the results stored for it. The notes of a
/// unit, a session and each step are editable; deleting a unit, a session or a recording asks first and
/// is audited, and the store refuses anything a stored result refers to. Everything reads the GUI
/// connection; failures go out through problem() (one notice, never a dialog).
class UnitsBrowser : public QWidget
{
    Q_OBJECT
public:
    explicit UnitsBrowser(LabDatabase *database, QWidget *parent = nullptr);

    [[nodiscard]] UnitsModel *unitsModel() const { return m_units; }
    [[nodiscard]] QSortFilterProxyModel *unitsProxy() const { return m_proxy; }
    [[nodiscard]] SessionsModel *sessionsModel() const { return m_sessions; }
    [[nodiscard]] StepsModel *stepsModel() const { return m_steps; }
    [[nodiscard]] RecordingsModel *recordingsModel() const { return m_recordings; }
    [[nodiscard]] QTableWidget *resultsTable() const { return m_results; }
    [[nodiscard]] QTableView *stepsView() const { return m_stepView; }
    [[nodiscard]] NotesEditor *unitNotes() const { return m_unitNotes; }
    [[nodiscard]] NotesEditor *sessionNotes() const { return m_sessionNotes; }
    /// What the last save, deletion or status change did, as the browser shows it.
    [[nodiscard]] QString outcome() const;
    void setFilter(const QString &text);
    /// Selects a unit by id (and its newest session); false when it is not listed.
    bool selectUnit(qint64 unitId);
    [[nodiscard]] qint64 currentUnit() const;
    [[nodiscard]] qint64 currentSession() const;
    [[nodiscard]] qint64 currentRecording() const;
    void selectSessionRow(int row);
    void selectRecordingRow(int row);
    /// Each deletion asks first unless `confirm` is false (tests), and shows the store's reason when refused.
    bool deleteCurrentRecording(bool confirm = true);
    bool deleteCurrentSession(bool confirm = true);
    bool deleteCurrentUnit(bool confirm = true);
    /// Marks the session aborted: the way to close a session whose results forbid deleting it.
    bool abortCurrentSession(bool confirm = true);
    /// Stores the notes of the selected unit / session.
    bool saveNotes(const QString &notes);
    bool saveSessionNotes(const QString &notes);

public Q_SLOTS:
    void reload();

Q_SIGNALS:
    void reviewRequested(qint64 recordingId);
    /// A session to open as a campaign (its button, or Enter / a double-click on it).
    void campaignRequested(qint64 sessionId);
    void problem(const QString &message);

private:
    void buildLayout();
    void unitChanged();
    void sessionChanged();
    void fillResults();
    void updateActions();
    /// `now` false: the views reload on the next event-loop turn, since this runs inside a selection change.
    bool storeUnitNotes(qint64 unitId, const QString &notes, bool now);
    bool storeSessionNotes(qint64 sessionId, const QString &notes, bool now);
    void changed(bool now);
    bool confirmed(bool confirm, const QString &title, const QString &question);
    void say(const QString &message);
    void refuse(const QString &message);
    /// False for a read-only lab database (or none): every change is disabled, and refused if asked for.
    [[nodiscard]] bool writable() const;
    bool refuseReadOnly();
    /// The lab database's connection, null while none is open.
    [[nodiscard]] const store::Connection *connection() const;

    LabDatabase *m_database;
    UnitsModel *m_units;
    QSortFilterProxyModel *m_proxy;
    SessionsModel *m_sessions;
    StepsModel *m_steps;
    RecordingsModel *m_recordings;
    QLineEdit *m_search;
    QTableView *m_unitView, *m_sessionView, *m_stepView, *m_recordingView;
    QTableWidget *m_results;
    QLabel *m_unitTitle, *m_outcome;
    NotesEditor *m_unitNotes, *m_sessionNotes;
    QPushButton *m_deleteUnit, *m_deleteSession, *m_abortSession, *m_openCampaign, *m_review, *m_delete;
};

} // namespace imulab::ui
