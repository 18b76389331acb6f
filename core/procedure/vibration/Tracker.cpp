#include "procedure/vibration/Tracker.h"

#include "store/Database.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/VibrationEventRepository.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace imulab::procedure::vibration {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::vibration::Tracker", s); }

bool failWith(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return false;
}

Event fromRow(const store::VibrationEventRow &r)
{
    Event e;
    e.id = r.id;
    e.utc = QDateTime::fromString(r.utc, Qt::ISODateWithMs).toUTC();
    e.operatorName = r.operatorName;
    e.axis = parseAxis(r.axis).value_or(Axis::X);
    e.section = parseSection(r.section).value_or(SectionKind::Functional1);
    e.type = parseEventType(r.type).value_or(EventType::Note);
    e.reason = parseReason(r.reason).value_or(Reason::None);
    e.levelDb = r.levelDb;
    e.text = r.text;
    e.corrects = r.corrects;
    return e;
}

} // namespace

std::optional<Plan> planOfStep(const QJsonObject &parameters, QString *error)
{
    const QJsonArray sections = parameters.value(QStringLiteral("sections")).toArray();
    QJsonArray list;
    QStringList functionalSeen;
    for (const auto &v : sections) {
        const QJsonObject s = v.toObject();
        const QString axis = s.value(QStringLiteral("axis")).toString();
        QString kind = s.value(QStringLiteral("kind")).toString();
        if (kind == QLatin1String("functional")) {
            kind = functionalSeen.contains(axis) ? QStringLiteral("functional-2") : QStringLiteral("functional-1");
            functionalSeen << axis;
        }
        list.append(QJsonObject{{QStringLiteral("axis"), axis},
                                {QStringLiteral("section"), kind},
                                {QStringLiteral("planned_s"), s.value(QStringLiteral("duration_s"))},
                                {QStringLiteral("profile"), parameters.value(QStringLiteral("profile"))}});
    }
    return Plan::fromJson({{QStringLiteral("sections"), list}, {QStringLiteral("axis_mapping"), parameters.value(QStringLiteral("axis_mapping"))}},
                          error);
}

std::optional<Tracker> Tracker::open(const store::Connection &db, qint64 stepId, const QJsonObject &parameters,
                                     const QString &actor, QString *error)
{
    auto plan = planOfStep(parameters, error);
    if (!plan)
        return std::nullopt;
    Tracker t(db, stepId, std::move(*plan), actor);
    QString e;
    for (const auto &row : store::VibrationEventRepository(db, actor).forStep(stepId, &e))
        t.m_events.push_back(fromRow(row));
    if (!e.isEmpty()) {
        if (error)
            *error = e;
        return std::nullopt;
    }
    return t;
}

bool Tracker::log(Event &e, QString *error)
{
    store::Transaction tx(*m_db);
    if (!tx.active())
        return failWith(error, tx.error());
    const std::size_t before = m_events.size();
    if (append(e, error) && store::SessionRepository(*m_db, m_actor).setStepState(m_stepId, stepState(e.utc), error) &&
        tx.commit(error))
        return true;
    m_events.resize(before);
    return false;
}

bool Tracker::logAll(std::vector<Event> &events, QString *error)
{
    store::Transaction tx(*m_db);
    if (!tx.active())
        return failWith(error, tx.error());
    const std::size_t before = m_events.size();
    for (std::size_t i = 0; i < events.size(); ++i) {
        QString why;
        if (!append(events[i], &why)) {
            m_events.resize(before);
            return failWith(error, tr("event %1 of %2: %3").arg(i + 1).arg(events.size()).arg(why));
        }
    }
    const QDateTime last = events.empty() ? QDateTime::currentDateTimeUtc() : events.back().utc;
    if (store::SessionRepository(*m_db, m_actor).setStepState(m_stepId, stepState(last), error) && tx.commit(error))
        return true;
    m_events.resize(before);
    return false;
}

bool Tracker::append(Event &e, QString *error)
{
    e.utc = e.utc.toUTC();
    if (const QString why = refuse(m_plan, m_events, e); !why.isEmpty())
        return failWith(error, why);
    store::VibrationEventRow row;
    row.stepId = m_stepId;
    row.utc = e.utc.toString(Qt::ISODateWithMs);
    row.operatorName = e.operatorName;
    row.axis = axisName(e.axis);
    row.section = sectionName(e.section);
    row.type = eventTypeName(e.type);
    row.reason = reasonName(e.reason);
    row.levelDb = e.levelDb;
    row.text = e.text;
    row.corrects = e.corrects;
    if (!store::VibrationEventRepository(*m_db, m_actor).append(row, error))
        return false;
    e.id = row.id;
    m_events.push_back(e);
    return true;
}

ScheduleState Tracker::state(const QDateTime &now) const { return replay(m_plan, m_events, now); }

QJsonObject Tracker::stepState(const QDateTime &now) const
{
    const ScheduleState s = state(now);
    QJsonArray sections;
    for (const auto &sec : s.sections)
        sections.append(QJsonObject{{QStringLiteral("credited_s"), sec.creditedSeconds},
                                    {QStringLiteral("interruptions"), sec.interruptions},
                                    {QStringLiteral("runs"), sec.runs},
                                    {QStringLiteral("status"), sectionStatusName(sec.status)}});
    QJsonObject o{{QStringLiteral("sections"), sections},
                  {QStringLiteral("credited_s"), s.creditedSeconds},
                  {QStringLiteral("credit"), tr("time at full level, from the vibration log")},
                  {QStringLiteral("events"), qint64(m_events.size())}};
    if (s.pendingDecision)
        o.insert(QStringLiteral("pending_decision"), s.pendingDecision.value());
    return o;
}

} // namespace imulab::procedure::vibration
