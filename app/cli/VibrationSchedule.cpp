#include "cli/VibrationSchedule.h"

#include "cli/StoreCli.h"
#include "procedure/Campaign.h"
#include "procedure/vibration/EventLogCsv.h"
#include "procedure/vibration/StepProfiles.h"
#include "procedure/vibration/Tracker.h"
#include "store/Database.h"
#include "units/Duration.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cstdio>

namespace imulab::cli {

namespace {

QString tr(const char *s, const char *c = nullptr, int n = -1)
{
    return QCoreApplication::translate("imulab::cli::VibrationSchedule", s, c, n);
}

namespace vib = imulab::procedure::vibration;

QString actor(const QCommandLineParser &p)
{
    return p.value(QStringLiteral("operator")).isEmpty() ? store::defaultActor() : p.value(QStringLiteral("operator"));
}

/// The campaign of --session and the position of its vibration step.
std::pair<procedure::Campaign, int> vibrationStepOf(const store::Connection &db, const QCommandLineParser &p)
{
    bool ok = false;
    const qint64 session = p.value(QStringLiteral("session")).toLongLong(&ok);
    if (!ok || session <= 0)
        throw Failure::usage(tr("--session ID: the campaign's session id"));
    QString error;
    auto c = procedure::Campaign::open(db, session, actor(p), &error);
    if (!c)
        throw Failure{error};
    for (const auto &s : c->steps())
        if (s.kind == store::StepKind::Vibration)
            return {std::move(*c), s.position};
    throw Failure{tr("campaign %1 has no vibration step").arg(session)};
}

vib::Tracker openTracker(const store::Connection &db, const procedure::Campaign &c, int position, const QCommandLineParser &p)
{
    QString error;
    const store::Step *s = c.step(position);
    auto t = vib::Tracker::open(db, s->id, s->parameters, actor(p), &error);
    if (!t)
        throw Failure{tr("step %1: %2").arg(position).arg(error)};
    return std::move(*t);
}

/// A vibration step starts with its first event, a start, where the campaign allows it.
void startStepFor(procedure::Campaign &campaign, int position, vib::EventType first)
{
    if (campaign.step(position)->status == store::StepStatus::Running)
        return;
    if (first != vib::EventType::Start)
        throw Failure{tr("step %1 (vibration) is not running: its first event is a start").arg(position)};
    const auto check = campaign.checkStart(position);
    if (check.verdict != procedure::Campaign::StartCheck::Verdict::Allowed)
        throw Failure{tr("step %1 (vibration) cannot start here: %2; start it with 'campaign step %3 %1 start --reason TEXT'")
                          .arg(position)
                          .arg(check.why)
                          .arg(campaign.session().id)};
    QString error;
    if (!campaign.start(position, {}, &error))
        throw Failure{error};
}

/// The warnings of the schedule; the step is done once every section is credited.
void finishIfCredited(procedure::Campaign &campaign, int position, const vib::ScheduleState &state, const Messages &messages)
{
    for (const auto &w : state.warnings)
        messages.say(tr("warning: %1").arg(w));
    if (!std::all_of(state.sections.begin(), state.sections.end(),
                     [](const vib::SectionState &s) { return s.status == vib::SectionStatus::Complete; }))
        return;
    QString error;
    if (!campaign.reload(&error) || !campaign.finish(position, &error))
        throw Failure{error};
    messages.say(tr("every section is credited: step %1 (vibration) is done").arg(position));
}

QString sectionTitle(const vib::Section &s) { return QStringLiteral("%1 %2").arg(vib::axisName(s.axis), vib::sectionName(s.kind)); }

} // namespace

QString scheduleDetails()
{
    return tr("  event --session ID --axis x|y|z --section functional-1|endurance|functional-2 --type TYPE\n"
              "        [--at ISO-8601] [--reason R] [--level-db D] [--text T] [--corrects EVENT]\n"
              "      Log what happened at the shaker. TYPE: start, pause, resume, level, alarm, abort, complete,\n"
              "      dut-failure, inspection, note, decision. Only time at full level (0 dB) is credited. After an\n"
              "      undertest abort, start opens a new run that goes on from the credited time; an overtest (an\n"
              "      alarm, abort or g-rms limit above the profile) or a DUT failure waits for --type decision\n"
              "      --text \"continue|repeat|new-unit: why\". Reasons: operator, control-loss, alarm-limit,\n"
              "      abort-limit, grms-limit, drive-limit, displacement-limit, interlock, power-loss, other.\n"
              "      --at without an offset is local time; the log keeps UTC. An event earlier than its\n"
              "      section's last is refused. The log is never edited: --corrects names the event a new one\n"
              "      replaces.\n"
              "  import --session ID LOG.csv\n"
              "      Log a shaker controller's events from a CSV file: a header naming utc, event, section (or\n"
              "      axis) and optionally level_db, reason, text, operator, then one event per row, in time order:\n"
              "        utc,event,section,level_db,reason,text\n"
              "        2026-12-21T08:00:00Z,start,x functional-1,0,,\n"
              "        2026-12-21T08:12:30Z,abort,x,,control-loss,accelerometer cable\n"
              "      An axis alone means its open run, else its first section not complete; times without an\n"
              "      offset are UTC. Every row is checked as the event command checks one; a file with any bad\n"
              "      row is refused whole, each bad row named by its line, and nothing is stored.\n"
              "  status --session ID [--format text|json]\n"
              "      Per section planned, credited and remaining time, status and runs; per shaker axis (and the\n"
              "      IMU axis it drives) and overall credited and remaining time, ETA at real time, and what\n"
              "      waits for a decision.\n");
}

void addScheduleOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOption({QStringLiteral("session"), tr("event, import, status, profile: the campaign's session id."), tr("ID")});
    p.addOption({QStringLiteral("axis"), tr("event: the shaker axis, x, y or z."), tr("AXIS")});
    p.addOption({QStringLiteral("section"), tr("event: functional-1, endurance or functional-2; profile --store: functional or "
                                               "endurance."),
                 tr("SECTION")});
    p.addOption({QStringLiteral("store"), tr("profile --session: keep the profile given (--preset, --asd, --profile) as the "
                                             "step's own for --section.")});
    p.addOption({QStringLiteral("type"), tr("event: what happened (start, pause, resume, level, alarm, abort, complete, "
                                            "dut-failure, inspection, note, decision)."),
                 tr("TYPE")});
    p.addOption({QStringLiteral("at"), tr("event: when, ISO 8601 (default: now)."), tr("TIME")});
    p.addOption({QStringLiteral("reason"), tr("event: why a run was aborted."), tr("R")});
    p.addOption({QStringLiteral("level-db"), tr("event: the level relative to the profile, dB (0: full level)."), tr("D")});
    p.addOption({QStringLiteral("text"), tr("event: free text; a decision starts with continue, repeat or new-unit."), tr("T")});
    p.addOption({QStringLiteral("corrects"), tr("event: the id of the event this one replaces."), tr("EVENT")});
    p.addOption({QStringLiteral("operator"), tr("event, import: who logs it (default: the login name; an import's operator column wins)."), tr("NAME")});
}

