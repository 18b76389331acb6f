#include "procedure/vibration/Schedule.h"

#include "units/Duration.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace imulab::procedure::vibration {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::vibration::Schedule", s); }

/// Seconds of plan left below which a section counts as complete (a controller stops on the second).
constexpr double kCompleteSlack = 0.5;

template<typename E, std::size_t N>
std::optional<E> parseName(const std::array<const char *, N> &names, const QString &text)
{
    for (std::size_t i = 0; i < N; ++i)
        if (text.trimmed().compare(QLatin1String(names[i]), Qt::CaseInsensitive) == 0)
            return static_cast<E>(i);
    return std::nullopt;
}

constexpr std::array<const char *, 3> kAxes{"x", "y", "z"};
constexpr std::array<const char *, 3> kSections{"functional-1", "endurance", "functional-2"};
constexpr std::array<const char *, 11> kTypes{"start", "pause", "resume", "level", "alarm", "abort",
                                               "complete", "dut-failure", "inspection", "note", "decision"};
constexpr std::array<const char *, 11> kReasons{"", "operator", "control-loss", "alarm-limit", "abort-limit", "grms-limit",
                                                 "drive-limit", "displacement-limit", "interlock", "power-loss", "other"};
constexpr std::array<const char *, 6> kStatuses{"pending", "running", "paused", "interrupted", "awaiting-decision", "complete"};

QString when(const QDateTime &t) { return t.toUTC().toString(Qt::ISODate); }

QString title(const Section &s) { return QStringLiteral("%1 %2").arg(axisName(s.axis), sectionName(s.kind)); }

/// The schedule being replayed, one event at a time: check() says why an event cannot come next,
/// apply() moves the state.
class Replay
{
public:
    explicit Replay(const Plan &plan) : m_plan(plan)
    {
        for (const auto &s : plan.sections) {
            SectionState state;
            state.section = s;
            m_state.sections.push_back(state);
        }
    }

    QString check(const Event &e) const
    {
        const auto at = m_plan.find(e.axis, e.section);
        if (!at)
            return tr("the plan has no section %1 %2").arg(axisName(e.axis), sectionName(e.section));
        if (!e.utc.isValid())
            return tr("the event has no valid time");
        const SectionState &s = m_state.sections[std::size_t(*at)];
        const QString name = title(s.section);
        if (s.lastEvent.isValid() && e.utc < s.lastEvent)
            return tr("the event at %1 is earlier than the last one of section %2 (%3)").arg(when(e.utc), name, when(s.lastEvent));
        const bool informational = e.type == EventType::Note || e.type == EventType::Inspection;
        if (m_state.stopped && !informational)
            return tr("the schedule was stopped for a new unit; only notes and inspections may follow");
        const bool mine = m_state.current && *m_state.current == *at;
        switch (e.type) {
        case EventType::Start:
            if (mine)
                return tr("section %1 is running already").arg(name);
            if (m_state.current)
                return tr("section %1 is running; pause and abort it, or complete it, first")
                    .arg(title(m_state.sections[std::size_t(*m_state.current)].section));
            if (m_state.pendingDecision)
                return tr("section %1 was stopped by an overtest or a DUT failure and waits for a decision (continue, repeat "
                          "or new-unit)")
                    .arg(title(m_state.sections[std::size_t(*m_state.pendingDecision)].section));
            if (s.status == SectionStatus::Complete)
                return tr("section %1 is complete").arg(name);
            return {};
        case EventType::Pause:
            if (!mine || m_paused)
                return tr("section %1 has no run going to pause").arg(name);
            return {};
        case EventType::Resume:
            if (!mine || !m_paused)
                return tr("section %1 has no paused run to resume (after an abort, start a new run)").arg(name);
            return {};
        case EventType::Level:
            if (!e.levelDb)
                return tr("a level change needs its level in dB (0 is full level)");
            [[fallthrough]];
        case EventType::Alarm:
        case EventType::Abort:
        case EventType::Complete:
            if (!mine)
                return tr("section %1 has no run going").arg(name);
            return {};
        case EventType::Decision:
            if (!m_state.pendingDecision || *m_state.pendingDecision != *at)
                return tr("section %1 has nothing waiting for a decision").arg(name);
            if (!parseDecision(e.text))
                return tr("a decision says continue, repeat or new-unit first, then why");
            return {};
        case EventType::DutFailure:
        case EventType::Inspection:
        case EventType::Note: return {};
        }
        return {};
    }

