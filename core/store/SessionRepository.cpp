#include "store/SessionRepository.h"

#include "store/Database.h"

#include "store/Deletion.h"
#include "store/Keywords.h"
#include "store/Sql.h"

#include <QCoreApplication>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::SessionRepository", s); }

const QString kColumns =
    QStringLiteral("id, unit_id, operator, procedure, status, started_at, ended_at, notes, created_at");

std::optional<Session> fromRow(const Statement &q, QString *error)
{
    Session s;
    s.id = q.value(0).toLongLong();
    s.unitId = q.value(1).toLongLong();
    s.operatorName = q.value(2).toString();
    s.procedure = q.value(3).toString();
    const auto status =
        keywordFromDatabase<SessionStatus>(q.value(4).toString(), tr("the status of session %1").arg(s.id), error);
    if (!status)
        return std::nullopt;
    s.status = *status;
    s.startedAt = q.value(5).toString();
    s.endedAt = q.value(6).toString();
    s.notes = q.value(7).toString();
    s.createdAt = q.value(8).toString();
    return s;
}

bool isEnd(SessionStatus s) { return s == SessionStatus::Complete || s == SessionStatus::Aborted; }
bool isEnd(StepStatus s) { return s == StepStatus::Done || s == StepStatus::Failed || s == StepStatus::Skipped; }

} // namespace

SessionRepository::SessionRepository(const Connection &connection, QString actor)
    : SessionRepository(connection.db(), std::move(actor))
{
}

std::optional<qint64> SessionRepository::add(Session &session, QString *error) const
{
    if (session.steps.empty())
        session.steps = Session::paperSteps();
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    session.createdAt = nowUtc();
    Statement q(m_db, QStringLiteral("INSERT INTO sessions(unit_id, operator, procedure, status, started_at, ended_at, "
                                     "notes, created_at) VALUES(?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({session.unitId, session.operatorName, session.procedure, keyword(session.status),
                 nullableText(session.startedAt), nullableText(session.endedAt), session.notes, session.createdAt})) {
        fail(error, q.error().contains(QLatin1String("FOREIGN KEY")) ? tr("no unit with id %1").arg(session.unitId)
                                                                     : q.error());
        return std::nullopt;
    }
    session.id = q.lastInsertId();
    Statement step(m_db, QStringLiteral("INSERT INTO steps(session_id, position, kind, status, started_at, ended_at, notes) "
                                        "VALUES(?, ?, ?, ?, ?, ?, ?)"));
    for (auto &s : session.steps) {
        s.sessionId = session.id;
        if (!step.exec({s.sessionId, s.position, keyword(s.kind), keyword(s.status), nullableText(s.startedAt),
                        nullableText(s.endedAt),
                        s.notes})) {
            fail(error, step.error());
            return std::nullopt;
        }
        s.id = step.lastInsertId();
    }
    const QJsonObject details{{QStringLiteral("unit_id"), session.unitId},
                              {QStringLiteral("operator"), session.operatorName},
                              {QStringLiteral("procedure"), session.procedure},
                              {QStringLiteral("steps"), static_cast<qint64>(session.steps.size())}};
    if (!m_audit.append(QStringLiteral("create"), QStringLiteral("session"), session.id, details, error) ||
        !tx.commit(error))
        return std::nullopt;
    return session.id;
}

bool SessionRepository::loadSteps(Session &s, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id, session_id, position, kind, status, started_at, ended_at, notes "
                                     "FROM steps WHERE session_id = ? ORDER BY position"));
    if (!q.exec({s.id}))
        return fail(error, q.error());
    s.steps.clear();
    while (q.next()) {
        Step st;
        st.id = q.value(0).toLongLong();
        st.sessionId = q.value(1).toLongLong();
        st.position = q.value(2).toInt();
        const QString what = QString::number(st.id);
        const auto kind = keywordFromDatabase<StepKind>(q.value(3).toString(), tr("the kind of step %1").arg(what), error);
        const auto status =
            kind ? keywordFromDatabase<StepStatus>(q.value(4).toString(), tr("the status of step %1").arg(what), error)
                 : std::nullopt;
        if (!status)
            return false;
        st.kind = *kind;
        st.status = *status;
        st.startedAt = q.value(5).toString();
        st.endedAt = q.value(6).toString();
        st.notes = q.value(7).toString();
        s.steps.push_back(std::move(st));
    }
    return true;
}

