#include "procedure/VirtualStepRunner.h"

#include "procedure/SignalResults.h"
#include "procedure/SignalRun.h"
#include "store/RecordingReader.h"

#include "analysis/calibration/Position.h"
#include "analysis/calibration/SixPosition.h"
#include "procedure/AllanJob.h"
#include "procedure/AllanResults.h"
#include "procedure/CampaignComparison.h"
#include "procedure/ReferenceRecording.h"
#include "procedure/SixPositionStepStore.h"
#include "procedure/vibration/Tracker.h"
#include "procedure/vibration/VirtualShaker.h"
#include "sim/Presets.h"
#include "sim/ReferenceAccelerometer.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "units/Duration.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QJsonArray>
#include <QLoggingCategory>
#include <QThread>

#include <cmath>

Q_LOGGING_CATEGORY(lcVirtualRun, "imulab.procedure.virtual", QtInfoMsg)

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::VirtualStepRunner", s); }

using store::StepKind;

bool failWith(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}


constexpr std::size_t kBlockPeriods = 100; ///< samples generated at a time (a second at 100 Hz)

} // namespace

VirtualStepRunner::VirtualStepRunner(const store::Connection &db, Campaign &campaign, VirtualRunOptions options)
    : m_db(db), m_campaign(campaign), m_options(std::move(options))
{
}


void VirtualStepRunner::pace(double benchSeconds)
{
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    if (benchSeconds <= 0 || m_paceStartMs == 0) {
        m_paceStartMs = now;
        return;
    }
    if (m_options.timeFactor <= 0)
        return;
    const qint64 due = m_paceStartMs + qint64(1000.0 * benchSeconds / m_options.timeFactor);
    if (due > now)
        QThread::msleep(static_cast<unsigned long>(due - now));
}

bool VirtualStepRunner::run(int position, const Progress &progress, QString *error)
{
    if (!m_campaign.reload(error))
        return false;
    const store::Step *s = m_campaign.step(position);
    if (!s)
        return failWith(error, tr("the campaign has no step %1").arg(position));
    if (s->status != store::StepStatus::Running)
        return failWith(error, tr("step %1 is not running: start it first").arg(position));
    const store::Step step = *s;
    pace(0);
    bool ok = false;
    switch (step.kind) {
    case StepKind::SixPosition:
    case StepKind::SixPositionAfter: ok = runSixPosition(step, progress, error); break;
    case StepKind::StaticAllan:
    case StepKind::StaticAllanAfter: ok = runStatic(step, progress, error); break;
    case StepKind::SignalTests:
    case StepKind::SignalTestsAfter: ok = runSignalTests(step, progress, error); break;
    case StepKind::Vibration: ok = runVibration(step, progress, error); break;
    case StepKind::Comparison: ok = runComparisonStep(m_db, m_campaign, position, error).has_value(); break;
    }
    // Read back what the run wrote, a stopped run's interrupted recording too.
    QString reloadError;
    const bool reloaded = m_campaign.reload(&reloadError);
    if (!ok)
        return false;
    if (!reloaded)
        return failWith(error, reloadError);
    // The calibration store marks its step done itself; the others are finished here.
    if (m_campaign.step(position)->status == store::StepStatus::Running && !m_campaign.finish(position, error))
        return false;
    qCInfo(lcVirtualRun).noquote() << "campaign" << m_campaign.session().id << "step" << position << "done on the virtual IMU";
    return true;
}

namespace {

/// The unit as it is now: the preset, with the paper's damage scaled by the endurance time credited.
std::optional<sim::ImuModel> currentModel(const Campaign &campaign, const QString &preset, bool damage, QString *error)
{
    const auto model = sim::preset(preset);
    if (!model) {
        failWith(error, tr("no virtual IMU preset \"%1\"").arg(preset));
        return std::nullopt;
    }
    const double credited = campaign.enduranceCredited();
    return damage && credited > 0 ? sim::DamageModel::paperVibration().scaled(credited).apply(*model) : *model;
}

QJsonObject sourceOf(const sim::ImuModel &m, std::uint64_t seed, double timeFactor, double damage)
{
    return {{QStringLiteral("kind"), QStringLiteral("virtual")},
            {QStringLiteral("preset"), m.name},
            {QStringLiteral("seed"), QString::number(seed)},
            {QStringLiteral("damage_fraction"), damage},
            {QStringLiteral("time_factor"), timeFactor},
            {QStringLiteral("demo"), timeFactor != 1.0}};
}

/// A supersession of the step's current result of `kind` when the step is a redo.
std::optional<Supersedes> supersedesFor(const Campaign &c, const store::Step &step, store::ResultKind kind)
{
    const auto old = c.currentResult(step.position, kind);
    if (!old)
        return std::nullopt;
    return Supersedes{old->id, step.reason.isEmpty() ? QObject::tr("the step was redone") : step.reason};
}

} // namespace

