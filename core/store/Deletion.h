#pragma once

#include "store/AuditLog.h"

#include <QJsonObject>
#include <QSqlDatabase>

#include <vector>

namespace imulab::store {

/// Deleting a unit, a session or a recording with everything that hangs off it, for the repositories.
/// The schema declares no ON DELETE actions, so the children are deleted first, explicitly. Construct
/// it inside the deleting transaction: what is checked is then what is deleted.
class Deletion
{
public:
    enum class Root { Unit, Session, Recording };
    /// Gathers what `id` holds; a failed query shows in error().
    Deletion(const QSqlDatabase &db, Root root, qint64 id);

    [[nodiscard]] const QString &error() const { return m_error; }
    [[nodiscard]] const std::vector<qint64> &sessions() const { return m_sessions; }
    [[nodiscard]] const std::vector<qint64> &recordings() const { return m_recordings; }
    /// Stored results that refer to the root or to anything it holds: they make the deletion impossible,
    /// since results and their inputs are never deleted.
    [[nodiscard]] const std::vector<qint64> &results() const { return m_results; }
    /// Recordings a writer still has open.
    [[nodiscard]] const std::vector<qint64> &writing() const { return m_writing; }

    /// Deletes it all, children first, and audits it: a "delete" entry for each recording and session that
    /// goes with the root (naming it), then the root's own with `rootDetails` and a summary of what it held.
    /// The caller has checked results() and writing() and commits the transaction.
    bool execute(const AuditLog &audit, QJsonObject rootDetails, QString *error) const;

    /// "#3, #4, #9", for messages.
    static QString idList(const std::vector<qint64> &ids);

private:
    bool ids(const QString &select, std::vector<qint64> &out);
    bool eraseRecording(qint64 id, const AuditLog &audit, QJsonObject *description, QString *error) const;
    bool eraseSession(qint64 id, const AuditLog &audit, QJsonObject *description, QString *error) const;
    bool appendFor(const AuditLog &audit, const QString &entity, qint64 id, QJsonObject details, QString *error) const;

    QSqlDatabase m_db;
    Root m_root;
    qint64 m_id;
    QString m_error;
    std::vector<qint64> m_sessions, m_steps, m_recordings, m_results, m_writing;
};

} // namespace imulab::store
