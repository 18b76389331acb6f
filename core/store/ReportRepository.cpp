#include "store/ReportRepository.h"

#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/Sql.h"

#include <QJsonObject>

namespace imulab::store {

ReportRepository::ReportRepository(const Connection &connection, QString actor) : m_db(connection.db()), m_actor(std::move(actor)) {}

bool ReportRepository::add(IssuedReport &r, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    r.createdAt = nowUtc();
    r.createdBy = m_actor;
    Statement q(m_db, QStringLiteral("INSERT INTO reports(session_id, sha256, bytes, pages, paper, file_name, software_version, created_at, "
                                     "created_by) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({r.sessionId, r.sha256, r.bytes, r.pages, r.paper, r.fileName, r.softwareVersion, r.createdAt, r.createdBy}))
        return fail(error, q.error());
    r.id = q.query().lastInsertId().toLongLong();
    const QJsonObject details{{QStringLiteral("session_id"), r.sessionId}, {QStringLiteral("sha256"), r.sha256},
                              {QStringLiteral("pages"), r.pages},          {QStringLiteral("file_name"), r.fileName}};
    return AuditLog(m_db, m_actor).append(QStringLiteral("create"), QStringLiteral("report"), r.id, details, error) && tx.commit(error);
}

std::vector<IssuedReport> ReportRepository::forSession(qint64 sessionId, QString *error) const
{
    return select(QStringLiteral("session_id"), sessionId, error);
}

std::vector<IssuedReport> ReportRepository::withHash(const QString &sha256, QString *error) const
{
    return select(QStringLiteral("sha256"), sha256.toLower(), error);
}

std::vector<IssuedReport> ReportRepository::select(const QString &where, const QVariant &value, QString *error) const
{
    std::vector<IssuedReport> out;
    // `where` is one of our own column names, never input.
    Statement q(m_db, QStringLiteral("SELECT id, session_id, sha256, bytes, pages, paper, file_name, software_version, created_at, created_by "
                                     "FROM reports WHERE %1 = ? ORDER BY id").arg(where));
    if (!q.exec({value})) {
        fail(error, q.error());
        return out;
    }
    while (q.next()) {
        IssuedReport r;
        r.id = q.value(0).toLongLong();
        r.sessionId = q.value(1).toLongLong();
        r.sha256 = q.value(2).toString();
        r.bytes = q.value(3).toLongLong();
        r.pages = q.value(4).toInt();
        r.paper = q.value(5).toString();
        r.fileName = q.value(6).toString();
        r.softwareVersion = q.value(7).toString();
        r.createdAt = q.value(8).toString();
        r.createdBy = q.value(9).toString();
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace imulab::store
