#include "procedure/Campaign.h"

#include "procedure/StepParameters.h"

#include "store/Database.h"
#include "units/Duration.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::Campaign", s); }

using store::StepKind;
using store::StepStatus;

bool ended(StepStatus s) { return s == StepStatus::Done || s == StepStatus::Skipped; }

bool failWith(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

QDateTime parseTime(const QString &iso)
{
    QDateTime t = QDateTime::fromString(iso, Qt::ISODateWithMs);
    if (!t.isValid())
        t = QDateTime::fromString(iso, Qt::ISODate);
    return t;
}

std::optional<int> firstOpen(const store::Session &session)
{
    for (const auto &s : session.steps)
        if (!ended(s.status))
            return s.position;
    return std::nullopt;
}

const store::Step *stepAt(const store::Session &session, int position)
{
    for (const auto &s : session.steps)
        if (s.position == position)
            return &s;
    return nullptr;
}

} // namespace

std::optional<qint64> Campaign::create(const store::Connection &db, const QString &unitSerial, const CampaignTemplate &plan,
                                       const QString &operatorName, QString *error)
{
    QString e;
    const auto unit = store::UnitRepository(db, operatorName).bySerial(unitSerial, &e);
    if (!unit) {
        failWith(error, e.isEmpty() ? tr("no unit with serial %1 in this lab database; add it first").arg(unitSerial) : e);
        return std::nullopt;
    }
    if (plan.steps.empty()) {
        failWith(error, tr("a campaign needs at least one step"));
        return std::nullopt;
    }
    store::Session s;
    s.unitId = unit->id;
    s.operatorName = operatorName;
    s.templateName = plan.name;
    int position = 1;
    for (const auto &p : plan.steps) {
        store::Step st;
        st.position = position++;
        st.kind = p.kind;
        st.parameters = p.parameters;
        s.steps.push_back(st);
    }
    return store::SessionRepository(db, operatorName).add(s, error);
}

std::optional<Campaign> Campaign::open(const store::Connection &db, qint64 sessionId, const QString &actor, QString *error)
{
    Campaign c(db, actor);
    c.m_session.id = sessionId;
    if (!c.reload(error))
        return std::nullopt;
    return c;
}

bool Campaign::reload(QString *error)
{
    QString e;
    const auto s = store::SessionRepository(*m_db, m_actor).byId(m_session.id, &e);
    if (!s)
        return failWith(error, e.isEmpty() ? tr("no campaign (session) with id %1").arg(m_session.id) : e);
    m_session = *s;
    m_recordings.reset();
    m_results.reset();
    const auto unit = store::UnitRepository(*m_db, m_actor).byId(s->unitId);
    m_serial = unit ? unit->serial : QString();
    return true;
}

const store::Step *Campaign::step(int position) const { return stepAt(m_session, position); }

const store::Step *Campaign::existing(int position, QString *error) const
{
    const store::Step *s = step(position);
    if (!s)
        failWith(error, tr("the campaign has no step %1").arg(position));
    return s;
}

std::optional<int> Campaign::nextStep() const { return firstOpen(m_session); }

std::optional<int> Campaign::runningStep() const
{
    for (const auto &s : m_session.steps)
        if (s.status == StepStatus::Running)
            return s.position;
    return std::nullopt;
}

bool Campaign::complete() const { return !m_session.steps.empty() && !nextStep(); }

