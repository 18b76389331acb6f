#include "procedure/CampaignRunJob.h"

#include "procedure/Campaign.h"
#include "store/Database.h"

#include <QElapsedTimer>
#include <QLoggingCategory>
#include <QThread>

Q_LOGGING_CATEGORY(lcCampaignRun, "imulab.procedure.campaign.run", QtInfoMsg)

namespace imulab::procedure {

namespace {
/// Progress reports closer than this are dropped (the last one of a step always goes).
constexpr qint64 kProgressIntervalMs = 200;

struct Outcome
{
    bool ok = true;
    bool cancelled = false;
    QString message;
};
} // namespace

CampaignRunJob::CampaignRunJob(QObject *parent) : QObject(parent) {}

CampaignRunJob::~CampaignRunJob()
{
    if (m_thread) {
        cancel();
        m_thread->wait();
    }
}

void CampaignRunJob::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

bool CampaignRunJob::start(const Request &request)
{
    if (m_thread)
        return false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto outcome = std::make_shared<Outcome>();
    auto cancelFlag = m_cancel;
    m_thread = QThread::create([this, request, outcome, cancelFlag] {
        QString error;
        auto db = store::Connection::open(request.databasePath, store::OpenOptions{}, &error);
        if (!db) {
            *outcome = {false, false, error};
            return;
        }
        auto campaign = Campaign::open(*db, request.sessionId, request.actor, &error);
        if (!campaign) {
            *outcome = {false, false, error};
            return;
        }
        VirtualStepRunner runner(*db, *campaign, request.options);
        int position = request.firstPosition;
        while (true) {
            const store::Step *s = campaign->step(position);
            if (!s) {
                *outcome = {false, false, tr("the campaign has no step %1").arg(position)};
                return;
            }
            if (s->status != store::StepStatus::Running && !campaign->start(position, {}, &error)) {
                *outcome = {false, false, tr("step %1: %2").arg(position).arg(error)};
                return;
            }
            qCInfo(lcCampaignRun) << "session" << request.sessionId << "step" << position << "runs, time factor"
                                  << request.options.timeFactor;
            QElapsedTimer shown;
            shown.start();
            const bool done = runner.run(
                position,
                [&](double f, const QString &what) {
                    if (shown.elapsed() >= kProgressIntervalMs || f >= 1.0) {
                        shown.restart();
                        Q_EMIT progress(position, f, what); // queued: this object lives on the GUI thread
                    }
                    return !cancelFlag->load();
                },
                &error);
            if (!done) {
                const bool cancelled = cancelFlag->load();
                *outcome = {false, cancelled,
                            cancelled ? tr("step %1 stopped; it stays running and goes on from where it stood")
                                            .arg(position)
                                      : tr("step %1: %2").arg(position).arg(error)};
                return;
            }
            Q_EMIT stepFinished(position);
            if (!request.runAll)
                return;
            // The next runnable step that may start in order; the rest waits for the technician.
            const auto next = campaign->nextStep();
            if (!next)
                return;
            if (campaign->checkStart(*next).verdict != Campaign::StartCheck::Verdict::Allowed)
                return;
            if (cancelFlag->load()) {
                *outcome = {false, true, tr("stopped after step %1").arg(position)};
                return;
            }
            position = *next;
        }
    });
    connect(m_thread, &QThread::finished, this, [this, outcome] {
        m_thread->deleteLater();
        m_thread = nullptr;
        if (!outcome->ok)
            qCWarning(lcCampaignRun) << outcome->message;
        Q_EMIT finished(outcome->ok, outcome->cancelled, outcome->message);
    });
    m_thread->start(QThread::LowPriority);
    return true;
}

} // namespace imulab::procedure