    void apply(const Event &e)
    {
        const int at = *m_plan.find(e.axis, e.section);
        SectionState &s = m_state.sections[std::size_t(at)];
        s.lastEvent = e.utc;
        switch (e.type) {
        case EventType::Start:
            warnOrder(at, e);
            ++s.runs;
            s.status = SectionStatus::Running;
            s.runStarted = e.utc;
            m_state.current = at;
            m_paused = false;
            m_full = e.levelDb.value_or(0.0) == 0.0;
            m_creditFrom = m_full ? e.utc : QDateTime();
            break;
        case EventType::Pause:
            stopCredit(s, e.utc);
            m_paused = true;
            s.status = SectionStatus::Paused;
            break;
        case EventType::Resume:
            m_paused = false;
            s.status = SectionStatus::Running;
            if (m_full)
                m_creditFrom = e.utc;
            break;
        case EventType::Level:
            // Only time at the profile's level counts: a ramp step (−12 … −3 dB) or a level above it does not.
            stopCredit(s, e.utc);
            m_full = *e.levelDb == 0.0;
            if (m_full && !m_paused)
                m_creditFrom = e.utc;
            break;
        case EventType::Abort:
            closeRun(s, e.utc);
            if (isOvertest(e)) {
                s.status = SectionStatus::AwaitingDecision;
                m_state.pendingDecision = at;
            } else {
                ++s.interruptions;
                s.status = s.remainingSeconds() <= kCompleteSlack ? SectionStatus::Complete : SectionStatus::Interrupted;
            }
            break;
        case EventType::Complete:
            closeRun(s, e.utc);
            s.status = s.remainingSeconds() <= kCompleteSlack ? SectionStatus::Complete : SectionStatus::Interrupted;
            if (s.status != SectionStatus::Complete)
                m_state.warnings << tr("section %1 was completed at the controller with %2 still to credit")
                                        .arg(title(s.section), units::formatDuration(s.remainingSeconds()));
            break;
        case EventType::DutFailure:
            if (m_state.current && *m_state.current == at)
                closeRun(s, e.utc);
            s.status = SectionStatus::AwaitingDecision;
            m_state.pendingDecision = at;
            break;
        case EventType::Decision:
            m_state.pendingDecision.reset();
            switch (*parseDecision(e.text)) {
            case Decision::Continue:
                s.status = s.remainingSeconds() <= kCompleteSlack ? SectionStatus::Complete : SectionStatus::Interrupted;
                break;
            case Decision::Repeat:
                s.creditedSeconds = 0;
                s.status = SectionStatus::Pending;
                break;
            case Decision::NewUnit:
                s.status = SectionStatus::Interrupted;
                m_state.stopped = true;
                break;
            }
            break;
        case EventType::Alarm:
        case EventType::Inspection:
        case EventType::Note: break;
        }
    }

    ScheduleState finish(const QDateTime &now)
    {
        if (m_state.current) {
            SectionState &s = m_state.sections[std::size_t(*m_state.current)];
            stopCredit(s, std::max(now, s.lastEvent));
            m_state.currentRunSeconds = std::max<qint64>(0, s.runStarted.msecsTo(now)) / 1e3;
        }
        for (const auto &s : m_state.sections) {
            auto axis = std::find_if(m_state.axes.begin(), m_state.axes.end(), [&](const AxisProgress &a) { return a.axis == s.section.axis; });
            if (axis == m_state.axes.end()) {
                AxisProgress a;
                a.axis = s.section.axis;
                axis = m_state.axes.insert(m_state.axes.end(), a);
            }
            axis->plannedSeconds += s.section.plannedSeconds;
            axis->creditedSeconds += std::min(s.creditedSeconds, s.section.plannedSeconds);
            axis->remainingSeconds += s.remainingSeconds();
            m_state.plannedSeconds += s.section.plannedSeconds;
            m_state.creditedSeconds += std::min(s.creditedSeconds, s.section.plannedSeconds);
            m_state.remainingSeconds += s.remainingSeconds();
            if (s.creditedSeconds > s.section.plannedSeconds + kCompleteSlack)
                m_state.warnings << tr("section %1 is credited %2, beyond its plan of %3")
                                        .arg(title(s.section), units::formatDuration(s.creditedSeconds),
                                             units::formatDuration(s.section.plannedSeconds));
        }
        if (m_state.pendingDecision)
            m_state.warnings << tr("section %1 waits for an engineering decision (continue, repeat or new-unit)")
                                    .arg(title(m_state.sections[std::size_t(*m_state.pendingDecision)].section));
        if (!m_state.stopped && m_state.remainingSeconds > 0)
            m_state.eta = now.addMSecs(qint64(std::llround(m_state.remainingSeconds * 1e3)));
        return m_state;
    }

