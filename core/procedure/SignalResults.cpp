#include "procedure/SignalResults.h"

#include "procedure/Campaign.h"
#include "procedure/StepResult.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"

#include <QCoreApplication>

namespace imulab::procedure {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::SignalResults", s); }
}

std::optional<store::Result> currentSignalTestResult(const Campaign &campaign, int position, const QString &runName)
{
    return campaign.currentResult(position, store::ResultKind::SignalTest, [&](const store::Result &r) {
        return r.parameters.value(QStringLiteral("run")).toObject().value(QStringLiteral("name")).toString() == runName;
    });
}

std::optional<qint64> saveSignalTestResult(const store::Connection &db, const Campaign &campaign, int position,
                                           qint64 recordingId, const QJsonObject &plan, const SignalRun &run,
                                           const SignalRunFigures &figures, QString *error, std::optional<qint64> referenceId,
                                           const QString &reason)
{
    const auto recording = store::RecordingRepository(db, store::defaultActor()).byId(recordingId, error);
    if (!recording)
        return std::nullopt;
    store::Result r;
    r.kind = store::ResultKind::SignalTest;
    r.unitId = recording->unitId;
    r.sessionId = recording->sessionId;
    r.stepId = recording->stepId;
    r.parameters = {{QStringLiteral("run"), plan},
                    {QStringLiteral("fit"), run.kind == SignalRun::Kind::Sine
                                                ? QStringLiteral("IEEE 1057 4-parameter, from the commanded frequency")
                                                : QStringLiteral("IEEE 1057 3-parameter chirp per 1 s window, the law from the sweep's estimated start")},
                    {QStringLiteral("windows"), run.kind == SignalRun::Kind::Sine
                                                    ? QStringLiteral("whole cycles, at least 1 s and 5 cycles")
                                                    : QStringLiteral("1 s, stepped by 0.5 s")},
                    {QStringLiteral("harmonics"), 5},
                    {QStringLiteral("units"), QStringLiteral("m/s², Hz, rad; ratios as fractions")}};
    r.coefficients = figures.toJson(run);
    r.inputs.push_back({recordingId, {}});
    if (referenceId) {
        r.inputs.push_back({*referenceId, {}});
        r.parameters.insert(QStringLiteral("reference_recording"), *referenceId);
    }
    std::optional<Supersedes> replaces;
    if (const auto old = currentSignalTestResult(campaign, position, run.name))
        replaces = Supersedes{old->id, reason.isEmpty() ? tr("run '%1' recorded again (recording %2)").arg(run.name).arg(recordingId) : reason};
    return storeStepResult(db, r, replaces, error);
}

} // namespace imulab::procedure
