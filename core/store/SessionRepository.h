#pragma once

#include "store/AuditLog.h"
#include "store/Entities.h"

#include <QSqlDatabase>

#include <functional>
#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

struct SessionFilter
{
    std::optional<qint64> unitId;
    std::optional<SessionStatus> status; ///< none: any
};

/// Test sessions and their ordered steps. Status changes stamp the start and end times and are audited;
/// so are notes (with the text before and after) and deletions.
class SessionRepository
{
public:
    SessionRepository(const Connection &connection, QString actor);
    /// On a connection the store's own code holds (a transfer's other file, recovery during open).
    SessionRepository(QSqlDatabase db, QString actor) : m_db(db), m_audit(db, std::move(actor)) {}
    /// Inserts the session and its steps (the paper's when `session.steps` is empty) in one transaction.
    std::optional<qint64> add(Session &session, QString *error) const;
    [[nodiscard]] std::optional<Session> byId(qint64 id, QString *error = nullptr) const;
    [[nodiscard]] std::vector<Session> list(const SessionFilter &filter, QString *error = nullptr) const;
    /// planned → running stamps started_at; complete/aborted stamp ended_at.
    bool setStatus(qint64 sessionId, SessionStatus status, QString *error) const;
    /// pending → running stamps started_at; done/failed/skipped stamp ended_at.
    bool setStepStatus(qint64 stepId, StepStatus status, QString *error) const;
    /// The same, noting who and why (a skip, a redo, an order exception): both kept on the step when
    /// given and in the audit entry. Running a step that had ended is a redo: a new start, no end.
    bool setStepStatus(qint64 stepId, StepStatus status, const QString &reason, const QString &operatorName,
                       QString *error) const;
    [[nodiscard]] std::optional<Step> stepById(qint64 stepId, QString *error = nullptr) const;
    /// Replaces a pending step's parameters (audited, before and after); refused once it has started.
    bool setStepParameters(qint64 stepId, const QJsonObject &parameters, QString *error) const;
    /// Records what a running step has done so far (audited: each update is an entry).
    bool setStepState(qint64 stepId, const QJsonObject &state, QString *error) const;
    /// A custom campaign: adds a pending step at `position` (from 1), removes one, moves one; only among
    /// steps that have not started, and never a step holding recordings or results. Audited.
    std::optional<qint64> insertStep(qint64 sessionId, int position, StepKind kind, const QJsonObject &parameters,
                                     QString *error) const;
    bool removeStep(qint64 sessionId, int position, QString *error) const;
    bool moveStep(qint64 sessionId, int from, int to, QString *error) const;
    /// Replaces the notes; audited with the text before and after (an unchanged text writes nothing).
    bool setNotes(qint64 sessionId, const QString &notes, QString *error) const;
    bool setStepNotes(qint64 stepId, const QString &notes, QString *error) const;
    /// Deletes the session, its steps and its recordings with their samples, in one transaction, audited
    /// with what it held. Refused while a recording is being written, and when a stored result belongs
    /// to the session or used one of its recordings: results are never deleted.
    bool remove(qint64 sessionId, QString *error) const;

private:
    bool loadSteps(Session &s, QString *error) const;
    bool reorderSteps(qint64 sessionId, const std::vector<qint64> &order, QString *error) const;
    /// Applies `edit` to the session's steps in one transaction, checking that only pending steps changed.
    bool editPendingSteps(qint64 sessionId, const std::function<bool(std::vector<Step> &, QString *)> &edit,
                          const QString &action, QString *error) const;
    /// Sets a session's or a step's status (its keyword) and stamps its times (`ends`: a final status);
    /// `missing` is the message when there is no such row.
    bool setStatusOf(const QString &table, const QString &entity, qint64 id, const QString &status, bool ends,
                     const QString &missing, QString *error) const;
    bool setNotesOf(const QString &table, const QString &entity, qint64 id, const QString &notes, QString *error) const;
    QSqlDatabase m_db;
    AuditLog m_audit;
};

} // namespace imulab::store