    ScheduleState &state() { return m_state; }

private:
    void stopCredit(SectionState &s, const QDateTime &t)
    {
        if (m_creditFrom.isValid())
            s.creditedSeconds += std::max<qint64>(0, m_creditFrom.msecsTo(t)) / 1e3;
        m_creditFrom = QDateTime();
    }
    void closeRun(SectionState &s, const QDateTime &t)
    {
        stopCredit(s, t);
        m_state.current.reset();
        m_paused = false;
        s.runStarted = QDateTime();
    }
    /// Functional → endurance → functional within an axis, the axes in the plan's order.
    void warnOrder(int at, const Event &e)
    {
        for (int i = 0; i < at; ++i) {
            const SectionState &before = m_state.sections[std::size_t(i)];
            if (before.status != SectionStatus::Complete) {
                m_state.warnings << tr("%1 started at %2 before %3 was complete (the order is functional, endurance, "
                                       "functional, axis by axis)")
                                        .arg(title(m_state.sections[std::size_t(at)].section), when(e.utc), title(before.section));
                return;
            }
        }
    }

    const Plan &m_plan;
    ScheduleState m_state;
    bool m_paused = false, m_full = true;
    QDateTime m_creditFrom; ///< valid while the open run credits time
};

/// The events that stand: each corrected one replaced by its correction, in time order.
std::vector<Event> effective(const std::vector<Event> &events)
{
    std::map<qint64, qint64> correctedBy;
    for (const auto &e : events)
        if (e.corrects)
            correctedBy[*e.corrects] = e.id;
    std::vector<Event> out;
    for (const auto &e : events)
        if (!correctedBy.count(e.id) || e.id == 0)
            out.push_back(e);
    std::stable_sort(out.begin(), out.end(), [](const Event &a, const Event &b) { return a.utc < b.utc; });
    return out;
}

Replay replayed(const Plan &plan, const std::vector<Event> &events)
{
    Replay r(plan);
    for (const auto &e : effective(events)) {
        const QString why = r.check(e);
        if (why.isEmpty())
            r.apply(e);
        else
            r.state().warnings << tr("the %1 event at %2 is left out: %3").arg(eventTypeName(e.type), when(e.utc), why);
    }
    return r;
}

} // namespace

QString axisName(Axis a) { return QLatin1String(kAxes[std::size_t(a)]); }
QString sectionName(SectionKind k) { return QLatin1String(kSections[std::size_t(k)]); }
std::optional<Axis> parseAxis(const QString &text) { return parseName<Axis>(kAxes, text); }
std::optional<SectionKind> parseSection(const QString &text) { return parseName<SectionKind>(kSections, text); }
QString eventTypeName(EventType t) { return QLatin1String(kTypes[std::size_t(t)]); }
std::optional<EventType> parseEventType(const QString &text) { return parseName<EventType>(kTypes, text); }
QString reasonName(Reason r) { return QLatin1String(kReasons[std::size_t(r)]); }
std::optional<Reason> parseReason(const QString &text)
{
    if (text.trimmed().isEmpty())
        return std::nullopt;
    return parseName<Reason>(kReasons, text);
}
QString sectionStatusName(SectionStatus s) { return QLatin1String(kStatuses[std::size_t(s)]); }

std::optional<Decision> parseDecision(const QString &text)
{
    const QString first = text.trimmed().section(QLatin1Char(' '), 0, 0).toLower().remove(QLatin1Char(':'));
    if (first == QLatin1String("continue"))
        return Decision::Continue;
    if (first == QLatin1String("repeat"))
        return Decision::Repeat;
    if (first == QLatin1String("new-unit"))
        return Decision::NewUnit;
    return std::nullopt;
}

bool isOvertest(const Event &abort)
{
    const bool limit = abort.reason == Reason::AlarmLimit || abort.reason == Reason::AbortLimit || abort.reason == Reason::GrmsLimit;
    return limit && (!abort.levelDb || *abort.levelDb > 0);
}

double SectionState::remainingSeconds() const { return std::max(0.0, section.plannedSeconds - creditedSeconds); }

double Plan::plannedSeconds() const
{
    double s = 0;
    for (const auto &sec : sections)
        s += sec.plannedSeconds;
    return s;
}

