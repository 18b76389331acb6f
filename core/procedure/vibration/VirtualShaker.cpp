#include "procedure/vibration/VirtualShaker.h"


#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace imulab::procedure::vibration {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::vibration::VirtualShaker", s); }

QDateTime after(const QDateTime &t, double seconds) { return t.addMSecs(qint64(std::llround(std::max(0.0, seconds) * 1e3))); }

bool informational(const Event &e) { return e.type == EventType::Note || e.type == EventType::Inspection; }

} // namespace

VirtualShaker::VirtualShaker(Plan plan, std::vector<Injection> injections, double changeoverSeconds)
    : m_plan(std::move(plan)), m_injections(std::move(injections)), m_changeover(std::max(0.0, changeoverSeconds))
{
}

QString VirtualShaker::operatorName() { return QStringLiteral("virtual shaker"); }

std::optional<std::size_t> VirtualShaker::pendingInjection(int section, double credited) const
{
    std::optional<std::size_t> best;
    const double planned = m_plan.sections[std::size_t(section)].plannedSeconds;
    for (std::size_t i = 0; i < m_injections.size(); ++i) {
        const Injection &j = m_injections[i];
        if (j.section != section || m_spent.count(i) || j.atCreditedSeconds < credited || j.atCreditedSeconds >= planned)
            continue;
        if (!best || j.atCreditedSeconds < m_injections[*best].atCreditedSeconds)
            best = i;
    }
    return best;
}

std::optional<Event> VirtualShaker::next(const std::vector<Event> &logged, const QDateTime &begin)
{
    m_firing.reset();
    Event e;
    e.operatorName = operatorName();
    const Event *lastSignificant = nullptr;
    QDateTime last = begin.toUTC();
    for (const auto &x : logged) {
        last = std::max(last, x.utc);
        if (!informational(x) && (!lastSignificant || x.utc >= lastSignificant->utc))
            lastSignificant = &x;
    }
    const ScheduleState st = replay(m_plan, logged, last);
    if (st.stopped || st.pendingDecision)
        return std::nullopt;
    if (st.current) {
        const SectionState &s = st.sections[std::size_t(*st.current)];
        if (s.status == SectionStatus::Paused)
            return std::nullopt;
        e.axis = s.section.axis;
        e.section = s.section.kind;
        // A run the operator took off full level is brought back to it (only full level is credited).
        if (replay(m_plan, logged, after(last, 1)).sections[std::size_t(*st.current)].creditedSeconds <= s.creditedSeconds) {
            e.type = EventType::Level;
            e.levelDb = 0.0;
            e.utc = last;
            return e;
        }
        if (const auto inj = pendingInjection(*st.current, s.creditedSeconds)) {
            const Injection &j = m_injections[*inj];
            e.type = EventType::Abort;
            e.reason = j.reason;
            e.levelDb = j.levelDb;
            e.text = j.text.isEmpty() ? tr("injected by the virtual shaker") : j.text;
            e.utc = after(last, j.atCreditedSeconds - s.creditedSeconds);
            m_firing = inj;
            return e;
        }
        e.type = EventType::Complete;
        e.utc = after(last, s.remainingSeconds());
        return e;
    }
    // Between runs: the controller starts the next section by itself, except after an abort that was
    // not its own (the operator stopped it and starts it again).
    if (lastSignificant && lastSignificant->type == EventType::Abort && lastSignificant->operatorName != operatorName())
        return std::nullopt;
    const auto open = std::find_if(st.sections.begin(), st.sections.end(),
                                   [](const SectionState &s) { return s.status != SectionStatus::Complete; });
    if (open == st.sections.end())
        return std::nullopt;
    const bool afterInjected = lastSignificant && lastSignificant->type == EventType::Abort;
    e.type = EventType::Start;
    e.axis = open->section.axis;
    e.section = open->section.kind;
    e.levelDb = 0.0;
    e.utc = logged.empty() ? last : after(last, afterInjected ? m_down : m_changeover);
    return e;
}

void VirtualShaker::logged(const Event &e)
{
    if (e.type == EventType::Abort && m_firing) {
        m_spent.insert(*m_firing);
        m_down = m_injections[*m_firing].downSeconds;
    }
    m_firing.reset();
}

} // namespace imulab::procedure::vibration