Campaign::StartCheck Campaign::checkStart(int position) const
{
    using V = StartCheck::Verdict;
    const store::Step *s = step(position);
    if (!s)
        return {V::Refused, tr("the campaign has no step %1").arg(position)};
    if (s->status == StepStatus::Running)
        return {V::Refused, tr("step %1 is already running").arg(position)};
    if (const auto r = runningStep())
        return {V::Refused, tr("step %1 (%2) is running: finish, fail or skip it first").arg(*r).arg(stepTitle(step(*r)->kind))};
    if (s->status == StepStatus::Done)
        return {V::NeedsReason, tr("step %1 is done: redoing it keeps its results, superseded by the new ones").arg(position)};
    if (s->status == StepStatus::Skipped)
        return {V::NeedsReason, tr("step %1 was skipped (%2)").arg(position).arg(s->reason)};
    if (isAfterStep(s->kind)) {
        const auto vibration = std::find_if(m_session.steps.begin(), m_session.steps.end(),
                                            [](const store::Step &x) { return x.kind == StepKind::Vibration; });
        if (vibration != m_session.steps.end() && vibration->status != StepStatus::Done)
            return {V::NeedsReason, tr("the vibration (step %1) is not complete: an after-vibration characterisation now "
                                       "would not measure what the vibration did")
                                        .arg(vibration->position)};
    }
    for (const auto &earlier : m_session.steps)
        if (earlier.position < position && !ended(earlier.status))
            return {V::NeedsReason, tr("step %1 (%2) before it is not done").arg(earlier.position).arg(stepTitle(earlier.kind))};
    return {};
}

bool Campaign::setStatus(int position, StepStatus status, const QString &reason, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    store::SessionRepository sessions(*m_db, m_actor);
    if (!sessions.setStepStatus(s->id, status, reason, m_actor, error))
        return false;
    if (!reload(error))
        return false;
    // The session follows its steps: running from the first start, complete when nothing is left.
    const auto target = complete() ? store::SessionStatus::Complete : store::SessionStatus::Running;
    if (m_session.status != target && m_session.status != store::SessionStatus::Aborted) {
        if (!sessions.setStatus(m_session.id, target, error))
            return false;
        return reload(error);
    }
    return true;
}

bool Campaign::start(int position, const QString &reason, QString *error)
{
    const StartCheck c = checkStart(position);
    if (c.verdict == StartCheck::Verdict::Refused)
        return failWith(error, c.why);
    if (c.verdict == StartCheck::Verdict::NeedsReason && reason.trimmed().isEmpty())
        return failWith(error, tr("%1; give a reason to go on").arg(c.why));
    // A redo (or a retry after a failure) starts from nothing; what the earlier run did stays in the
    // audit log, its recordings and results in the store.
    if (step(position)->status != StepStatus::Pending && !step(position)->state.isEmpty() && !setState(position, {}, error))
        return false;
    return setStatus(position, StepStatus::Running, c.verdict == StartCheck::Verdict::NeedsReason ? reason.trimmed() : QString(),
                     error);
}

bool Campaign::finish(int position, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    if (s->status != StepStatus::Running)
        return failWith(error, tr("step %1 is %2, not running: start it first").arg(position).arg(store::keyword(s->status)));
    return setStatus(position, StepStatus::Done, {}, error);
}

bool Campaign::fail(int position, const QString &reason, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    if (s->status != StepStatus::Running)
        return failWith(error, tr("step %1 is %2, not running").arg(position).arg(store::keyword(s->status)));
    if (reason.trimmed().isEmpty())
        return failWith(error, tr("say why step %1 failed").arg(position));
    return setStatus(position, StepStatus::Failed, reason.trimmed(), error);
}

bool Campaign::skip(int position, const QString &reason, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    if (s->status == StepStatus::Done)
        return failWith(error, tr("step %1 is done; to replace its results, redo it").arg(position));
    if (s->status == StepStatus::Skipped)
        return failWith(error, tr("step %1 is already skipped").arg(position));
    if (reason.trimmed().isEmpty())
        return failWith(error, tr("skipping step %1 needs a reason").arg(position));
    return setStatus(position, StepStatus::Skipped, reason.trimmed(), error);
}

bool Campaign::setParameters(int position, const QJsonObject &parameters, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    // A started step's refusal is the store's ("has started"), whatever the values.
    if (const QStringList problems = checkStepParameters(s->kind, parameters);
        s->status == store::StepStatus::Pending && !problems.isEmpty())
        return failWith(error, tr("step %1 (%2): %3").arg(position).arg(stepTitle(s->kind), problems.join(QStringLiteral("; "))));
    return store::SessionRepository(*m_db, m_actor).setStepParameters(s->id, parameters, error) && reload(error);
}

