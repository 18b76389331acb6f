#include "store/SessionRepository.h"

#include "store/Database.h"

#include "store/Deletion.h"
#include "store/Keywords.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::SessionRepository", s); }

const QString kColumns =
    QStringLiteral("id, unit_id, operator, procedure, status, started_at, ended_at, notes, created_at, template");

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
    s.templateName = q.value(9).toString();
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
                                     "notes, created_at, template) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({session.unitId, session.operatorName, session.procedure, keyword(session.status),
                 nullableText(session.startedAt), nullableText(session.endedAt), session.notes, session.createdAt,
                 session.templateName})) {
        fail(error, q.error().contains(QLatin1String("FOREIGN KEY")) ? tr("no unit with id %1").arg(session.unitId)
                                                                     : q.error());
        return std::nullopt;
    }
    session.id = q.lastInsertId();
    Statement step(m_db, QStringLiteral("INSERT INTO steps(session_id, position, kind, status, started_at, ended_at, notes, "
                                        "parameters, operator, reason) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    for (auto &s : session.steps) {
        s.sessionId = session.id;
        if (!step.exec({s.sessionId, s.position, keyword(s.kind), keyword(s.status), nullableText(s.startedAt),
                        nullableText(s.endedAt), s.notes, toJson(s.parameters), s.operatorName, s.reason})) {
            fail(error, step.error());
            return std::nullopt;
        }
        s.id = step.lastInsertId();
    }
    const QJsonObject details{{QStringLiteral("unit_id"), session.unitId},
                              {QStringLiteral("operator"), session.operatorName},
                              {QStringLiteral("procedure"), session.procedure},
                              {QStringLiteral("template"), session.templateName},
                              {QStringLiteral("steps"), static_cast<qint64>(session.steps.size())}};
    if (!m_audit.append(QStringLiteral("create"), QStringLiteral("session"), session.id, details, error) ||
        !tx.commit(error))
        return std::nullopt;
    return session.id;
}

bool SessionRepository::loadSteps(Session &s, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id, session_id, position, kind, status, started_at, ended_at, notes, "
                                     "parameters, operator, reason, state FROM steps WHERE session_id = ? ORDER BY position"));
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
        st.parameters = fromJson(q.value(8).toString());
        st.operatorName = q.value(9).toString();
        st.reason = q.value(10).toString();
        st.state = fromJson(q.value(11).toString());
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
    return setStepStatus(stepId, status, {}, {}, error);
}

std::optional<Step> SessionRepository::stepById(qint64 stepId, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT session_id FROM steps WHERE id = ?"));
    if (!q.exec({stepId})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next()) {
        fail(error, tr("no step with id %1").arg(stepId));
        return std::nullopt;
    }
    Session s;
    s.id = q.value(0).toLongLong();
    if (!loadSteps(s, error))
        return std::nullopt;
    for (auto &st : s.steps)
        if (st.id == stepId)
            return st;
    fail(error, tr("no step with id %1").arg(stepId));
    return std::nullopt;
}

bool SessionRepository::setStepStatus(qint64 stepId, StepStatus status, const QString &reason, const QString &operatorName,
                                      QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    const auto before = stepById(stepId, error);
    if (!before)
        return false;
    const QString now = nowUtc();
    // Running again after an end is a redo: a new start, no end yet. The old start and end stay in the
    // audit log, as do the recordings and results of the earlier run.
    const bool restart = status == StepStatus::Running && isEnd(before->status);
    Statement q(m_db, QStringLiteral("UPDATE steps SET status = ?, "
                                     "started_at = CASE WHEN ? OR (? AND started_at IS NULL) THEN ? ELSE started_at END, "
                                     "ended_at = CASE WHEN ? THEN ? WHEN ? THEN NULL ELSE ended_at END, "
                                     "reason = CASE WHEN ? = '' THEN reason ELSE ? END, "
                                     "operator = CASE WHEN ? = '' THEN operator ELSE ? END WHERE id = ?"));
    const bool running = status == StepStatus::Running;
    if (!q.exec({keyword(status), restart, running, now, isEnd(status), now, restart, reason, reason, operatorName,
                 operatorName, stepId}))
        return fail(error, q.error());
    QJsonObject details{{QStringLiteral("status"), keyword(status)}, {QStringLiteral("from"), keyword(before->status)}};
    if (!reason.isEmpty())
        details.insert(QStringLiteral("reason"), reason);
    if (!operatorName.isEmpty())
        details.insert(QStringLiteral("operator"), operatorName);
    return m_audit.append(QStringLiteral("status"), QStringLiteral("step"), stepId, details, error) && tx.commit(error);
}