int runScheduleEvent(const QCommandLineParser &p, const Messages &messages)
{
    vib::Event e;
    const auto axis = vib::parseAxis(p.value(QStringLiteral("axis")));
    const auto section = vib::parseSection(p.value(QStringLiteral("section")));
    const auto type = vib::parseEventType(p.value(QStringLiteral("type")));
    if (!axis)
        throw Failure::usage(tr("--axis: x, y or z"));
    if (!section)
        throw Failure::usage(tr("--section: functional-1, endurance or functional-2"));
    if (!type)
        throw Failure::usage(tr("--type: start, pause, resume, level, alarm, abort, complete, dut-failure, inspection, note or "
                                "decision"));
    e.axis = *axis;
    e.section = *section;
    e.type = *type;
    e.operatorName = actor(p);
    e.text = p.value(QStringLiteral("text"));
    if (p.isSet(QStringLiteral("reason"))) {
        const auto r = vib::parseReason(p.value(QStringLiteral("reason")));
        if (!r)
            throw Failure::usage(tr("--reason: operator, control-loss, alarm-limit, abort-limit, grms-limit, drive-limit, "
                                    "displacement-limit, interlock, power-loss or other"));
        e.reason = *r;
    } else if (e.type == vib::EventType::Abort) {
        e.reason = vib::Reason::Other;
    }
    if (p.isSet(QStringLiteral("level-db"))) {
        bool ok = false;
        e.levelDb = p.value(QStringLiteral("level-db")).toDouble(&ok);
        if (!ok || !std::isfinite(*e.levelDb))
            throw Failure::usage(tr("--level-db: '%1' is not a number of dB").arg(p.value(QStringLiteral("level-db"))));
    }
    if (p.isSet(QStringLiteral("corrects"))) {
        bool ok = false;
        e.corrects = p.value(QStringLiteral("corrects")).toLongLong(&ok);
        if (!ok)
            throw Failure::usage(tr("--corrects: an event id"));
    }
    e.utc = QDateTime::currentDateTimeUtc();
    if (p.isSet(QStringLiteral("at"))) {
        e.utc = QDateTime::fromString(p.value(QStringLiteral("at")), Qt::ISODateWithMs);
        if (!e.utc.isValid())
            throw Failure::usage(tr("--at: '%1' is not an ISO 8601 time (2026-12-21T14:05:00Z)").arg(p.value(QStringLiteral("at"))));
        e.utc = e.utc.toUTC();
    }
    const auto db = storecli::open(p, messages);
    auto [campaign, position] = vibrationStepOf(*db, p);
    auto tracker = openTracker(*db, campaign, position, p);
    // Checked against the log before anything changes: a refused event does not start the step.
    if (const QString why = vib::refuse(tracker.plan(), tracker.events(), e); !why.isEmpty())
        throw Failure{why};
    startStepFor(campaign, position, e.type);
    QString error;
    if (!tracker.log(e, &error))
        throw Failure{error};
    const auto state = tracker.state(e.utc); // what this event made of the schedule, at its time
    const auto at = tracker.plan().find(e.axis, e.section);
    const auto &sec = state.sections[std::size_t(*at)];
    messages.say(tr("event %1: %2 %3 at %4; %5 credited of %6, %7 left (%8)")
                     .arg(e.id)
                     .arg(sectionTitle(sec.section), vib::eventTypeName(e.type), e.utc.toString(Qt::ISODate),
                          units::formatDuration(sec.creditedSeconds), units::formatDuration(sec.section.plannedSeconds),
                          units::formatDuration(sec.remainingSeconds()), vib::sectionStatusName(sec.status)));
    finishIfCredited(campaign, position, state, messages);
    return Ok;
}

