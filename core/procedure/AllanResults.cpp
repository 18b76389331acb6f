#include "procedure/AllanResults.h"

#include "analysis/allan/AllanJson.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::AllanResults", s); }

std::unique_ptr<store::Connection> open(const QString &path, QString *error)
{
    store::OpenOptions o;
    o.create = false;
    return store::Connection::open(path, o, error);
}

} // namespace

std::optional<qint64> saveAllanResult(const QString &databasePath, qint64 recordingId, double t0, double t1,
                                      const AllanCurves &computed, QString *error, const std::optional<Supersedes> &supersedes)
{
    auto c = open(databasePath, error);
    if (!c)
        return std::nullopt;
    const auto recording = store::RecordingRepository(*c, store::defaultActor()).byId(recordingId, error);
    if (!recording)
        return std::nullopt;
    store::Result r;
    r.kind = store::ResultKind::Allan;
    r.unitId = recording->unitId;
    r.sessionId = recording->sessionId;
    r.stepId = recording->stepId;
    r.parameters = {{QStringLiteral("estimator"), QStringLiteral("oadev")},
                    {QStringLiteral("taus"), QStringLiteral("20 per decade")},
                    {QStringLiteral("confidence_level"), 0.683},
                    {QStringLiteral("noise_id"), QStringLiteral("lag-1 autocorrelation")},
                    {QStringLiteral("t0"), allan::jsonNumber(t0)},
                    {QStringLiteral("t1"), allan::jsonNumber(t1)},
                    {QStringLiteral("tau0"), computed.tau0},
                    {QStringLiteral("time_base_gaps"), computed.gaps}};
    QJsonArray list;
    for (const auto &curve : computed.curves) {
        list.append(allan::curveToJson(curve));
        for (const auto &row : curve.rows)
            r.allanCurve.push_back({curve.channel, row.tau, row.dev,
                                    std::isfinite(row.hi - row.lo) ? std::optional<double>(0.5 * (row.hi - row.lo)) : std::nullopt,
                                    qint64(row.n)});
    }
    r.coefficients = {{QStringLiteral("curves"), list}};
    if (computed.recordings.size() > 1) {
        // A joined analysis states what it joined and the gaps between: its every input is named.
        QJsonArray ids, gaps;
        for (long long id : computed.recordings) {
            ids.append(qint64(id));
            if (id != recordingId)
                r.inputs.push_back({qint64(id), {}});
        }
        for (double g : computed.joinGaps)
            gaps.append(g);
        r.parameters[QStringLiteral("joined_recordings")] = ids;
        r.parameters[QStringLiteral("join_gaps_s")] = gaps;
    }
    r.inputs.push_back({recordingId, {}});
    return storeStepResult(*c, r, supersedes, error);
}

std::vector<StoredAllanResult> allanResultsForRecording(const QString &databasePath, qint64 recordingId, QString *error)
{
    std::vector<StoredAllanResult> out;
    auto c = open(databasePath, error);
    if (!c)
        return out;
    const auto recording = store::RecordingRepository(*c, store::defaultActor()).byId(recordingId, error);
    if (!recording)
        return out;
    const auto results = store::ResultRepository(*c, store::defaultActor()).forUnit(recording->unitId, true, error);
    for (auto it = results.rbegin(); it != results.rend(); ++it) {
        if (it->kind != store::ResultKind::Allan)
            continue;
        QStringList labels;
        for (const auto &v : it->coefficients.value(QStringLiteral("curves")).toArray())
            labels << v.toObject().value(QStringLiteral("label")).toString();
        out.push_back({it->id, it->createdAt, labels.join(QStringLiteral(", "))});
    }
    return out;
}

std::optional<QVector<allan::AllanCurve>> loadAllanResult(const QString &databasePath, qint64 resultId, QString *error)
{
    auto c = open(databasePath, error);
    if (!c)
        return std::nullopt;
    const auto r = store::ResultRepository(*c, store::defaultActor()).byId(resultId, error);
    if (!r)
        return std::nullopt;
    if (r->kind != store::ResultKind::Allan) {
        if (error)
            *error = tr("result %1 is a %2 result, not an Allan deviation").arg(resultId).arg(store::keyword(r->kind));
        return std::nullopt;
    }
    QVector<allan::AllanCurve> curves;
    for (const auto &v : r->coefficients.value(QStringLiteral("curves")).toArray())
        curves.push_back(allan::curveFromJson(v.toObject()));
    return curves;
}

} // namespace imulab::procedure
