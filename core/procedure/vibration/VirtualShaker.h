#pragma once

#include "procedure/vibration/Schedule.h"

#include <optional>
#include <set>
#include <vector>

namespace imulab::procedure::vibration {

/// Something to go wrong at the virtual shaker: in section `section` (the plan's index), once it has
/// credited `atCreditedSeconds`, the run is aborted.
struct Injection
{
    int section = 0;
    double atCreditedSeconds = 0;
    Reason reason = Reason::Interlock; ///< alarm-limit, abort-limit or grms-limit with levelDb > 0: an overtest
    std::optional<double> levelDb;
    double downSeconds = 60; ///< before the next run starts (an undertest); after an overtest the operator decides
    QString text;
};

/// A shaker controller without a shaker: it runs the plan at full level, section after section, and
/// says what a controller's log would (start, abort, complete), each event at the exact moment on the
/// schedule's own clock. It reads the log as it stands before each answer, so an operator's pause,
/// abort or decision logged in between is obeyed: a paused run waits for its resume, an overtest
/// for a decision, a stopped schedule ends it. After an abort it did not cause (the operator's), it
/// waits for the operator's start; after an injected undertest it starts the next run by itself.
class VirtualShaker
{
public:
    explicit VirtualShaker(Plan plan, std::vector<Injection> injections = {}, double changeoverSeconds = 0);

    /// The next event the controller would log after `logged`, with its time; nullopt while it waits
    /// for the operator (paused, a decision pending) or when the schedule is done or stopped. The
    /// first start of an empty log is at `begin`.
    [[nodiscard]] std::optional<Event> next(const std::vector<Event> &logged, const QDateTime &begin);
    /// Marks the injection an abort came from as spent (call with each event next() gave, once logged).
    void logged(const Event &e);

    [[nodiscard]] const Plan &plan() const { return m_plan; }
    static QString operatorName(); ///< "virtual shaker"

private:
    [[nodiscard]] std::optional<std::size_t> pendingInjection(int section, double credited) const;

    Plan m_plan;
    std::vector<Injection> m_injections;
    double m_changeover;
    std::set<std::size_t> m_spent;
    std::optional<std::size_t> m_firing; ///< the injection the last next() abort came from
    double m_down = 0;                   ///< before the next start: the last injected abort's down time
};

} // namespace imulab::procedure::vibration