std::optional<Session> SessionRepository::byId(qint64 id, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM sessions WHERE id = ?").arg(kColumns));
    if (!q.exec({id})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next())
        return std::nullopt;
    auto s = fromRow(q, error);
    if (!s || !loadSteps(*s, error))
        return std::nullopt;
    return s;
}

std::vector<Session> SessionRepository::list(const SessionFilter &f, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM sessions WHERE (? IS NULL OR unit_id = ?) AND (? IS NULL OR status = ?) "
                                     "ORDER BY id").arg(kColumns));
    std::vector<Session> out;
    const QVariant status = f.status ? QVariant(keyword(*f.status)) : QVariant();
    if (!q.exec({nullable(f.unitId), nullable(f.unitId), status, status})) {
        fail(error, q.error());
        return out;
    }
    while (q.next()) {
        auto s = fromRow(q, error);
        if (!s)
            return {};
        out.push_back(std::move(*s));
    }
    for (auto &s : out)
        if (!loadSteps(s, error))
            return {};
    return out;
}

bool SessionRepository::setStatus(qint64 sessionId, SessionStatus status, QString *error) const
{
    return setStatusOf(QStringLiteral("sessions"), QStringLiteral("session"), sessionId, keyword(status), isEnd(status),
                       tr("no session with id %1").arg(sessionId), error);
}

bool SessionRepository::setStepStatus(qint64 stepId, StepStatus status, QString *error) const
{
    return setStatusOf(QStringLiteral("steps"), QStringLiteral("step"), stepId, keyword(status), isEnd(status),
                       tr("no step with id %1").arg(stepId), error);
}

bool SessionRepository::setStatusOf(const QString &table, const QString &entity, qint64 id, const QString &status,
                                    bool ends, const QString &missing, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    const QString now = nowUtc();
    // The table is one of our own two names, never input.
    Statement q(m_db, QStringLiteral("UPDATE %1 SET status = ?, "
                                     "started_at = CASE WHEN ? = 'running' AND started_at IS NULL THEN ? ELSE started_at END, "
                                     "ended_at = CASE WHEN ? THEN ? ELSE ended_at END WHERE id = ?").arg(table));
    if (!q.exec({status, status, now, ends, now, id}))
        return fail(error, q.error());
    if (q.rowsAffected() != 1)
        return fail(error, missing);
    return m_audit.append(QStringLiteral("status"), entity, id, {{QStringLiteral("status"), status}}, error) &&
           tx.commit(error);
}

bool SessionRepository::setNotes(qint64 sessionId, const QString &notes, QString *error) const
{
    return setNotesOf(QStringLiteral("sessions"), QStringLiteral("session"), sessionId, notes, error);
}

bool SessionRepository::setStepNotes(qint64 stepId, const QString &notes, QString *error) const
{
    return setNotesOf(QStringLiteral("steps"), QStringLiteral("step"), stepId, notes, error);
}

bool SessionRepository::setNotesOf(const QString &table, const QString &entity, qint64 id, const QString &notes,
                                   QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    return m_audit.replaceNotes(table, entity, id, notes, error) && tx.commit(error);
}

bool SessionRepository::remove(qint64 sessionId, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    QString e;
    if (!byId(sessionId, &e))
        return fail(error, e.isEmpty() ? tr("no session with id %1").arg(sessionId) : e);
    const Deletion deletion(m_db, Deletion::Root::Session, sessionId);
    if (!deletion.error().isEmpty())
        return fail(error, deletion.error());
    if (!deletion.results().empty())
        return fail(error, QCoreApplication::translate("imulab::store::SessionRepository",
                                                       "session %1 holds %n stored result(s) (%2); results are never "
                                                       "deleted, so the session stays: mark it aborted instead",
                                                       nullptr, int(deletion.results().size()))
                               .arg(sessionId)
                               .arg(Deletion::idList(deletion.results())));
    if (!deletion.writing().empty())
        return fail(error, tr("session %1 has a recording still being written (%2); stop it first")
                               .arg(sessionId)
                               .arg(Deletion::idList(deletion.writing())));
    return deletion.execute(m_audit, {}, error) && tx.commit(error);
}

} // namespace imulab::store