bool VirtualStepRunner::runSixPosition(const store::Step &step, const Progress &progress, QString *error)
{
    const auto model = currentModel(m_campaign, m_options.preset, m_options.damage, error);
    if (!model)
        return false;
    const double dwell = step.parameters.value(QStringLiteral("dwell_s")).toDouble(1200);
    const double transition = step.parameters.value(QStringLiteral("transition_s")).toDouble(30);
    const QJsonArray faces = step.parameters.value(QStringLiteral("faces")).toArray();
    const std::uint64_t seed = m_options.seed * 100 + std::uint64_t(step.position);
    sim::VirtualImu imu(*model, sim::Environment::torino(), seed);
    SixPositionStepStore store(m_db, m_campaign.session().unitId, m_campaign.session().id, step.id);
    if (!store.beginRecording(model->sampleRate, model->temperature.enabled, store::SourceKind::Virtual,
                              sourceOf(*model, seed, m_options.timeFactor, m_options.damage ? m_campaign.enduranceCredited() : 0.0), false, error))
        return false;
    const double total = plannedSeconds(step.kind, step.parameters);
    double bench = 0;
    std::vector<calibration::PositionStats> stats;
    for (int i = 0; i < faces.size(); ++i) {
        const auto face = sim::parseFace(faces[i].toString());
        if (!face)
            return failWith(error, tr("step %1: \"%2\" is not a face").arg(step.position).arg(faces[i].toString()));
        sim::Pose pose;
        pose.up = *face;
        auto emit = [&](double seconds, calibration::Channels *acc, calibration::Channels *gyro, std::vector<double> *t) {
            auto periods = static_cast<std::uint64_t>(std::llround(seconds * model->sampleRate));
            SampleBlock b;
            while (periods > 0) {
                const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(periods, kBlockPeriods));
                b.clear();
                imu.generate(n, b);
                periods -= n;
                if (acc)
                    for (std::size_t k = 0; k < b.size(); ++k) {
                        for (int a = 0; a < 3; ++a) {
                            (*acc)[std::size_t(a)].push_back(b.values(a)[k]);
                            (*gyro)[std::size_t(a)].push_back(b.values(3 + a)[k]);
                        }
                        t->push_back(b.t[k]);
                    }
                if (!store.append(b))
                    return failWith(error, tr("the recording of step %1 could not be written").arg(step.position));
                bench += double(n) / model->sampleRate;
                pace(bench);
                if (progress && !progress(bench / total, tr("face %1 of %2 (%3 up)").arg(i + 1).arg(faces.size()).arg(faces[i].toString())))
                    return failWith(error, tr("cancelled"));
            }
            return true;
        };
        if (i == 0) {
            imu.setPose(pose);
        } else {
            imu.moveTo(pose, transition);
            if (!emit(transition, nullptr, nullptr, nullptr))
                return false;
        }
        calibration::Channels acc, gyro;
        std::vector<double> t;
        if (!emit(dwell, &acc, &gyro, &t))
            return false;
        calibration::Section section{faces[i].toString(), 0, t.size(), sim::upAxis(*face)};
        calibration::AcquiredPose pose_{calibration::positionStats(section, acc, gyro, {}), t.front(), t.back(), {}};
        stats.push_back(pose_.stats);
        const auto index = int(std::find(sim::kAllFaces.begin(), sim::kAllFaces.end(), *face) - sim::kAllFaces.begin());
        if (!store.markPose(index, pose_, error))
            return false;
    }
    calibration::SixPositionOptions o;
    const auto env = sim::Environment::torino();
    o.g = env.gravity;
    o.latitude = env.latitude;
    const auto result = calibration::sixPosition(stats, o, error);
    if (!result)
        return false;
    const QJsonObject parameters{{QStringLiteral("procedure"), QStringLiteral("campaign_virtual")},
                                 {QStringLiteral("g"), o.g},
                                 {QStringLiteral("latitude_rad"), env.latitude},
                                 {QStringLiteral("dwell_s"), dwell},
                                 {QStringLiteral("time_factor"), m_options.timeFactor},
                                 {QStringLiteral("source"), QStringLiteral("virtual")}};
    return store.saveResult(*result, parameters, error, supersedesFor(m_campaign, step, store::ResultKind::Calibration))
        .has_value();
}

