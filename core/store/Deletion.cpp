#include "store/Deletion.h"

#include "store/Database.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QStringList>

namespace imulab::store {

namespace {

// The sets a root holds, as CTEs over one bound id: u (units), s (sessions), st (steps), r (recordings).
// A recording belongs to a session by session_id or through one of its steps, and to a unit by unit_id
// or through one of its sessions, so no row is left pointing at a deleted one.
QString scope(Deletion::Root root)
{
    const QString none = QStringLiteral("SELECT NULL WHERE 0");
    QString u = none, s = none, st, r;
    switch (root) {
    case Deletion::Root::Unit:
        u = QStringLiteral("SELECT v FROM k");
        s = QStringLiteral("SELECT id FROM sessions WHERE unit_id IN (SELECT id FROM u)");
        break;
    case Deletion::Root::Session:
        s = QStringLiteral("SELECT id FROM sessions WHERE id IN (SELECT v FROM k)");
        break;
    case Deletion::Root::Recording:
        break;
    }
    st = QStringLiteral("SELECT id FROM steps WHERE session_id IN (SELECT id FROM s)");
    r = root == Deletion::Root::Recording
            ? QStringLiteral("SELECT id FROM recordings WHERE id IN (SELECT v FROM k)")
            : QStringLiteral("SELECT id FROM recordings WHERE unit_id IN (SELECT id FROM u) OR "
                             "session_id IN (SELECT id FROM s) OR step_id IN (SELECT id FROM st)");
    return QStringLiteral("WITH k(v) AS (SELECT ?), u(id) AS (%1), s(id) AS (%2), st(id) AS (%3), r(id) AS (%4) ")
        .arg(u, s, st, r);
}

QString entityOf(Deletion::Root root)
{
    switch (root) {
    case Deletion::Root::Unit: return QStringLiteral("unit");
    case Deletion::Root::Session: return QStringLiteral("session");
    case Deletion::Root::Recording: return QStringLiteral("recording");
    }
    return {};
}

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::Deletion", s); }

QJsonValue orNull(const QVariant &v) { return v.isNull() ? QJsonValue() : QJsonValue::fromVariant(v); }

void merge(QJsonObject &into, const QJsonObject &from)
{
    for (auto it = from.begin(); it != from.end(); ++it)
        into.insert(it.key(), it.value());
}

} // namespace

Deletion::Deletion(const QSqlDatabase &db, Root root, qint64 id) : m_db(db), m_root(root), m_id(id)
{
    const QString with = scope(root);
    (void)(ids(with + QStringLiteral("SELECT id FROM s ORDER BY id"), m_sessions) &&
           ids(with + QStringLiteral("SELECT id FROM r ORDER BY id"), m_recordings) &&
           ids(with + QStringLiteral("SELECT id FROM results WHERE unit_id IN (SELECT id FROM u) OR "
                                     "session_id IN (SELECT id FROM s) OR step_id IN (SELECT id FROM st) OR "
                                     "id IN (SELECT result_id FROM result_inputs WHERE recording_id IN (SELECT id FROM r)) "
                                     "ORDER BY id"),
               m_results) &&
           ids(with + QStringLiteral("SELECT id FROM recordings WHERE status = 'recording' AND id IN (SELECT id FROM r) "
                                     "ORDER BY id"),
               m_writing));
}

bool Deletion::ids(const QString &select, std::vector<qint64> &out)
{
    Statement q(m_db, select);
    if (!q.exec({m_id}))
        return fail(&m_error, q.error());
    while (q.next())
        out.push_back(q.value(0).toLongLong());
    return true;
}

QString Deletion::idList(const std::vector<qint64> &ids)
{
    QStringList parts;
    for (qint64 id : ids)
        parts << QStringLiteral("#%1").arg(id);
    return parts.join(QStringLiteral(", "));
}

bool Deletion::appendFor(const AuditLog &audit, const QString &entity, qint64 id, QJsonObject details, QString *error) const
{
    // Each deleted row keeps its own entry, so the history of a recording or session is found by its id.
    details.insert(QStringLiteral("deleted_with"), QJsonObject{{QStringLiteral("entity"), entityOf(m_root)},
                                                               {QStringLiteral("id"), m_id}});
    return audit.append(QStringLiteral("delete"), entity, id, details, error);
}

bool Deletion::eraseRecording(qint64 id, const AuditLog &audit, QJsonObject *description, QString *error) const
{
    Statement row(m_db, QStringLiteral("SELECT unit_id, session_id, step_id, status, started_at, sample_count, "
                                       "content_hash, notes FROM recordings WHERE id = ?"));
    if (!row.exec({id}))
        return fail(error, row.error());
    if (!row.next())
        return fail(error, tr("recording %1 vanished during its deletion").arg(id));
    *description = {{QStringLiteral("unit_id"), row.value(0).toLongLong()},
                    {QStringLiteral("session_id"), orNull(row.value(1))},
                    {QStringLiteral("step_id"), orNull(row.value(2))},
                    {QStringLiteral("status"), row.value(3).toString()},
                    {QStringLiteral("started_at"), row.value(4).toString()},
                    {QStringLiteral("samples"), row.value(5).toLongLong()},
                    {QStringLiteral("content_hash"), row.value(6).toString()},
                    {QStringLiteral("notes"), row.value(7).toString()}};
    row.query().finish();
    for (const char *table : {"segments", "overview", "chunks", "recording_channels"}) {
        Statement q(m_db, QStringLiteral("DELETE FROM %1 WHERE recording_id = ?").arg(QLatin1String(table)));
        if (!q.exec({id}))
            return fail(error, q.error());
    }
    Statement q(m_db, QStringLiteral("DELETE FROM recordings WHERE id = ?"));
    if (!q.exec({id}))
        return fail(error, q.error());
    return m_root == Root::Recording || appendFor(audit, QStringLiteral("recording"), id, *description, error);
}

bool Deletion::eraseSession(qint64 id, const AuditLog &audit, QJsonObject *description, QString *error) const
{
    Statement row(m_db, QStringLiteral("SELECT unit_id, operator, procedure, status, started_at, ended_at, notes "
                                       "FROM sessions WHERE id = ?"));
    if (!row.exec({id}))
        return fail(error, row.error());
    if (!row.next())
        return fail(error, tr("session %1 vanished during its deletion").arg(id));
    *description = {{QStringLiteral("unit_id"), row.value(0).toLongLong()},
                    {QStringLiteral("operator"), row.value(1).toString()},
                    {QStringLiteral("procedure"), row.value(2).toString()},
                    {QStringLiteral("status"), row.value(3).toString()},
                    {QStringLiteral("started_at"), orNull(row.value(4))},
                    {QStringLiteral("ended_at"), orNull(row.value(5))},
                    {QStringLiteral("notes"), row.value(6).toString()}};
    row.query().finish();
    Statement steps(m_db, QStringLiteral("SELECT id, position, kind, status, notes FROM steps WHERE session_id = ? "
                                         "ORDER BY position"));
    if (!steps.exec({id}))
        return fail(error, steps.error());
    QJsonArray list;
    while (steps.next())
        list.append(QJsonObject{{QStringLiteral("id"), steps.value(0).toLongLong()},
                                {QStringLiteral("position"), steps.value(1).toInt()},
                                {QStringLiteral("kind"), steps.value(2).toString()},
                                {QStringLiteral("status"), steps.value(3).toString()},
                                {QStringLiteral("notes"), steps.value(4).toString()}});
    description->insert(QStringLiteral("steps"), list);
    for (const QString &sql : {QStringLiteral("DELETE FROM steps WHERE session_id = ?"),
                               QStringLiteral("DELETE FROM sessions WHERE id = ?")}) {
        Statement q(m_db, sql);
        if (!q.exec({id}))
            return fail(error, q.error());
    }
    return m_root == Root::Session || appendFor(audit, QStringLiteral("session"), id, *description, error);
}

bool Deletion::execute(const AuditLog &audit, QJsonObject rootDetails, QString *error) const
{
    if (!m_error.isEmpty())
        return fail(error, m_error);
    // Recordings first: they point at steps, sessions and units.
    QJsonArray recordings;
    qint64 samples = 0;
    for (qint64 id : m_recordings) {
        QJsonObject d;
        if (!eraseRecording(id, audit, &d, error))
            return false;
        samples += d.value(QStringLiteral("samples")).toInteger();
        recordings.append(id);
        if (m_root == Root::Recording)
            merge(rootDetails, d);
    }
    QJsonArray sessions;
    for (qint64 id : m_sessions) {
        QJsonObject d;
        if (!eraseSession(id, audit, &d, error))
            return false;
        sessions.append(id);
        if (m_root == Root::Session)
            merge(rootDetails, d);
    }
    if (m_root == Root::Unit) {
        Statement q(m_db, QStringLiteral("DELETE FROM units WHERE id = ?"));
        if (!q.exec({m_id}))
            return fail(error, q.error());
        rootDetails.insert(QStringLiteral("sessions"), sessions);
    }
    if (m_root != Root::Recording) {
        rootDetails.insert(QStringLiteral("recordings"), recordings);
        rootDetails.insert(QStringLiteral("samples"), samples);
    }
    qCInfo(lcStore) << "deleting" << entityOf(m_root) << m_id << "with" << m_sessions.size() << "sessions,"
                    << m_recordings.size() << "recordings," << samples << "samples";
    return audit.append(QStringLiteral("delete"), entityOf(m_root), m_id, rootDetails, error);
}

} // namespace imulab::store