bool SessionRepository::setStepParameters(qint64 stepId, const QJsonObject &parameters, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    const auto before = stepById(stepId, error);
    if (!before)
        return false;
    if (before->status != StepStatus::Pending)
        return fail(error, tr("step %1 has started (%2): its parameters are what it ran with and stay")
                               .arg(stepId)
                               .arg(keyword(before->status)));
    if (before->parameters == parameters)
        return tx.commit(error);
    Statement q(m_db, QStringLiteral("UPDATE steps SET parameters = ? WHERE id = ?"));
    if (!q.exec({toJson(parameters), stepId}))
        return fail(error, q.error());
    return m_audit.append(QStringLiteral("parameters"), QStringLiteral("step"), stepId,
                          {{QStringLiteral("before"), before->parameters}, {QStringLiteral("after"), parameters}}, error) &&
           tx.commit(error);
}

bool SessionRepository::setStepState(qint64 stepId, const QJsonObject &state, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    Statement q(m_db, QStringLiteral("UPDATE steps SET state = ? WHERE id = ?"));
    if (!q.exec({toJson(state), stepId}))
        return fail(error, q.error());
    if (q.rowsAffected() != 1)
        return fail(error, tr("no step with id %1").arg(stepId));
    return m_audit.append(QStringLiteral("state"), QStringLiteral("step"), stepId, state, error) && tx.commit(error);
}

bool SessionRepository::reorderSteps(qint64 sessionId, const std::vector<qint64> &order, QString *error) const
{
    // Positions are unique within a session: park them out of the way, then number them 1, 2, …
    Statement park(m_db, QStringLiteral("UPDATE steps SET position = -position WHERE session_id = ?"));
    if (!park.exec({sessionId}))
        return fail(error, park.error());
    Statement number(m_db, QStringLiteral("UPDATE steps SET position = ? WHERE id = ? AND session_id = ?"));
    int position = 1;
    for (qint64 id : order)
        if (!number.exec({position++, id, sessionId}))
            return fail(error, number.error());
    return true;
}

bool SessionRepository::editPendingSteps(qint64 sessionId, const std::function<bool(std::vector<Step> &, QString *)> &edit,
                                         const QString &action, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    Session s;
    s.id = sessionId;
    if (!loadSteps(s, error))
        return false;
    std::vector<Step> steps = s.steps;
    if (!edit(steps, error))
        return false;
    // What moved, was added or was removed must not have started: compare the started prefix.
    auto started = [](const std::vector<Step> &v) {
        std::vector<qint64> ids;
        for (const auto &st : v)
            if (st.status != StepStatus::Pending)
                ids.push_back(st.id);
        return ids;
    };
    std::size_t firstChange = 0;
    while (firstChange < steps.size() && firstChange < s.steps.size() && steps[firstChange].id == s.steps[firstChange].id)
        ++firstChange;
    for (std::size_t i = firstChange; i < s.steps.size(); ++i)
        if (s.steps[i].status != StepStatus::Pending)
            return fail(error, tr("step %1 (%2) has started: steps can be added, removed or moved only among those that "
                                  "have not")
                                   .arg(s.steps[i].position)
                                   .arg(keyword(s.steps[i].kind)));
    if (started(steps) != started(s.steps))
        return fail(error, tr("a step that has started cannot be removed or moved"));
    Statement insert(m_db, QStringLiteral("INSERT INTO steps(session_id, position, kind, status, parameters) "
                                          "VALUES(?, ?, ?, 'pending', ?)"));
    QJsonArray kinds;
    for (auto &st : steps) {
        if (st.id == 0) {
            if (!insert.exec({sessionId, -1000000 - int(kinds.size()), keyword(st.kind), toJson(st.parameters)}))
                return fail(error, insert.error());
            st.id = insert.lastInsertId();
            st.sessionId = sessionId;
        }
        kinds.append(keyword(st.kind));
    }
    for (const auto &old : s.steps)
        if (std::none_of(steps.begin(), steps.end(), [&](const Step &st) { return st.id == old.id; })) {
            Statement linked(m_db, QStringLiteral("SELECT (SELECT COUNT(*) FROM recordings WHERE step_id = ?) + "
                                                  "(SELECT COUNT(*) FROM results WHERE step_id = ?)"));
            if (!linked.exec({old.id, old.id}) || !linked.next())
                return fail(error, linked.error());
            if (linked.value(0).toLongLong() > 0)
                return fail(error, tr("step %1 holds recordings or results and stays").arg(old.position));
            Statement drop(m_db, QStringLiteral("DELETE FROM steps WHERE id = ?"));
            if (!drop.exec({old.id}))
                return fail(error, drop.error());
        }
    std::vector<qint64> order;
    for (const auto &st : steps)
        order.push_back(st.id);
    return reorderSteps(sessionId, order, error) &&
           m_audit.append(action, QStringLiteral("session"), sessionId, {{QStringLiteral("steps"), kinds}}, error) &&
           tx.commit(error);
}