namespace {

/// A recording of the virtual unit, written as the store's writer does for any source.
class VirtualRecording
{
public:
    VirtualRecording(const store::Connection &db, const Campaign &c, const store::Step &step, const sim::ImuModel &m,
                     const QJsonObject &source, const QString &notes)
        : m_db(db)
    {
        m_row.unitId = c.session().unitId;
        m_row.sessionId = c.session().id;
        m_row.stepId = step.id;
        m_row.sourceKind = store::SourceKind::Virtual;
        m_row.sampleRate = m.sampleRate;
        m_row.hasTemperature = m.temperature.enabled;
        m_row.source = source;
        m_row.notes = notes;
    }
    bool start(QString *error)
    {
        if (!store::RecordingRepository(m_db, store::defaultActor()).create(m_row, error))
            return false;
        store::WriterOptions wo;
        wo.durable = false; // re-creatable from the seed
        m_writer = std::make_unique<store::RecordingWriter>(m_db.path(), m_row.id, wo);
        return m_writer->start(error);
    }
    bool append(const SampleBlock &b) { return m_writer->append(b); }
    void interrupt(const QString &why) { m_writer->endInterrupted(why); }
    bool finish(QString *error) { return m_writer->finish(error); }
    [[nodiscard]] qint64 id() const { return m_row.id; }

private:
    const store::Connection &m_db;
    store::Recording m_row;
    std::unique_ptr<store::RecordingWriter> m_writer;
};

} // namespace

bool VirtualStepRunner::runStatic(const store::Step &step, const Progress &progress, QString *error)
{
    const auto model = currentModel(m_campaign, m_options.preset, m_options.damage, error);
    if (!model)
        return false;
    const auto plan = m_campaign.staticPlan(step.position, error);
    if (!plan)
        return false;
    // Continued after an interruption: a warm-up again, then the time still missing, joined to what
    // was kept.
    const double warmup = step.parameters.value(QStringLiteral("warmup_s")).toDouble();
    const double duration = plan->remainingSeconds;
    const auto face = sim::parseFace(step.parameters.value(QStringLiteral("face")).toString(QStringLiteral("+z")));
    if (!face)
        return failWith(error, tr("step %1: the face \"%2\" is not one of +x … -z").arg(step.position)
                                   .arg(step.parameters.value(QStringLiteral("face")).toString()));
    const std::uint64_t seed = m_options.seed * 100 + std::uint64_t(step.position);
    sim::VirtualImu imu(*model, sim::Environment::torino(), seed);
    sim::Pose pose;
    pose.up = *face;
    imu.setPose(pose);
    const double total = warmup + duration;
    double bench = 0;
    auto run = [&](double seconds, VirtualRecording *into, const QString &what) {
        auto periods = static_cast<std::uint64_t>(std::llround(seconds * model->sampleRate));
        SampleBlock b;
        while (periods > 0) {
            const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(periods, 10 * kBlockPeriods));
            b.clear();
            imu.generate(n, b);
            periods -= n;
            if (into && !into->append(b))
                return failWith(error, tr("the recording of step %1 could not be written").arg(step.position));
            bench += double(n) / model->sampleRate;
            pace(bench);
            if (progress && !progress(0.9 * bench / total, what))
                return failWith(error, tr("cancelled"));
        }
        return true;
    };
    // The warm-up is bench time with the unit powered; nothing of it is analysed.
    if (warmup > 0 && !run(warmup, nullptr, tr("warm-up")))
        return false;
    VirtualRecording rec(m_db, m_campaign, step, *model, sourceOf(*model, seed, m_options.timeFactor, m_options.damage ? m_campaign.enduranceCredited() : 0.0),
                         tr("%1, %2 up").arg(stepTitle(step.kind), step.parameters.value(QStringLiteral("face")).toString()));
    if (!rec.start(error))
        return false;
    const bool recorded = run(duration, &rec, tr("static recording"));
    if (!recorded)
        rec.interrupt(tr("the step was stopped after %1 of %2").arg(units::formatDuration(bench - warmup), units::formatDuration(duration)));
    QString finishError;
    if (!rec.finish(&finishError))
        return failWith(error, finishError);
    if (!recorded)
        return false;
    AllanJob::Request request;
    request.databasePath = m_db.path();
    request.recordingId = rec.id();
    request.joined = plan->joined;
    request.columns = QStringList{"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"};
    request.label = isAfterStep(step.kind) ? tr("after") : tr("before");
    const auto curves = computeAllanCurves(
        request, [&](double f, const QString &channel) { return !progress || progress(0.9 + 0.1 * f, tr("Allan deviation, %1").arg(channel)); },
        error);
    if (!curves)
        return error && error->isEmpty() ? failWith(error, tr("cancelled")) : false;
    return saveAllanResult(m_db.path(), rec.id(), -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           *curves, error, supersedesFor(m_campaign, step, store::ResultKind::Allan))
        .has_value();
}

