#include "cli/Commands.h"
#include "cli/Interruption.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"
#include "procedure/Campaign.h"
#include "procedure/VirtualStepRunner.h"
#include "store/Keywords.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "units/Duration.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>

#include <cstdio>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::CampaignCommand", s); }

using procedure::Campaign;

const QStringList kActions{"new", "list", "show", "step", "edit", "run"};

QString details()
{
    return tr("A campaign is a session of the reliability procedure for one unit (De Pasquale & Somà 2010, §3): "
              "static characterisation, vibration, the same characterisation again, comparison and verdict. "
              "It is made from a template (%1) whose steps and parameters are stored with it.\n\n"
              "  new --unit SERIAL --template T   create a campaign; prints its session id last\n"
              "  list [--unit SERIAL]             campaigns with their progress\n"
              "  show ID [--format json]          the steps with status, times, parameters, recordings and results\n"
              "  step ID N start|done|fail|skip [--reason TEXT]\n"
              "                                   move step N; a skip, a failure, a redo and an out-of-order start "
              "need a reason\n"
              "  step ID N continue | restart --reason TEXT\n"
              "                                   after a static recording was interrupted: record the time still "
              "missing and analyse the recordings joined (the gaps stated), or record it all again\n"
              "  step ID N set --param KEY=VALUE...\n"
              "                                   change a pending step's parameters (SI; VALUE is JSON or text)\n"
              "  edit ID add N KIND | remove N | move N M\n"
              "                                   a custom campaign: add a step of KIND at N (with the template's "
              "defaults), remove step N, move step N to M; only among steps that have not started\n"
              "  run ID --sim PRESET [--seed N] [--time-factor F] [--no-damage]\n"
              "                                   run every pending step on the virtual IMU, unattended, and then the "
              "comparison and verdict on what they stored (see compare); prints the session id last. F is bench "
              "time per wall-clock second (1 real time, 0 as fast as the machine goes).\n\n"
              "Example: imulab-cli campaign new --unit AIS-0042 --template quick")
        .arg(procedure::campaignTemplateNames().join(QStringLiteral(", ")));
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    storecli::addFormatOption(p);
    p.addOption({QStringLiteral("unit"), tr("The unit's serial (new; a filter for list)."), tr("SERIAL")});
    p.addOption({QStringLiteral("template"), tr("new: the template, %1.").arg(procedure::campaignTemplateNames().join(QStringLiteral(", "))),
                 tr("T"), QStringLiteral("paper")});
    p.addOption({QStringLiteral("operator"), tr("Who runs it (default: the login name)."), tr("NAME")});
    p.addOption({QStringLiteral("reason"), tr("step: why (a skip, a failure, a redo, an order exception); run: the reason for "
                                              "any step it must start out of order."),
                 tr("TEXT")});
    p.addOption({QStringLiteral("param"), tr("step … set: a parameter, KEY=VALUE (repeatable)."), tr("KEY=VALUE")});
    p.addOption({QStringLiteral("sim"), tr("run: the virtual IMU preset."), tr("PRESET")});
    p.addOption({QStringLiteral("seed"), tr("run: the virtual IMU's seed."), tr("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("no-damage"), tr("run: the virtual unit after the vibration is the unit before it (a control run).")});
    p.addOption({QStringLiteral("time-factor"), tr("run: bench seconds per wall-clock second (0: unpaced)."), tr("F"),
                 QStringLiteral("1")});
}

QString actorOf(const QCommandLineParser &p)
{
    return p.value(QStringLiteral("operator")).isEmpty() ? store::defaultActor() : p.value(QStringLiteral("operator"));
}

QStringList arguments(const QCommandLineParser &p) { return p.positionalArguments().mid(1); }

qint64 sessionArgument(const QCommandLineParser &p)
{
    const QStringList args = arguments(p);
    bool ok = false;
    const qint64 id = args.isEmpty() ? 0 : args.first().toLongLong(&ok);
    if (!ok || id <= 0)
        throw Failure::usage(tr("give the campaign's session id: campaign %1 ID").arg(p.positionalArguments().first()));
    return id;
}

Campaign openCampaign(const store::Connection &db, qint64 id, const QString &actor)
{
    QString error;
    auto c = Campaign::open(db, id, actor, &error);
    if (!c)
        throw Failure{error};
    return std::move(*c);
}

QString formatSeconds(double s) { return units::formatDuration(s); }

QJsonObject stepJson(const Campaign &c, const store::Step &s)
{
    QJsonArray recordings, results;
    for (const auto &r : c.recordings(s.position))
        recordings.append(r.id);
    for (const auto &r : c.results(s.position)) {
        QJsonObject o{{"id", r.id}, {"kind", store::keyword(r.kind)}};
        if (r.supersedes)
            o.insert(QStringLiteral("supersedes"), *r.supersedes);
        results.append(o);
    }
    return {{"position", s.position},
            {"id", s.id},
            {"kind", store::keyword(s.kind)},
            {"title", procedure::stepTitle(s.kind)},
            {"status", store::keyword(s.status)},
            {"start", s.startedAt},
            {"end", s.endedAt},
            {"operator", s.operatorName},
            {"reason", s.reason},
            {"planned_s", procedure::plannedSeconds(s.kind, s.parameters)},
            {"parameters", s.parameters},
            {"state", s.state},
            {"recordings", recordings},
            {"results", results}};
}

void printLine(const QString &line)
{
    const QByteArray b = (line + QLatin1Char('\n')).toUtf8();
    std::fwrite(b.constData(), 1, std::size_t(b.size()), stdout);
    std::fflush(stdout);
}

int runNew(const QCommandLineParser &p, const Messages &messages)
{
    const QString serial = p.value(QStringLiteral("unit"));
    if (serial.isEmpty())
        throw Failure::usage(tr("campaign new needs --unit SERIAL"));
    const QString name = choiceOption(p, QStringLiteral("template"), procedure::campaignTemplateNames());
    // The first step of a unit's life in the lab: the database and the unit are made when missing, as
    // record and import do, and said so.
    store::OpenOptions creating;
    creating.create = true;
    const auto db = storecli::open(p, messages, creating);
    QString error;
    const auto existing = store::UnitRepository(*db, actorOf(p)).bySerial(serial, &error);
    if (!existing && !error.isEmpty())
        throw Failure{error};
    if (!store::UnitRepository(*db, actorOf(p)).findOrAdd(serial, &error))
        throw Failure{error};
    if (!existing)
        messages.say(tr("added unit %1 to %2").arg(serial, db->path()));
    const auto id = Campaign::create(*db, serial, *procedure::campaignTemplate(name), actorOf(p), &error);
    if (!id)
        throw Failure{error};
    const auto c = openCampaign(*db, *id, actorOf(p));
    messages.say(tr("campaign %1 for unit %2 from the %3 template: %4 steps, %5 planned")
                     .arg(*id)
                     .arg(serial, name)
                     .arg(c.steps().size())
                     .arg(formatSeconds(c.progress().plannedSeconds)));
    printLine(QString::number(*id));
    return Ok;
}

int runList(const QCommandLineParser &p, const Messages &messages)
{
    const auto db = storecli::open(p, messages);
    store::SessionFilter filter;
    QString error;
    if (!p.value(QStringLiteral("unit")).isEmpty()) {
        const auto unit = store::UnitRepository(*db, actorOf(p)).bySerial(p.value(QStringLiteral("unit")), &error);
        if (!unit)
            throw Failure{error.isEmpty() ? tr("no unit with serial %1").arg(p.value(QStringLiteral("unit"))) : error};
        filter.unitId = unit->id;
    }
    std::vector<QJsonObject> rows;
    for (const auto &s : store::SessionRepository(*db, actorOf(p)).list(filter, &error)) {
        const auto c = openCampaign(*db, s.id, actorOf(p));
        const auto progress = c.progress();
        rows.push_back({{"id", s.id},
                        {"unit", c.unitSerial()},
                        {"template", s.templateName},
                        {"status", store::keyword(s.status)},
                        {"done", progress.done},
                        {"steps", progress.total},
                        {"progress", c.summary()},
                        {"planned_s", progress.plannedSeconds},
                        {"remaining_s", progress.remainingSeconds},
                        {"start", s.startedAt}});
    }
    if (!error.isEmpty())
        throw Failure{error};
    if (!storecli::printRows(storecli::format(p),
                             {"id", "unit", "template", "status", "done", "steps", "progress", "planned_s", "remaining_s", "start"},
                             rows))
        throw Failure{tr("standard output could not take the listing")};
    return Ok;
}

int runShow(const QCommandLineParser &p, const Messages &messages)
{
    const auto db = storecli::open(p, messages);
    const auto c = openCampaign(*db, sessionArgument(p), actorOf(p));
    const auto progress = c.progress();
    if (storecli::format(p) == storecli::Format::Json) {
        QJsonArray steps;
        for (const auto &s : c.steps())
            steps.append(stepJson(c, s));
        const QJsonObject o{{"id", c.session().id},
                            {"unit", c.unitSerial()},
                            {"template", c.session().templateName},
                            {"status", store::keyword(c.session().status)},
                            {"operator", c.session().operatorName},
                            {"progress", c.summary()},
                            {"planned_s", progress.plannedSeconds},
                            {"spent_s", progress.spentSeconds},
                            {"remaining_s", progress.remainingSeconds},
                            {"eta", progress.eta ? progress.eta->toString(Qt::ISODate) : QString()},
                            {"next_step", c.nextStep() ? QJsonValue(*c.nextStep()) : QJsonValue()},
                            {"steps", steps}};
        printLine(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)).trimmed());
        return Ok;
    }
    std::vector<QJsonObject> rows;
    for (const auto &s : c.steps()) {
        QJsonObject o = stepJson(c, s);
        QStringList rec, res;
        for (const auto &v : o.value(QStringLiteral("recordings")).toArray())
            rec << QString::number(v.toInteger());
        for (const auto &v : o.value(QStringLiteral("results")).toArray())
            res << QString::number(v.toObject().value(QStringLiteral("id")).toInteger());
        o.insert(QStringLiteral("recordings"), rec.join(QLatin1Char(' ')));
        o.insert(QStringLiteral("results"), res.join(QLatin1Char(' ')));
        rows.push_back(o);
    }
    if (!storecli::printRows(storecli::Format::Csv,
                             {"position", "kind", "status", "start", "end", "planned_s", "reason", "recordings", "results"}, rows))
        throw Failure{tr("standard output could not take the listing")};
    messages.say(tr("campaign %1 (unit %2): %3").arg(c.session().id).arg(c.unitSerial(), c.summary()));
    return Ok;
}

int stepNumber(const QString &text)
{
    bool ok = false;
    const int position = text.toInt(&ok);
    if (!ok || position < 1)
        throw Failure::usage(tr("'%1' is not a step number").arg(text));
    return position;
}

/// --param KEY=VALUE into `parameters`: VALUE as JSON when it parses (a number, an array), else text.
QJsonObject withParameters(QJsonObject parameters, const QStringList &assignments)
{
    for (const QString &a : assignments) {
        const auto eq = a.indexOf(QLatin1Char('='));
        if (eq <= 0)
            throw Failure::usage(tr("--param: '%1' is not KEY=VALUE").arg(a));
        const QString value = a.mid(eq + 1);
        const QJsonDocument doc = QJsonDocument::fromJson(QStringLiteral("[%1]").arg(value).toUtf8());
        parameters.insert(a.left(eq), doc.isArray() && doc.array().size() == 1 ? doc.array().first() : QJsonValue(value));
    }
    return parameters;
}

int runStep(const QCommandLineParser &p, const Messages &messages)
{
    const QStringList args = arguments(p);
    if (args.size() != 3)
        throw Failure::usage(tr("campaign step ID N start|done|fail|skip|set|continue|restart [--reason TEXT] [--param KEY=VALUE]"));
    const int position = stepNumber(args[1]);
    const QString action = args[2];
    if (!QStringList{"start", "done", "fail", "skip", "set", "continue", "restart"}.contains(action))
        throw Failure::usage(tr("'%1' is not start, done, fail, skip, set, continue or restart").arg(action));
    const auto db = storecli::open(p, messages);
    auto c = openCampaign(*db, sessionArgument(p), actorOf(p));
    if (action == QLatin1String("set")) {
        if (!c.step(position))
            throw Failure{tr("campaign %1 has no step %2").arg(c.session().id).arg(position)};
        if (p.values(QStringLiteral("param")).isEmpty())
            throw Failure::usage(tr("campaign step ID N set needs --param KEY=VALUE"));
        QString error;
        if (!c.setParameters(position, withParameters(c.step(position)->parameters, p.values(QStringLiteral("param"))), &error))
            throw Failure{error};
        messages.say(tr("step %1 (%2) now plans %3")
                         .arg(position)
                         .arg(procedure::stepTitle(c.step(position)->kind),
                              formatSeconds(procedure::plannedSeconds(c.step(position)->kind, c.step(position)->parameters))));
        return Ok;
    }
    const QString reason = p.value(QStringLiteral("reason"));
    QString error;
    if (action == QLatin1String("continue") || action == QLatin1String("restart")) {
        const auto cut = c.interruption(position);
        const bool chosen = action == QLatin1String("continue") ? c.continueAfterInterruption(position, &error)
                                                                : c.restartAfterInterruption(position, reason, &error);
        if (!chosen)
            throw Failure{error};
        const auto plan = c.staticPlan(position, &error);
        messages.say(action == QLatin1String("continue")
                         ? tr("step %1 goes on after recording %2: %3 still to record, analysed joined with what was kept")
                               .arg(position)
                               .arg(cut->recording.id)
                               .arg(formatSeconds(plan ? plan->remainingSeconds : 0))
                         : tr("step %1 records again from the start; recording %2 stays with the step, left out of its analysis")
                               .arg(position)
                               .arg(cut->recording.id));
        return Ok;
    }
    const bool moved = action == QLatin1String("start") ? c.start(position, reason, &error)
                       : action == QLatin1String("done") ? c.finish(position, &error)
                       : action == QLatin1String("fail") ? c.fail(position, reason, &error)
                                                         : c.skip(position, reason, &error);
    if (!moved)
        throw Failure{error};
    messages.say(tr("step %1 (%2) is %3; %4")
                     .arg(position)
                     .arg(procedure::stepTitle(c.step(position)->kind), store::keyword(c.step(position)->status), c.summary()));
    return Ok;
}

int runEdit(const QCommandLineParser &p, const Messages &messages)
{
    const QStringList args = arguments(p);
    const QString what = args.value(1);
    const bool add = what == QLatin1String("add"), remove = what == QLatin1String("remove"), move = what == QLatin1String("move");
    if ((add && args.size() != 4) || (remove && args.size() != 3) || (move && args.size() != 4) || !(add || remove || move))
        throw Failure::usage(tr("campaign edit ID add N KIND | remove N | move N M"));
    const qint64 id = sessionArgument(p);
    const int position = stepNumber(args[2]);
    const auto db = storecli::open(p, messages);
    auto c = openCampaign(*db, id, actorOf(p));
    QString error;
    bool ok = false;
    if (add) {
        const auto kind = store::fromKeyword<store::StepKind>(args[3]);
        if (!kind)
            throw Failure::usage(tr("'%1' is not one of %2").arg(args[3], store::keywords<store::StepKind>().join(QStringLiteral(", "))));
        ok = c.addStep(position, *kind, &error);
    } else if (remove) {
        ok = c.removeStep(position, &error);
    } else {
        ok = c.moveStep(position, stepNumber(args[3]), &error);
    }
    if (!ok)
        throw Failure{error};
    QStringList kinds;
    for (const auto &s : c.steps())
        kinds << QStringLiteral("%1 %2").arg(s.position).arg(store::keyword(s.kind));
    messages.say(tr("campaign %1 now has %2 steps: %3").arg(id).arg(c.steps().size()).arg(kinds.join(QStringLiteral(", "))));
    return Ok;
}

int runRun(const QCommandLineParser &p, Messages &messages)
{
    procedure::VirtualRunOptions options;
    options.preset = p.value(QStringLiteral("sim"));
    if (options.preset.isEmpty())
        throw Failure::usage(tr("campaign run needs --sim PRESET: the steps run on the virtual IMU"));
    bool ok = false;
    options.seed = p.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        throw Failure::usage(tr("--seed: '%1' is not a whole number").arg(p.value(QStringLiteral("seed"))));
    options.damage = !p.isSet(QStringLiteral("no-damage"));
    options.timeFactor = p.value(QStringLiteral("time-factor")).toDouble(&ok);
    if (!ok || !(options.timeFactor >= 0))
        throw Failure::usage(tr("--time-factor: '%1' is not a factor ≥ 0").arg(p.value(QStringLiteral("time-factor"))));
    const auto db = storecli::open(p, messages);
    auto c = openCampaign(*db, sessionArgument(p), actorOf(p));
    procedure::VirtualStepRunner runner(*db, c, options);
    Interruption interruption;
    QElapsedTimer wall;
    wall.start();
    QString error;
    for (const auto &s : std::vector<store::Step>(c.steps())) {
        if (s.status == store::StepStatus::Done || s.status == store::StepStatus::Skipped)
            continue;
        if (const auto cut = c.interruption(s.position))
            throw Failure{tr("step %1: recording %2 was interrupted after %3 of %4; choose 'campaign step %5 %1 continue' "
                             "(record the rest, analysed joined) or 'campaign step %5 %1 restart --reason TEXT'")
                              .arg(s.position)
                              .arg(cut->recording.id)
                              .arg(formatSeconds(cut->recordedSeconds), formatSeconds(cut->plannedSeconds))
                              .arg(c.session().id)};
        // A step left running (the app or a run was stopped) goes on; the others start in order.
        if (s.status != store::StepStatus::Running && !c.start(s.position, p.value(QStringLiteral("reason")), &error))
            throw Failure{tr("step %1: %2").arg(s.position).arg(error)};
        messages.say(tr("step %1: %2 (%3 of bench time)").arg(s.position).arg(procedure::stepTitle(s.kind),
                                                                               formatSeconds(procedure::plannedSeconds(s.kind, s.parameters))));
        QElapsedTimer shown;
        shown.start();
        const bool done = runner.run(
            s.position,
            [&](double f, const QString &what) {
                if (shown.elapsed() >= 2000) {
                    shown.restart();
                    messages.say(tr("step %1: %2 %, %3").arg(s.position).arg(int(100 * f)).arg(what));
                }
                return !Interruption::requested();
            },
            &error);
        if (!done)
            throw Failure{Interruption::requested()
                              ? tr("interrupted in step %1; it stays running, and 'campaign run %2' goes on from it")
                                    .arg(s.position)
                                    .arg(c.session().id)
                              : tr("step %1: %2").arg(s.position).arg(error)};
    }
    c.reload(&error);
    messages.say(tr("campaign %1: %2, in %3 of wall-clock time")
                     .arg(c.session().id)
                     .arg(c.summary(), formatSeconds(double(wall.elapsed()) / 1000.0)));
    for (const auto &s : c.steps())
        if (s.kind == store::StepKind::Comparison)
            if (const auto verdict = c.currentResult(s.position, store::ResultKind::Comparison))
                messages.say(tr("verdict: %1 (result %2; imulab-cli compare --session %3 for the figures)")
                                 .arg(verdict->coefficients.value(QStringLiteral("verdict")).toString())
                                 .arg(verdict->id)
                                 .arg(c.session().id));
    printLine(QString::number(c.session().id));
    return Ok;
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString action = p.positionalArguments().first();
    if (!kActions.contains(action))
        throw Failure::usage(tr("'%1' is not one of %2").arg(action, kActions.join(QStringLiteral(", "))));
    messages.speakAs(QStringLiteral("campaign ") + action);
    if (action == QLatin1String("new"))
        return runNew(p, messages);
    if (action == QLatin1String("list"))
        return runList(p, messages);
    if (action == QLatin1String("show"))
        return runShow(p, messages);
    if (action == QLatin1String("step"))
        return runStep(p, messages);
    if (action == QLatin1String("edit"))
        return runEdit(p, messages);
    return runRun(p, messages);
}
} // namespace

/// `imulab-cli campaign new|list|show|step|run`: the reliability procedure for one unit, step by step.
std::unique_ptr<Command> campaignCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("campaign"), tr("Campaigns: the reliability procedure for one unit, step by step"),
                       tr("new|list|show|step|edit|run [ID] [N start|done|fail|skip|set] [--db FILE] [options]"),
                       {{QStringLiteral("ACTION"), {}, tr("say what to do: %1").arg(kActions.join(QStringLiteral(", ")))},
                        {QStringLiteral("ID")},
                        {QStringLiteral("N")},
                        {QStringLiteral("WHAT")},
                        {QStringLiteral("EXTRA")}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