std::optional<qint64> SessionRepository::insertStep(qint64 sessionId, int position, StepKind kind,
                                                    const QJsonObject &parameters, QString *error) const
{
    qint64 id = 0;
    const bool ok = editPendingSteps(
        sessionId,
        [&](std::vector<Step> &steps, QString *e) {
            if (position < 1 || position > int(steps.size()) + 1)
                return fail(e, tr("position %1 is outside 1…%2").arg(position).arg(steps.size() + 1));
            Step st;
            st.kind = kind;
            st.parameters = parameters;
            steps.insert(steps.begin() + (position - 1), st);
            return true;
        },
        QStringLiteral("add_step"), error);
    if (!ok)
        return std::nullopt;
    const auto s = byId(sessionId, error);
    if (s && position <= int(s->steps.size()))
        id = s->steps[std::size_t(position - 1)].id;
    return id;
}

bool SessionRepository::removeStep(qint64 sessionId, int position, QString *error) const
{
    return editPendingSteps(
        sessionId,
        [&](std::vector<Step> &steps, QString *e) {
            if (position < 1 || position > int(steps.size()))
                return fail(e, tr("session %1 has no step %2").arg(sessionId).arg(position));
            steps.erase(steps.begin() + (position - 1));
            return true;
        },
        QStringLiteral("remove_step"), error);
}

bool SessionRepository::moveStep(qint64 sessionId, int from, int to, QString *error) const
{
    return editPendingSteps(
        sessionId,
        [&](std::vector<Step> &steps, QString *e) {
            const int n = int(steps.size());
            if (from < 1 || from > n || to < 1 || to > n)
                return fail(e, tr("steps are numbered 1…%1").arg(n));
            const Step st = steps[std::size_t(from - 1)];
            steps.erase(steps.begin() + (from - 1));
            steps.insert(steps.begin() + (to - 1), st);
            return true;
        },
        QStringLiteral("move_step"), error);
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
    Statement reports(m_db, QStringLiteral("SELECT COUNT(*) FROM reports WHERE session_id = ?"));
    if (!reports.exec({sessionId}) || !reports.next())
        return fail(error, reports.error());
    if (reports.value(0).toLongLong() > 0)
        return fail(error, tr("session %1 has issued reports; an issued report and what it shows are kept, so the session stays: "
                              "mark it aborted instead")
                               .arg(sessionId));
    if (!deletion.writing().empty())
        return fail(error, tr("session %1 has a recording still being written (%2); stop it first")
                               .arg(sessionId)
                               .arg(Deletion::idList(deletion.writing())));
    return deletion.execute(m_audit, {}, error) && tx.commit(error);
}

} // namespace imulab::store