bool VirtualStepRunner::runSignalTests(const store::Step &step, const Progress &progress, QString *error)
{
    const auto model = currentModel(m_campaign, m_options.preset, m_options.damage, error);
    if (!model)
        return false;
    const QJsonArray runs = step.parameters.value(QStringLiteral("runs")).toArray();
    // A resumed step goes on after the runs it recorded (a redo starts with an empty state).
    QJsonObject state = step.state;
    QJsonArray recorded = state.value(QStringLiteral("recordings")).toArray();
    const double total = std::max(1e-9, plannedSeconds(step.kind, step.parameters));
    double bench = 0;
    for (int i = 0; i < runs.size(); ++i) {
        const QJsonObject r = runs[i].toObject();
        const double seconds = r.value(QStringLiteral("duration_s")).toDouble();
        if (i < recorded.size()) {
            bench += seconds;
            continue;
        }
        const std::uint64_t seed = m_options.seed * 100000 + std::uint64_t(step.position) * 100 + std::uint64_t(i);
        sim::VirtualImu imu(*model, sim::Environment::torino(), seed);
        imu.setPose(sim::Pose{});
        QJsonObject source = sourceOf(*model, seed, m_options.timeFactor, m_options.damage ? m_campaign.enduranceCredited() : 0.0);
        source.insert(QStringLiteral("signal_test"), r);
        const auto run = SignalRun::fromJson(r, error);
        if (!run)
            return false;
        VirtualRecording rec(m_db, m_campaign, step, *model, source, r.value(QStringLiteral("name")).toString());
        if (!rec.start(error))
            return false;
        const double t0 = imu.time();
        const sim::SineMotion motion = run->motion(t0);
        imu.setVibration({motion});
        // In pieces of a tenth of a second, for progress and pace; the motion itself is exact.
        const auto piece = static_cast<std::size_t>(std::max(1.0, std::round(0.1 * model->sampleRate)));
        const auto samples = static_cast<std::size_t>(std::llround(seconds * model->sampleRate));
        SampleBlock b;
        bool ok = true;
        for (std::size_t done = 0; ok && done < samples; done += piece) {
            const std::size_t n = std::min(piece, samples - done);
            b.clear();
            imu.generate(n, b);
            ok = rec.append(b);
            bench += double(n) / model->sampleRate;
            pace(bench);
            if (progress && !progress(bench / total, r.value(QStringLiteral("name")).toString())) {
                rec.interrupt(tr("the step was stopped during this run"));
                rec.finish(nullptr);
                return failWith(error, tr("cancelled"));
            }
        }
        if (!rec.finish(error))
            return false;
        if (!ok)
            return failWith(error, tr("the recording of run %1 could not be written").arg(i + 1));
        // The reference accelerometer beside the unit read the same motion, on its own 1 kHz clock.
        const TimeSeries reference = sim::readReference({motion}, run->axis, t0, seconds, seed);
        const auto referenceId = storeReferenceRecording(m_db, m_campaign, step.position, i, *run, reference, store::SourceKind::Virtual,
                                                         {{QStringLiteral("kind"), QStringLiteral("virtual reference accelerometer")},
                                                          {QStringLiteral("seed"), QString::number(seed)}},
                                                         error);
        if (!referenceId)
            return false;
        // Measured as the bench window measures a run, from what was stored.
        const auto stored = store::readRecording(m_db, rec.id(), error, nullptr, kAccChannels | kTimeChannel);
        const auto storedReference = readReferenceRecording(m_db, *referenceId, run->axis, error);
        const auto figures = stored && storedReference ? analyseSignalRun(*run, *stored, error, &*storedReference) : std::nullopt;
        if (!figures || !saveSignalTestResult(m_db, m_campaign, step.position, rec.id(), r, *run, *figures, error, referenceId))
            return false;
        recorded.append(rec.id());
        state.insert(QStringLiteral("recordings"), recorded);
        state.insert(QStringLiteral("runs_done"), recorded.size());
        // Run index → recording, as the bench's signal-test window notes them.
        QJsonObject byRun = state.value(QStringLiteral("run_recordings")).toObject();
        byRun.insert(QString::number(i), rec.id());
        state.insert(QStringLiteral("run_recordings"), byRun);
        QJsonObject references = state.value(QStringLiteral("run_references")).toObject();
        references.insert(QString::number(i), *referenceId);
        state.insert(QStringLiteral("run_references"), references);
        if (!m_campaign.setState(step.position, state, error))
            return false;
    }
    return true;
}