std::optional<int> Plan::find(Axis axis, SectionKind kind) const
{
    for (std::size_t i = 0; i < sections.size(); ++i)
        if (sections[i].axis == axis && sections[i].kind == kind)
            return int(i);
    return std::nullopt;
}

Plan Plan::uniform(double functionalSeconds, double enduranceSeconds)
{
    Plan p;
    for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
        p.sections.push_back({a, SectionKind::Functional1, functionalSeconds, QStringLiteral("paper-functional")});
        p.sections.push_back({a, SectionKind::Endurance, enduranceSeconds, QStringLiteral("paper-endurance")});
        p.sections.push_back({a, SectionKind::Functional2, functionalSeconds, QStringLiteral("paper-functional")});
    }
    p.axisMapping = {{QStringLiteral("x"), QStringLiteral("+x")}, {QStringLiteral("y"), QStringLiteral("+y")},
                     {QStringLiteral("z"), QStringLiteral("+z")}};
    return p;
}

Plan Plan::paper() { return uniform(30 * 60.0, 5 * 3600.0); }

QJsonObject Plan::toJson() const
{
    QJsonArray list;
    for (const auto &s : sections)
        list.append(QJsonObject{{QStringLiteral("axis"), axisName(s.axis)},
                                {QStringLiteral("section"), sectionName(s.kind)},
                                {QStringLiteral("planned_s"), s.plannedSeconds},
                                {QStringLiteral("profile"), s.profile}});
    return {{QStringLiteral("sections"), list}, {QStringLiteral("axis_mapping"), axisMapping}};
}

std::optional<Plan> Plan::fromJson(const QJsonObject &o, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<Plan> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    Plan p;
    // Each shaker axis drives an IMU axis with a sign; unnamed ones drive their own (+x, +y, +z).
    p.axisMapping = o.value(QStringLiteral("axis_mapping")).toObject();
    static const QStringList imuAxes{"+x", "-x", "+y", "-y", "+z", "-z"};
    for (const char *axis : kAxes) {
        const QString key = QLatin1String(axis);
        if (!p.axisMapping.contains(key))
            p.axisMapping.insert(key, QLatin1Char('+') + key);
        else if (!imuAxes.contains(p.axisMapping.value(key).toString()))
            return fail(tr("axis_mapping: shaker axis %1 drives '%2', not one of +x, -x, +y, -y, +z, -z")
                            .arg(key, p.axisMapping.value(key).toString()));
    }
    const QJsonArray list = o.value(QStringLiteral("sections")).toArray();
    if (list.isEmpty())
        return fail(tr("a vibration plan needs at least one section"));
    for (int i = 0; i < list.size(); ++i) {
        const QJsonObject s = list[i].toObject();
        const auto axis = parseAxis(s.value(QStringLiteral("axis")).toString());
        const auto kind = parseSection(s.value(QStringLiteral("section")).toString());
        const double planned = s.value(QStringLiteral("planned_s")).toDouble(-1);
        if (!axis || !kind)
            return fail(tr("section %1 of the plan: axis x, y or z and section functional-1, endurance or functional-2").arg(i + 1));
        if (!(planned > 0) || !std::isfinite(planned))
            return fail(tr("section %1 of the plan: planned_s must be a positive number of seconds").arg(i + 1));
        if (p.find(*axis, *kind))
            return fail(tr("the plan names %1 %2 twice").arg(axisName(*axis), sectionName(*kind)));
        p.sections.push_back({*axis, *kind, planned, s.value(QStringLiteral("profile")).toString()});
    }
    return p;
}

ScheduleState replay(const Plan &plan, const std::vector<Event> &events, const QDateTime &now)
{
    return replayed(plan, events).finish(now);
}

QString refuse(const Plan &plan, const std::vector<Event> &events, const Event &next)
{
    if (next.corrects && std::none_of(events.begin(), events.end(), [&](const Event &e) { return e.id == *next.corrects; }))
        return tr("there is no event %1 to correct").arg(*next.corrects);
    if (next.corrects) {
        // A correction replaces its event: the schedule must hold with the replacement in its place.
        std::vector<Event> with = events;
        Event replacement = next;
        replacement.id = std::numeric_limits<qint64>::max();
        with.push_back(replacement);
        const auto r = replayed(plan, with).state();
        for (const auto &w : r.warnings)
            if (w.contains(when(next.utc)))
                return w;
        return {};
    }
    return replayed(plan, events).check(next);
}

} // namespace imulab::procedure::vibration