bool Campaign::addStep(int position, store::StepKind kind, QString *error)
{
    return store::SessionRepository(*m_db, m_actor)
               .insertStep(m_session.id, position, kind, defaultParameters(kind, m_session.templateName), error)
               .has_value() &&
           reload(error);
}

bool Campaign::removeStep(int position, QString *error)
{
    return existing(position, error) && store::SessionRepository(*m_db, m_actor).removeStep(m_session.id, position, error) &&
           reload(error);
}

bool Campaign::moveStep(int from, int to, QString *error)
{
    return existing(from, error) && existing(to, error) &&
           store::SessionRepository(*m_db, m_actor).moveStep(m_session.id, from, to, error) && reload(error);
}

bool Campaign::setState(int position, const QJsonObject &state, QString *error)
{
    const store::Step *s = existing(position, error);
    if (!s)
        return false;
    return store::SessionRepository(*m_db, m_actor).setStepState(s->id, state, error) && reload(error);
}

namespace {

std::vector<qint64> idsIn(const QJsonObject &state, const char *key)
{
    std::vector<qint64> out;
    for (const auto &v : state.value(QLatin1String(key)).toArray())
        out.push_back(qint64(v.toDouble()));
    return out;
}

bool isStatic(StepKind k) { return k == StepKind::StaticAllan || k == StepKind::StaticAllanAfter; }

/// Seconds of samples a recording holds.
double recordedSeconds(const store::Recording &r)
{
    return r.tFirst && r.tLast && r.sampleRate > 0 ? *r.tLast - *r.tFirst + 1.0 / r.sampleRate : 0.0;
}

} // namespace

std::optional<Campaign::Interruption> Campaign::interruption(int position) const
{
    const store::Step *s = step(position);
    if (!s || !isStatic(s->kind) || s->status != StepStatus::Running)
        return std::nullopt;
    // This run's recordings only: a redo's earlier ones, which ended before it started, belong to
    // the run it replaced. (Their start says less: one made faster than real time starts its span
    // before it was stored.)
    const QDateTime since = QDateTime::fromString(s->startedAt, Qt::ISODateWithMs);
    std::optional<store::Recording> last;
    for (const auto &r : recordings(position)) {
        const QDateTime ended = QDateTime::fromString(r.endedAt, Qt::ISODateWithMs);
        if (!since.isValid() || !ended.isValid() || ended >= since)
            last = r;
    }
    if (!last || last->status != store::RecordingStatus::Interrupted)
        return std::nullopt;
    const auto joined = idsIn(s->state, "joined_recordings"), excluded = idsIn(s->state, "excluded_recordings");
    const auto decided = [&](qint64 id) {
        return std::find(joined.begin(), joined.end(), id) != joined.end() ||
               std::find(excluded.begin(), excluded.end(), id) != excluded.end();
    };
    if (decided(last->id))
        return std::nullopt;
    Interruption i;
    i.recording = *last;
    i.plannedSeconds = s->parameters.value(QStringLiteral("duration_s")).toDouble();
    i.recordedSeconds = s->state.value(QStringLiteral("recorded_s")).toDouble() + recordedSeconds(*last);
    return i;
}

bool Campaign::continueAfterInterruption(int position, QString *error)
{
    const auto i = interruption(position);
    if (!i)
        return failWith(error, tr("step %1 has no interrupted recording to continue").arg(position));
    QJsonObject state = step(position)->state;
    QJsonArray joined = state.value(QStringLiteral("joined_recordings")).toArray();
    joined.append(i->recording.id);
    state[QStringLiteral("joined_recordings")] = joined;
    state[QStringLiteral("recorded_s")] = i->recordedSeconds;
    return setState(position, state, error);
}