bool VirtualStepRunner::runVibration(const store::Step &step, const Progress &progress, QString *error)
{
    // The virtual shaker runs the plan at full level and logs what a controller would, on the
    // schedule's own clock from now (a demo's clock runs ahead of the wall's by its time factor).
    auto tracker = vibration::Tracker::open(m_db, step.id, step.parameters, m_campaign.actor(), error);
    if (!tracker)
        return false;
    vibration::VirtualShaker shaker(tracker->plan());
    QDateTime origin = QDateTime::currentDateTimeUtc();
    for (const auto &e : tracker->events())
        origin = std::max(origin, e.utc);
    const double planned = std::max(1e-9, tracker->plan().plannedSeconds());
    pace(0);
    for (auto e = shaker.next(tracker->events(), origin); e; e = shaker.next(tracker->events(), origin)) {
        // The shaker time passes (paced) in slices, so a cancel or a progress bar see it move.
        const double from = std::max<qint64>(0, origin.msecsTo(tracker->events().empty() ? origin : tracker->events().back().utc)) / 1e3;
        const double to = std::max<qint64>(0, origin.msecsTo(e->utc)) / 1e3;
        constexpr int kSlices = 20;
        for (int k = 1; k <= kSlices && to > from; ++k) {
            const double bench = from + (to - from) * k / kSlices;
            pace(bench);
            const auto now = vibration::replay(tracker->plan(), tracker->events(), origin.addMSecs(qint64(bench * 1e3)));
            const QString what = now.current ? QStringLiteral("%1 %2").arg(vibration::axisName(now.sections[std::size_t(*now.current)].section.axis),
                                                                            vibration::sectionName(now.sections[std::size_t(*now.current)].section.kind))
                                             : tr("between sections");
            if (progress && !progress(now.creditedSeconds / planned, what)) {
                // The run stops at the shaker as an operator stop would: an undertest, resumed next time.
                if (now.current) {
                    vibration::Event stop;
                    stop.utc = origin.addMSecs(qint64(bench * 1e3));
                    stop.operatorName = vibration::VirtualShaker::operatorName();
                    stop.axis = now.sections[std::size_t(*now.current)].section.axis;
                    stop.section = now.sections[std::size_t(*now.current)].section.kind;
                    stop.type = vibration::EventType::Abort;
                    stop.reason = vibration::Reason::Operator;
                    stop.text = tr("the virtual run was cancelled");
                    QString ignored;
                    tracker->log(stop, &ignored);
                }
                return failWith(error, tr("cancelled"));
            }
        }
        if (!tracker->log(*e, error))
            return false;
        shaker.logged(*e);
    }
    const auto end = tracker->state(tracker->events().empty() ? origin : tracker->events().back().utc);
    if (end.remainingSeconds > 0)
        return failWith(error, tr("the vibration schedule stopped with %1 still to credit: %2")
                                   .arg(units::formatDuration(end.remainingSeconds), end.warnings.join(QStringLiteral("; "))));
    return true;
}

} // namespace imulab::procedure