int runScheduleImport(const QCommandLineParser &p, const Messages &messages)
{
    const QStringList args = p.positionalArguments();
    if (args.size() != 2)
        throw Failure::usage(tr("vibration import --session ID LOG.csv: one log file"));
    QFile file(args[1]);
    if (!file.open(QIODevice::ReadOnly))
        throw Failure{tr("cannot read %1: %2").arg(args[1], file.errorString())};
    const QByteArray csv = file.readAll();
    const auto db = storecli::open(p, messages);
    auto [campaign, position] = vibrationStepOf(*db, p);
    QString error;
    // Every row checked against the log as it stands (a step not running may still hold events).
    auto tracker = openTracker(*db, campaign, position, p);
    auto read = vib::readEventLog(csv, tracker.plan(), tracker.events(), actor(p));
    if (!read.errors.isEmpty()) {
        for (const auto &e : read.errors)
            messages.say(tr("%1: %2").arg(args[1], e));
        throw Failure{tr("%1: %n bad row(s); nothing was imported", nullptr, int(read.errors.size())).arg(args[1])};
    }
    startStepFor(campaign, position, read.events.front().type);
    if (!tracker.logAll(read.events, &error))
        throw Failure{tr("%1: %2; nothing was imported").arg(args[1], error)};
    const auto state = tracker.state(read.events.back().utc);
    messages.say(tr("%1: %n event(s) imported (ids %2 to %3); %4 credited of %5, %6 left", nullptr, int(read.events.size()))
                     .arg(args[1])
                     .arg(read.events.front().id)
                     .arg(read.events.back().id)
                     .arg(units::formatDuration(state.creditedSeconds), units::formatDuration(state.plannedSeconds),
                          units::formatDuration(state.remainingSeconds)));
    finishIfCredited(campaign, position, state, messages);
    return Ok;
}

std::vector<::imulab::vibration::Profile> sessionProfiles(const QCommandLineParser &p, const Messages &messages,
                                                         const std::optional<::imulab::vibration::Profile> &toStore)
{
    const auto db = storecli::open(p, messages);
    auto [campaign, position] = vibrationStepOf(*db, p);
    QString error;
    if (toStore) {
        const QString section = p.value(QStringLiteral("section"));
        const vib::SectionKind kind = section == QLatin1String("endurance") ? vib::SectionKind::Endurance : vib::SectionKind::Functional1;
        if (!QStringList{"functional", "functional-1", "functional-2", "endurance"}.contains(section))
            throw Failure::usage(tr("--store needs --section functional or endurance: the sections the profile is for"));
        // The log's credited time was run on the profile it has: it stays that one.
        const auto tracker = openTracker(*db, campaign, position, p);
        if (!tracker.events().empty())
            throw Failure{tr("step %1 (vibration) has %2 logged events: its profile is no longer changed")
                              .arg(position)
                              .arg(tracker.events().size())};
        if (!campaign.setParameters(position, vib::withSectionProfile(campaign.step(position)->parameters, kind, *toStore), &error))
            throw Failure{error};
        messages.say(tr("step %1 (vibration): the %2 sections run profile \"%3\"").arg(position).arg(vib::profileKey(kind), toStore->name));
    }
    std::vector<::imulab::vibration::Profile> out;
    for (const auto kind : {vib::SectionKind::Functional1, vib::SectionKind::Endurance}) {
        auto profile = vib::sectionProfile(campaign.step(position)->parameters, kind, &error);
        if (!profile)
            throw Failure{tr("step %1: %2").arg(position).arg(error)};
        out.push_back(std::move(*profile));
    }
    return out;
}