bool Campaign::restartAfterInterruption(int position, const QString &reason, QString *error)
{
    const auto i = interruption(position);
    if (!i)
        return failWith(error, tr("step %1 has no interrupted recording to restart after").arg(position));
    if (reason.trimmed().isEmpty())
        return failWith(error, tr("restarting the recording of step %1 needs a reason").arg(position));
    // What was joined so far is left out too: the step records its whole time again.
    QJsonObject state = step(position)->state;
    QJsonArray excluded = state.value(QStringLiteral("excluded_recordings")).toArray();
    for (qint64 id : idsIn(state, "joined_recordings"))
        excluded.append(id);
    excluded.append(i->recording.id);
    state[QStringLiteral("excluded_recordings")] = excluded;
    state.remove(QStringLiteral("joined_recordings"));
    state.remove(QStringLiteral("recorded_s"));
    state[QStringLiteral("restart_reason")] = reason.trimmed();
    return setState(position, state, error);
}

std::optional<Campaign::StaticPlan> Campaign::staticPlan(int position, QString *why) const
{
    const store::Step *s = step(position);
    if (!s || !isStatic(s->kind)) {
        failWith(why, tr("step %1 is not a static recording").arg(position));
        return std::nullopt;
    }
    if (const auto i = interruption(position)) {
        failWith(why, tr("the recording of step %1 (recording %2) was interrupted after %3 of %4: continue with a new "
                         "recording or restart it first")
                          .arg(position)
                          .arg(i->recording.id)
                          .arg(units::formatDuration(i->recordedSeconds), units::formatDuration(i->plannedSeconds)));
        return std::nullopt;
    }
    StaticPlan plan;
    plan.joined = idsIn(s->state, "joined_recordings");
    plan.remainingSeconds = std::max(0.0, s->parameters.value(QStringLiteral("duration_s")).toDouble() -
                                              s->state.value(QStringLiteral("recorded_s")).toDouble());
    return plan;
}

std::vector<store::Recording> Campaign::recordings(int position, QString *error) const
{
    const store::Step *s = step(position);
    std::vector<store::Recording> out;
    if (!s)
        return out;
    // The session's recordings are read once per reload(), not once per step asked about.
    if (!m_recordings) {
        store::RecordingFilter f;
        f.sessionId = m_session.id;
        QString e;
        auto all = store::RecordingRepository(*m_db, m_actor).list(f, &e);
        if (!e.isEmpty()) {
            failWith(error, e);
            return out;
        }
        m_recordings = std::move(all);
    }
    for (const auto &r : *m_recordings)
        if (r.stepId && *r.stepId == s->id)
            out.push_back(r);
    return out;
}

std::vector<store::Result> Campaign::results(int position, QString *error) const
{
    const store::Step *s = step(position);
    std::vector<store::Result> out;
    if (!s)
        return out;
    if (!m_results) {
        QString e;
        auto all = store::ResultRepository(*m_db, m_actor).forUnit(m_session.unitId, false, &e);
        if (!e.isEmpty()) {
            failWith(error, e);
            return out;
        }
        m_results = std::move(all);
    }
    for (const auto &r : *m_results)
        if (r.stepId && *r.stepId == s->id)
            out.push_back(r);
    return out;
}

std::optional<store::Result> Campaign::currentResult(int position, store::ResultKind kind) const
{
    return currentResult(position, kind, [](const store::Result &) { return true; });
}

std::optional<store::Result> Campaign::currentResult(int position, store::ResultKind kind,
                                                     const std::function<bool(const store::Result &)> &which) const
{
    const auto current = currentResults(position, kind);
    for (auto it = current.rbegin(); it != current.rend(); ++it)
        if (which(*it))
            return *it;
    return std::nullopt;
}

std::vector<store::Result> Campaign::currentResults(int position, store::ResultKind kind) const
{
    const auto all = results(position);
    std::vector<store::Result> out;
    for (const auto &r : all)
        if (r.kind == kind && std::none_of(all.begin(), all.end(), [&](const store::Result &o) { return o.supersedes == r.id; }))
            out.push_back(r);
    return out;
}


