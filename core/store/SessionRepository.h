#pragma once

#include "store/AuditLog.h"
#include "store/Entities.h"

#include <QSqlDatabase>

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
    /// Replaces the notes; audited with the text before and after (an unchanged text writes nothing).
    bool setNotes(qint64 sessionId, const QString &notes, QString *error) const;
    bool setStepNotes(qint64 stepId, const QString &notes, QString *error) const;
    /// Deletes the session, its steps and its recordings with their samples, in one transaction, audited
    /// with what it held. Refused while a recording is being written, and when a stored result belongs
    /// to the session or used one of its recordings: results are never deleted.
    bool remove(qint64 sessionId, QString *error) const;

private:
    bool loadSteps(Session &s, QString *error) const;
    /// Sets a session's or a step's status (its keyword) and stamps its times (`ends`: a final status);
    /// `missing` is the message when there is no such row.
    bool setStatusOf(const QString &table, const QString &entity, qint64 id, const QString &status, bool ends,
                     const QString &missing, QString *error) const;
    bool setNotesOf(const QString &table, const QString &entity, qint64 id, const QString &notes, QString *error) const;
    QSqlDatabase m_db;
    AuditLog m_audit;
};

} // namespace imulab::store