int runScheduleStatus(const QCommandLineParser &p, const Messages &messages)
{
    const auto db = storecli::open(p, messages);
    auto [campaign, position] = vibrationStepOf(*db, p);
    const auto tracker = openTracker(*db, campaign, position, p);
    const auto s = tracker.state();
    QJsonArray sections;
    for (const auto &sec : s.sections)
        sections.append(QJsonObject{{QStringLiteral("axis"), vib::axisName(sec.section.axis)},
                                    {QStringLiteral("section"), vib::sectionName(sec.section.kind)},
                                    {QStringLiteral("planned_s"), sec.section.plannedSeconds},
                                    {QStringLiteral("credited_s"), sec.creditedSeconds},
                                    {QStringLiteral("remaining_s"), sec.remainingSeconds()},
                                    {QStringLiteral("status"), vib::sectionStatusName(sec.status)},
                                    {QStringLiteral("runs"), sec.runs},
                                    {QStringLiteral("interruptions"), sec.interruptions}});
    QJsonArray axes;
    for (const auto &a : s.axes)
        axes.append(QJsonObject{{QStringLiteral("axis"), vib::axisName(a.axis)},
                                {QStringLiteral("imu_axis"), tracker.plan().axisMapping.value(vib::axisName(a.axis)).toString()},
                                {QStringLiteral("planned_s"), a.plannedSeconds},
                                {QStringLiteral("credited_s"), a.creditedSeconds},
                                {QStringLiteral("remaining_s"), a.remainingSeconds}});
    QJsonArray warnings;
    for (const auto &w : s.warnings)
        warnings.append(w);
    const QJsonValue pending = s.pendingDecision ? QJsonValue(sectionTitle(s.sections[std::size_t(*s.pendingDecision)].section))
                                                 : QJsonValue(QJsonValue::Null);
    const QJsonValue eta = s.eta ? QJsonValue(s.eta->toString(Qt::ISODate)) : QJsonValue(QJsonValue::Null);
    QTextStream out(stdout);
    if (p.value(QStringLiteral("format")) == QLatin1String("json")) {
        const QJsonObject o{{QStringLiteral("session"), campaign.session().id},
                            {QStringLiteral("step"), position},
                            {QStringLiteral("sections"), sections},
                            {QStringLiteral("axes"), axes},
                            {QStringLiteral("planned_s"), s.plannedSeconds},
                            {QStringLiteral("credited_s"), s.creditedSeconds},
                            {QStringLiteral("remaining_s"), s.remainingSeconds},
                            {QStringLiteral("eta"), eta},
                            {QStringLiteral("pending_decision"), pending},
                            {QStringLiteral("stopped"), s.stopped},
                            {QStringLiteral("warnings"), warnings}};
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
    } else {
        for (const auto &sec : s.sections)
            out << tr("%1  %2 of %3 credited, %4 left, %5, %6 runs\n")
                       .arg(sectionTitle(sec.section).leftJustified(16), units::formatDuration(sec.creditedSeconds),
                            units::formatDuration(sec.section.plannedSeconds), units::formatDuration(sec.remainingSeconds()),
                            vib::sectionStatusName(sec.status))
                       .arg(sec.runs);
        out << tr("overall: %1 of %2 credited, %3 left").arg(units::formatDuration(s.creditedSeconds),
                                                             units::formatDuration(s.plannedSeconds),
                                                             units::formatDuration(s.remainingSeconds));
        if (s.eta)
            out << tr("; ETA at real time %1 (local time)").arg(s.eta->toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")));
        out << QLatin1Char('\n');
        if (s.pendingDecision)
            out << tr("waiting for a decision: %1\n").arg(pending.toString());
        for (const auto &w : s.warnings)
            out << tr("warning: %1\n").arg(w);
    }
    out.flush();
    if (out.status() != QTextStream::Ok)
        throw Failure{tr("standard output could not take the status")};
    return Ok;
}

} // namespace imulab::cli