Campaign::Progress campaignProgress(const store::Session &session, const QDateTime &now)
{
    Campaign::Progress p;
    p.total = int(session.steps.size());
    const bool complete = !session.steps.empty() && !firstOpen(session);
    QDateTime first, last;
    const store::Step *running = nullptr;
    for (const auto &s : session.steps) {
        const double planned = plannedSeconds(s.kind, s.parameters);
        p.plannedSeconds += planned;
        if (ended(s.status))
            ++p.done;
        const QDateTime started = parseTime(s.startedAt), stopped = parseTime(s.endedAt);
        if (started.isValid() && (!first.isValid() || started < first))
            first = started;
        if (stopped.isValid() && (!last.isValid() || stopped > last))
            last = stopped;
        if (ended(s.status))
            continue;
        if (s.status == StepStatus::Running && started.isValid()) {
            running = &s;
            const double credited = s.kind == StepKind::Vibration ? s.state.value(QStringLiteral("credited_s")).toDouble()
                                                                  : double(started.secsTo(now));
            p.remainingSeconds += std::max(0.0, planned - credited);
        } else {
            p.remainingSeconds += planned;
        }
    }
    if (first.isValid())
        p.spentSeconds = double(first.secsTo(complete && last.isValid() ? last : now));
    if (running) {
        p.current = running->kind == StepKind::Vibration ? tr("vibration %1").arg(currentVibrationSection(*running)).trimmed()
                                                         : stepTitle(running->kind).toLower();
    } else if (const auto n = firstOpen(session)) {
        p.current = tr("next: %1").arg(stepTitle(stepAt(session, *n)->kind).toLower());
    }
    if (!complete)
        p.eta = now.addSecs(qint64(p.remainingSeconds));
    return p;
}

QString campaignSummary(const store::Session &session)
{
    const Campaign::Progress p = campaignProgress(session);
    const QString steps = tr("%1/%2 steps").arg(p.done).arg(p.total);
    if (p.total > 0 && p.done == p.total)
        return tr("%1, complete").arg(steps);
    return p.current.isEmpty() ? steps : tr("%1, %2").arg(steps, p.current);
}

Campaign::Progress Campaign::progress(const QDateTime &now) const { return campaignProgress(m_session, now); }

QString Campaign::summary() const { return campaignSummary(m_session); }

double Campaign::enduranceCredited() const
{
    double planned = 0, credited = 0;
    for (const auto &s : m_session.steps) {
        if (s.kind != StepKind::Vibration)
            continue;
        const QJsonArray sections = s.parameters.value(QStringLiteral("sections")).toArray();
        const QJsonArray done = s.state.value(QStringLiteral("sections")).toArray();
        for (int i = 0; i < sections.size(); ++i) {
            const QJsonObject sec = sections[i].toObject();
            if (sec.value(QStringLiteral("kind")).toString() != QLatin1String("endurance"))
                continue;
            planned += sec.value(QStringLiteral("duration_s")).toDouble();
            if (i < done.size())
                credited += done[i].toObject().value(QStringLiteral("credited_s")).toDouble();
        }
    }
    return planned > 0 ? std::clamp(credited / planned, 0.0, 1.0) : 0.0;
}

QString currentVibrationSection(const store::Step &step)
{
    const QJsonArray sections = step.parameters.value(QStringLiteral("sections")).toArray();
    const QJsonArray done = step.state.value(QStringLiteral("sections")).toArray();
    for (int i = 0; i < sections.size(); ++i) {
        const QJsonObject sec = sections[i].toObject();
        const double credited = i < done.size() ? done[i].toObject().value(QStringLiteral("credited_s")).toDouble() : 0.0;
        if (credited < sec.value(QStringLiteral("duration_s")).toDouble())
            return QStringLiteral("%1 %2").arg(sec.value(QStringLiteral("axis")).toString(), sec.value(QStringLiteral("kind")).toString());
    }
    return {};
}

} // namespace imulab::procedure
