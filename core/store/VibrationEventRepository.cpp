#include "store/VibrationEventRepository.h"

#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/Sql.h"

#include <QJsonObject>

namespace imulab::store {

VibrationEventRepository::VibrationEventRepository(const Connection &connection, QString actor)
    : VibrationEventRepository(connection.db(), std::move(actor))
{
}

bool VibrationEventRepository::append(VibrationEventRow &row, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    row.loggedAt = nowUtc();
    Statement q(m_db, QStringLiteral("INSERT INTO vibration_events(step_id, utc, operator, axis, section, type, reason, level_db, "
                                     "text, corrects, logged_at) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({row.stepId, row.utc, row.operatorName, row.axis, row.section, row.type, row.reason, nullable(row.levelDb),
                 row.text, nullable(row.corrects), row.loggedAt}))
        return fail(error, q.error());
    row.id = q.query().lastInsertId().toLongLong();
    QJsonObject details{{QStringLiteral("step_id"), row.stepId}, {QStringLiteral("utc"), row.utc},
                        {QStringLiteral("axis"), row.axis},      {QStringLiteral("section"), row.section},
                        {QStringLiteral("type"), row.type},      {QStringLiteral("reason"), row.reason},
                        {QStringLiteral("text"), row.text}};
    if (row.levelDb)
        details.insert(QStringLiteral("level_db"), *row.levelDb);
    if (row.corrects)
        details.insert(QStringLiteral("corrects"), *row.corrects);
    return AuditLog(m_db, m_actor).append(QStringLiteral("create"), QStringLiteral("vibration_event"), row.id, details, error) &&
           tx.commit(error);
}

std::vector<VibrationEventRow> VibrationEventRepository::forStep(qint64 stepId, QString *error) const
{
    std::vector<VibrationEventRow> out;
    Statement q(m_db, QStringLiteral("SELECT id, step_id, utc, operator, axis, section, type, reason, level_db, text, corrects, "
                                     "logged_at FROM vibration_events WHERE step_id = ? ORDER BY id"));
    if (!q.exec({stepId})) {
        fail(error, q.error());
        return out;
    }
    while (q.next()) {
        VibrationEventRow r;
        r.id = q.value(0).toLongLong();
        r.stepId = q.value(1).toLongLong();
        r.utc = q.value(2).toString();
        r.operatorName = q.value(3).toString();
        r.axis = q.value(4).toString();
        r.section = q.value(5).toString();
        r.type = q.value(6).toString();
        r.reason = q.value(7).toString();
        if (!q.value(8).isNull())
            r.levelDb = q.value(8).toDouble();
        r.text = q.value(9).toString();
        if (!q.value(10).isNull())
            r.corrects = q.value(10).toLongLong();
        r.loggedAt = q.value(11).toString();
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace imulab::store
