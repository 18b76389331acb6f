#pragma once

#include "procedure/vibration/Schedule.h"

#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure::vibration {

/// The plan a campaign's vibration step holds in its parameters: `sections` in order, each with its
/// `axis`, `kind` (functional or endurance; the first functional of an axis is functional-1, the
/// next functional-2) and `duration_s`; `profile` names the profile of all of them.
std::optional<Plan> planOfStep(const QJsonObject &parameters, QString *error);

/// The vibration log of one campaign step on the lab database: its events read once, each new one
/// checked against the schedule (refuse()) before it is stored, and the step's state (per section
/// the credited time and interruptions, what the campaign page and the damage model read) written
/// after every event.
class Tracker
{
public:
    static std::optional<Tracker> open(const store::Connection &db, qint64 stepId, const QJsonObject &parameters,
                                       const QString &actor, QString *error);
    /// Stores `e` unless refuse() says why not; its id is set.
    bool log(Event &e, QString *error);
    /// Stores all of `events` in one transaction, or none of them (the first refusal or failure, named
    /// by its position from 1); their ids are set.
    bool logAll(std::vector<Event> &events, QString *error);
    [[nodiscard]] ScheduleState state(const QDateTime &now = QDateTime::currentDateTimeUtc()) const;
    [[nodiscard]] const Plan &plan() const { return m_plan; }
    [[nodiscard]] const std::vector<Event> &events() const { return m_events; }
    /// The step state the campaign keeps for this schedule at `now`.
    [[nodiscard]] QJsonObject stepState(const QDateTime &now = QDateTime::currentDateTimeUtc()) const;

private:
    bool append(Event &e, QString *error);
    Tracker(const store::Connection &db, qint64 stepId, Plan plan, QString actor)
        : m_db(&db), m_stepId(stepId), m_plan(std::move(plan)), m_actor(std::move(actor))
    {
    }
    const store::Connection *m_db;
    qint64 m_stepId;
    Plan m_plan;
    QString m_actor;
    std::vector<Event> m_events;
};

} // namespace imulab::procedure::vibration
