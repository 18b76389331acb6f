#pragma once

#include "store/Entities.h"

#include <QSqlDatabase>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// The append-only record of every change: who, when, what. Repositories write it inside the same
/// transaction as the change, so a change and its audit entry exist together or not at all.
class AuditLog
{
public:
    AuditLog(const Connection &connection, QString actor);
    AuditLog(QSqlDatabase db, QString actor) : m_db(std::move(db)), m_actor(std::move(actor)) {}
    bool append(const QString &action, const QString &entity, std::optional<qint64> entityId,
                const QJsonObject &details, QString *error) const;
    /// Entries for one entity (or all of them when `entity` is empty), oldest first.
    [[nodiscard]] std::vector<AuditEntry> entries(const QString &entity = {}, std::optional<qint64> entityId = {},
                                                  QString *error = nullptr) const;
    [[nodiscard]] const QString &actor() const { return m_actor; }
    /// Replaces the notes of row `id` of `table` (sessions, steps, recordings), audited as an update
    /// of `entity` with the text before and after; the same text again writes nothing. The caller
    /// holds the transaction.
    bool replaceNotes(const QString &table, const QString &entity, qint64 id, const QString &notes, QString *error) const;

private:
    QSqlDatabase m_db;
    QString m_actor;
};

} // namespace imulab::store
