#include "procedure/BenchStaticStep.h"

#include "acquisition/Recorder.h"
#include "procedure/AllanJob.h"
#include "procedure/AllanResults.h"
#include "procedure/Campaign.h"
#include "store/Database.h"
#include "units/Duration.h"

#include <QLoggingCategory>
#include <QTimer>

#include <cmath>

#include <limits>

Q_LOGGING_CATEGORY(lcBenchStatic, "imulab.procedure.bench", QtInfoMsg)

namespace imulab::procedure {

namespace {
constexpr int kTickMs = 250; ///< progress and the end of a phase are checked this often
}

BenchStaticStep::BenchStaticStep(const store::Connection &db, acquisition::Recorder *recorder,
                                 std::function<bool(QString *)> startRecording, QObject *parent)
    : QObject(parent), m_db(db), m_recorder(recorder), m_startRecording(std::move(startRecording)), m_timer(new QTimer(this)),
      m_job(new AllanJob(this))
{
    m_timer->setInterval(kTickMs);
    connect(m_timer, &QTimer::timeout, this, &BenchStaticStep::tick);
    connect(m_recorder, &acquisition::Recorder::stopped, this, &BenchStaticStep::recordingStopped);
    connect(m_job, &AllanJob::finished, this, &BenchStaticStep::analysed);
    connect(m_job, &AllanJob::failed, this, [this](const QString &why) {
        end(false, tr("the Allan deviation of recording %1 could not be computed: %2").arg(m_recordingId).arg(why));
    });
    connect(m_job, &AllanJob::cancelled, this, [this] { end(false, tr("stopped while the Allan deviation was computed")); });
    connect(m_job, &AllanJob::progress, this, [this](int percent, const QString &what) {
        Q_EMIT progress(0.95 + 0.05 * percent / 100.0, tr("Allan deviation, %1").arg(what), 0);
    });
}

BenchStaticStep::~BenchStaticStep() { m_job->cancel(); }

bool BenchStaticStep::start(Campaign &campaign, int position, QString *error)
{
    if (isRunning()) {
        *error = tr("a bench step is already running");
        return false;
    }
    const store::Step *s = campaign.step(position);
    if (!s || (s->kind != store::StepKind::StaticAllan && s->kind != store::StepKind::StaticAllanAfter)) {
        *error = tr("step %1 is not a static recording").arg(position);
        return false;
    }
    if (s->status != store::StepStatus::Running) {
        *error = tr("step %1 is not running: start it first").arg(position);
        return false;
    }
    if (m_recorder->isRecording()) {
        *error = tr("the bench is recording already; stop that recording first");
        return false;
    }
    m_campaign = &campaign;
    m_position = position;
    m_warmup = s->parameters.value(QStringLiteral("warmup_s")).toDouble();
    // After an interruption the technician chose to continue: the warm-up again (the unit may have
    // been off), then only the time still missing, the recordings so far joined in the analysis.
    // Undecided, nothing starts.
    const auto plan = campaign.staticPlan(position, error);
    if (!plan)
        return false;
    m_joined = plan->joined;
    m_duration = plan->remainingSeconds;
    if (!(m_duration > 0)) {
        *error = tr("step %1 plans no recording time (duration_s)").arg(position);
        return false;
    }
    m_recordingId = 0;
    m_cancelled = false;
    m_phase = Phase::WarmUp;
    m_clock.start();
    m_timer->start();
    qCInfo(lcBenchStatic) << "campaign" << campaign.session().id << "step" << position << "warm-up" << m_warmup << "s, then"
                          << m_duration << "s";
    tick();
    return true;
}

void BenchStaticStep::cancel()
{
    m_cancelled = true;
    switch (m_phase) {
    case Phase::Idle: return;
    case Phase::WarmUp: end(false, tr("stopped during the warm-up")); return;
    case Phase::Recording: // recordingStopped() ends it
        m_recorder->stop(tr("the static step was stopped after %1 of %2")
                             .arg(units::formatDuration(std::floor(double(m_clock.elapsed()) / 1000.0)), units::formatDuration(m_duration)));
        return;
    case Phase::Analysing: m_job->cancel(); return;
    }
}

void BenchStaticStep::tick()
{
    const double elapsed = double(m_clock.elapsed()) / 1000.0;
    const double total = m_warmup + m_duration;
    if (m_phase == Phase::WarmUp) {
        if (elapsed >= m_warmup) {
            beginRecording();
            return;
        }
        Q_EMIT progress(0.95 * elapsed / total, tr("warm-up: %1 left").arg(units::formatDuration(std::ceil(m_warmup - elapsed))),
                        m_warmup - elapsed + m_duration);
    } else if (m_phase == Phase::Recording) {
        if (elapsed >= m_duration) {
            m_timer->stop();
            m_recorder->stop(); // recordingStopped() goes on
            return;
        }
        Q_EMIT progress(0.95 * (m_warmup + elapsed) / total,
                        tr("recording: %1 of %2").arg(units::formatDuration(std::floor(elapsed)), units::formatDuration(m_duration)),
                        m_duration - elapsed);
    }
}

void BenchStaticStep::beginRecording()
{
    QString error;
    if (!m_startRecording(&error)) {
        end(false, tr("the recording could not start: %1").arg(error));
        return;
    }
    m_recordingId = m_recorder->recordingId();
    m_phase = Phase::Recording;
    m_clock.start();
}

void BenchStaticStep::recordingStopped(bool ok, const QString &message, qint64 recordingId)
{
    if (m_phase != Phase::Recording || recordingId != m_recordingId)
        return; // another recording of the bench
    m_timer->stop();
    if (m_cancelled) {
        end(false, tr("stopped after %1 of %2; recording %3 is kept").arg(units::formatDuration(double(m_clock.elapsed()) / 1000.0),
                                                                         units::formatDuration(m_duration))
                       .arg(recordingId));
        return;
    }
    if (!ok) {
        end(false, tr("recording %1 lost data on its way to the database: %2").arg(recordingId).arg(message));
        return;
    }
    AllanJob::Request request;
    request.databasePath = m_db.path();
    request.recordingId = recordingId;
    request.joined = m_joined;
    request.columns = QStringList{"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"};
    const store::Step *s = m_campaign->step(m_position);
    request.label = s && isAfterStep(s->kind) ? tr("after") : tr("before");
    m_phase = Phase::Analysing;
    if (!m_job->start(request))
        end(false, tr("an Allan computation is still busy"));
}

void BenchStaticStep::analysed(const AllanCurves &curves)
{
    if (m_phase != Phase::Analysing)
        return;
    QString error;
    if (!m_campaign->reload(&error)) {
        end(false, error);
        return;
    }
    const store::Step *s = m_campaign->step(m_position);
    std::optional<Supersedes> supersedes;
    if (const auto old = m_campaign->currentResult(m_position, store::ResultKind::Allan))
        supersedes = Supersedes{old->id, s && !s->reason.isEmpty() ? s->reason : tr("the step was redone")};
    const auto id = saveAllanResult(m_db.path(), m_recordingId, -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::infinity(), curves, &error, supersedes);
    if (!id) {
        end(false, tr("the Allan result of recording %1 was not stored: %2").arg(m_recordingId).arg(error));
        return;
    }
    if (!m_campaign->reload(&error) || !m_campaign->finish(m_position, &error)) {
        end(false, error);
        return;
    }
    end(true, tr("recording %1 and its Allan result %2 stored; step %3 done").arg(m_recordingId).arg(*id).arg(m_position));
}

void BenchStaticStep::end(bool ok, const QString &message)
{
    m_timer->stop();
    m_phase = Phase::Idle;
    if (ok)
        qCInfo(lcBenchStatic).noquote() << message;
    else
        qCWarning(lcBenchStatic).noquote() << message;
    Q_EMIT finished(ok, message);
}

} // namespace imulab::procedure
