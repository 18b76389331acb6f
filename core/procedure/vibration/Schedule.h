#pragma once

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

/// The vibration schedule of a campaign (paper §3.2, MIL-STD-810E Method 514.4 tailored): per axis a
/// functional section, an endurance section and a functional section again, each an amount of time at
/// full level. What happened at the shaker is an append-only list of events; everything else (runs,
/// credited and remaining time, what waits for a decision) is derived from them by replay().
namespace imulab::procedure::vibration {

enum class Axis { X, Y, Z };
enum class SectionKind { Functional1, Endurance, Functional2 };

QString axisName(Axis a);                    ///< "x"
QString sectionName(SectionKind k);          ///< "functional-1", "endurance", "functional-2"
std::optional<Axis> parseAxis(const QString &text);
std::optional<SectionKind> parseSection(const QString &text);

struct Section
{
    Axis axis = Axis::X;
    SectionKind kind = SectionKind::Functional1;
    double plannedSeconds = 0;
    QString profile; ///< the profile's name (a preset or a stored one)
};

/// What is to be done: the sections in their order (axis by axis, functional → endurance →
/// functional), and how each shaker axis maps onto the IMU's axes (`imu_axis` "+x" … "-z").
struct Plan
{
    std::vector<Section> sections;
    QJsonObject axisMapping; ///< {"x": "+x", "y": "+y", "z": "+z"}
    [[nodiscard]] double plannedSeconds() const;
    [[nodiscard]] std::optional<int> find(Axis axis, SectionKind kind) const;
    /// The paper's: x, y, z, each 30 min functional, 5 h endurance, 30 min functional (18 h).
    static Plan paper();
    /// The same order with other durations (the quick template).
    static Plan uniform(double functionalSeconds, double enduranceSeconds);
    [[nodiscard]] QJsonObject toJson() const;
    static std::optional<Plan> fromJson(const QJsonObject &o, QString *error);
};

enum class EventType { Start, Pause, Resume, Level, Alarm, Abort, Complete, DutFailure, Inspection, Note, Decision };
QString eventTypeName(EventType t); ///< "start", "dut-failure", …
std::optional<EventType> parseEventType(const QString &text);

/// Why a run was aborted (the controllers' abort causes, doc §2).
enum class Reason { None, Operator, ControlLoss, AlarmLimit, AbortLimit, GrmsLimit, DriveLimit, DisplacementLimit, Interlock, PowerLoss, Other };
QString reasonName(Reason r); ///< "control-loss", …; empty for None
std::optional<Reason> parseReason(const QString &text);

/// What an engineer decided after an overtest or a DUT failure.
enum class Decision { Continue, Repeat, NewUnit };
std::optional<Decision> parseDecision(const QString &text); ///< the text's first word: continue, repeat, new-unit

struct Event
{
    qint64 id = 0;   ///< its row; 0 before it is stored
    QDateTime utc;   ///< when it happened (UTC)
    QString operatorName;
    Axis axis = Axis::X;
    SectionKind section = SectionKind::Functional1;
    EventType type = EventType::Note;
    Reason reason = Reason::None;
    std::optional<double> levelDb; ///< relative to the profile: 0 full level; an alarm's or abort's excess
    QString text;
    std::optional<qint64> corrects; ///< the event this one replaces (the log itself is never edited)
};

/// MIL-STD-810's rule for an abort: an overtest (the level went above tolerance: an alarm, abort or
/// g-rms limit with a positive excess, or one whose sign is not given) needs an engineering decision
/// before anything runs on; anything else is an undertest and the section resumes where it stopped.
bool isOvertest(const Event &abort);

enum class SectionStatus { Pending, Running, Paused, Interrupted, AwaitingDecision, Complete };
QString sectionStatusName(SectionStatus s); ///< "pending", "running", "paused", "interrupted", "awaiting-decision", "complete"

struct SectionState
{
    Section section;
    SectionStatus status = SectionStatus::Pending;
    double creditedSeconds = 0; ///< at full level, up to `now` for a running section
    int runs = 0;               ///< starts, each an attempt at the section
    int interruptions = 0;      ///< undertest aborts
    QDateTime lastEvent;
    QDateTime runStarted;       ///< of the current run, when one is open
    [[nodiscard]] double remainingSeconds() const;
};

/// One shaker axis's share of the schedule.
struct AxisProgress
{
    Axis axis = Axis::X;
    double plannedSeconds = 0, creditedSeconds = 0, remainingSeconds = 0;
};

struct ScheduleState
{
    std::vector<SectionState> sections; ///< in the plan's order
    std::vector<AxisProgress> axes;     ///< the plan's axes, in their order
    double plannedSeconds = 0, creditedSeconds = 0, remainingSeconds = 0;
    std::optional<int> current;         ///< the section with an open run (running or paused)
    std::optional<int> pendingDecision; ///< a section stopped by an overtest or a DUT failure, undecided
    bool stopped = false;               ///< a decision for a new unit: nothing more runs on this one
    QStringList warnings;               ///< order violated, credited beyond plan, …
    std::optional<QDateTime> eta;       ///< now + remaining, at real time, unless complete or stopped
    /// Seconds the current run has been going (its clock), at `now`.
    double currentRunSeconds = 0;
};

/// The schedule as the events make it, at `now`. Corrected events are replaced by their corrections.
/// Events replay in time order; the ones refuse() would have refused are skipped and warned about.
ScheduleState replay(const Plan &plan, const std::vector<Event> &events, const QDateTime &now = QDateTime::currentDateTimeUtc());

/// Why `next` cannot be appended to `events` (an empty string: it can): an event earlier than its
/// section's last one, a start while another section runs or a decision is pending, a resume with
/// nothing paused, a decision with nothing to decide, …
QString refuse(const Plan &plan, const std::vector<Event> &events, const Event &next);

} // namespace imulab::procedure::vibration
