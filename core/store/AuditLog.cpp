#include "store/AuditLog.h"

#include "store/Database.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QJsonObject>

namespace imulab::store {

AuditLog::AuditLog(const Connection &connection, QString actor) : AuditLog(connection.db(), std::move(actor)) {}

bool AuditLog::append(const QString &action, const QString &entity, std::optional<qint64> entityId,
                      const QJsonObject &details, QString *error) const
{
    Statement q(m_db, QStringLiteral("INSERT INTO audit_log(at, actor, action, entity, entity_id, details) "
                                     "VALUES(?, ?, ?, ?, ?, ?)"));
    if (!q.exec({nowUtc(), m_actor, action, entity, nullable(entityId), toJson(details)}))
        return fail(error, q.error());
    return true;
}

std::vector<AuditEntry> AuditLog::entries(const QString &entity, std::optional<qint64> entityId, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id, at, actor, action, entity, entity_id, details FROM audit_log "
                                     "WHERE (? IS NULL OR entity = ?) AND (? IS NULL OR entity_id = ?) ORDER BY id"));
    std::vector<AuditEntry> out;
    if (!q.exec({nullableText(entity), nullableText(entity), nullable(entityId), nullable(entityId)})) {
        fail(error, q.error());
        return out;
    }
    while (q.next())
        out.push_back({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString(),
                       q.value(4).toString(), optionalId(q.value(5)), fromJson(q.value(6).toString())});
    return out;
}

bool AuditLog::replaceNotes(const QString &table, const QString &entity, qint64 id, const QString &notes, QString *error) const
{
    Statement before(m_db, QStringLiteral("SELECT notes FROM %1 WHERE id = ?").arg(table));
    if (!before.exec({id}))
        return fail(error, before.error());
    if (!before.next())
        return fail(error, QCoreApplication::translate("imulab::store::AuditLog", "no %1 with id %2").arg(entity).arg(id));
    const QString old = before.value(0).toString();
    before.query().finish();
    if (old == notes) // saving the same text again is not a change worth an audit entry
        return true;
    Statement q(m_db, QStringLiteral("UPDATE %1 SET notes = ? WHERE id = ?").arg(table));
    if (!q.exec({notes, id}))
        return fail(error, q.error());
    const QJsonObject details{{QStringLiteral("before"), QJsonObject{{QStringLiteral("notes"), old}}},
                              {QStringLiteral("after"), QJsonObject{{QStringLiteral("notes"), notes}}}};
    return append(QStringLiteral("update"), entity, id, details, error);
}

} // namespace imulab::store
