#include "allan/AllanResults.h"

#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace imulab::ui {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::ui::AllanResults", s); }

std::unique_ptr<store::Connection> open(const QString &path, QString *error)
{
    store::OpenOptions o;
    o.create = false;
    return store::Connection::open(path, o, error);
}

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
double number(const QJsonValue &v) { return v.isDouble() ? v.toDouble() : std::nan(""); }

QJsonObject coefficientJson(const allan::Coefficient &c)
{
    return {{QStringLiteral("value"), c.value}, {QStringLiteral("sigma"), number(c.sigma)},
            {QStringLiteral("at_zero"), c.atZero}, {QStringLiteral("upper_bound"), number(c.upperBound)},
            {QStringLiteral("points"), c.dominantPoints}, {QStringLiteral("few_points"), c.fewPoints}};
}

allan::Coefficient coefficientFrom(const QJsonObject &o)
{
    allan::Coefficient c;
    c.value = o.value(QStringLiteral("value")).toDouble();
    c.sigma = number(o.value(QStringLiteral("sigma")));
    c.atZero = o.value(QStringLiteral("at_zero")).toBool();
    // Results stored before the bound was kept: their sigma was the upper limit.
    c.upperBound = o.contains(QStringLiteral("upper_bound")) ? number(o.value(QStringLiteral("upper_bound")))
                                                             : (c.atZero ? c.sigma : 0.0);
    c.dominantPoints = o.value(QStringLiteral("points")).toInt();
    c.fewPoints = o.value(QStringLiteral("few_points")).toBool();
    return c;
}

QJsonObject curveJson(const AllanCurve &c)
{
    QJsonArray rows;
    for (const auto &r : c.rows)
        rows.append(QJsonArray{qint64(r.m), r.tau, qint64(r.n), number(r.dev), r.alpha, int(r.alphaSource),
                               number(r.edf), number(r.lo), number(r.hi)});
    QJsonObject o{{QStringLiteral("channel"), c.channel}, {QStringLiteral("label"), c.label},
                  {QStringLiteral("quantity"), int(c.quantity)},
                  {QStringLiteral("estimator"), c.rows.empty() ? QString() : allan::estimatorName(c.rows.front().estimator)},
                  {QStringLiteral("rows"), rows}};
    if (c.fit) {
        const auto &f = *c.fit;
        o[QStringLiteral("fit")] = QJsonObject{{QStringLiteral("Q"), coefficientJson(f.Q)}, {QStringLiteral("N"), coefficientJson(f.N)},
                                               {QStringLiteral("B"), coefficientJson(f.B)}, {QStringLiteral("K"), coefficientJson(f.K)},
                                               {QStringLiteral("R"), coefficientJson(f.R)}, {QStringLiteral("sigma_min"), f.sigmaMin},
                                               {QStringLiteral("tau_min"), f.tauMin},
                                               {QStringLiteral("warnings"), QJsonArray::fromStringList(f.warnings)}};
    }
    if (c.region)
        o[QStringLiteral("region")] = QJsonObject{{QStringLiteral("c"), c.region->c}, {QStringLiteral("level"), c.region->level},
                                                  {QStringLiteral("tau_lo"), c.region->tauLo}, {QStringLiteral("tau_hi"), c.region->tauHi},
                                                  {QStringLiteral("open_lo"), c.region->openLo},
                                                  {QStringLiteral("open_hi"), c.region->openHi}};
    return o;
}

AllanCurve curveFrom(const QJsonObject &o)
{
    AllanCurve c;
    c.channel = o.value(QStringLiteral("channel")).toString();
    c.label = o.value(QStringLiteral("label")).toString();
    c.quantity = allan::Quantity(o.value(QStringLiteral("quantity")).toInt());
    const auto estimator = allan::parseEstimator(o.value(QStringLiteral("estimator")).toString()).value_or(allan::Estimator::OADEV);
    for (const auto &v : o.value(QStringLiteral("rows")).toArray()) {
        const QJsonArray a = v.toArray();
        allan::AllanRow r{estimator, std::size_t(a[0].toInteger()), a[1].toDouble(), std::size_t(a[2].toInteger()), number(a[3])};
        r.alpha = a[4].toInt();
        r.alphaSource = allan::AlphaSource(a[5].toInt());
        r.edf = number(a[6]);
        r.lo = number(a[7]);
        r.hi = number(a[8]);
        c.rows.push_back(r);
    }
    if (o.contains(QStringLiteral("fit"))) {
        const QJsonObject f = o.value(QStringLiteral("fit")).toObject();
        allan::NoiseFit fit;
        fit.Q = coefficientFrom(f.value(QStringLiteral("Q")).toObject());
        fit.N = coefficientFrom(f.value(QStringLiteral("N")).toObject());
        fit.B = coefficientFrom(f.value(QStringLiteral("B")).toObject());
        fit.K = coefficientFrom(f.value(QStringLiteral("K")).toObject());
        fit.R = coefficientFrom(f.value(QStringLiteral("R")).toObject());
        fit.sigmaMin = f.value(QStringLiteral("sigma_min")).toDouble();
        fit.tauMin = f.value(QStringLiteral("tau_min")).toDouble();
        for (const auto &w : f.value(QStringLiteral("warnings")).toArray())
            fit.warnings << w.toString();
        c.fit = fit;
    }
    if (o.contains(QStringLiteral("region"))) {
        const QJsonObject g = o.value(QStringLiteral("region")).toObject();
        allan::BiasInstabilityRegion r;
        r.c = g.value(QStringLiteral("c")).toDouble();
        r.level = g.value(QStringLiteral("level")).toDouble();
        r.tauLo = g.value(QStringLiteral("tau_lo")).toDouble();
        r.tauHi = g.value(QStringLiteral("tau_hi")).toDouble();
        r.width = r.tauHi - r.tauLo;
        r.openLo = g.value(QStringLiteral("open_lo")).toBool();
        r.openHi = g.value(QStringLiteral("open_hi")).toBool();
        c.region = r;
    }
    return c;
}

} // namespace

std::optional<qint64> saveAllanResult(const QString &databasePath, qint64 recordingId, double t0, double t1,
                                      const QVector<AllanCurve> &curves, QString *error)
{
    auto c = open(databasePath, error);
    if (!c)
        return std::nullopt;
    const auto recording = store::RecordingRepository(c->db(), store::defaultActor()).byId(recordingId, error);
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
                    {QStringLiteral("t0"), number(t0)},
                    {QStringLiteral("t1"), number(t1)}};
    QJsonArray list;
    for (const auto &curve : curves) {
        list.append(curveJson(curve));
        for (const auto &row : curve.rows)
            r.allanCurve.push_back({curve.channel, row.tau, row.dev,
                                    std::isfinite(row.hi - row.lo) ? std::optional<double>(0.5 * (row.hi - row.lo)) : std::nullopt,
                                    qint64(row.n)});
    }
    r.coefficients = {{QStringLiteral("curves"), list}};
    r.inputs.push_back({recordingId, {}});
    return store::ResultRepository(c->db(), store::defaultActor()).add(r, error);
}

std::vector<StoredAllanResult> allanResultsForRecording(const QString &databasePath, qint64 recordingId, QString *error)
{
    std::vector<StoredAllanResult> out;
    auto c = open(databasePath, error);
    if (!c)
        return out;
    const auto recording = store::RecordingRepository(c->db(), store::defaultActor()).byId(recordingId, error);
    if (!recording)
        return out;
    const auto results = store::ResultRepository(c->db(), store::defaultActor()).forUnit(recording->unitId, true, error);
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

std::optional<QVector<AllanCurve>> loadAllanResult(const QString &databasePath, qint64 resultId, QString *error)
{
    auto c = open(databasePath, error);
    if (!c)
        return std::nullopt;
    const auto r = store::ResultRepository(c->db(), store::defaultActor()).byId(resultId, error);
    if (!r)
        return std::nullopt;
    if (r->kind != store::ResultKind::Allan) {
        if (error)
            *error = tr("result %1 is a %2 result, not an Allan deviation").arg(resultId).arg(store::keyword(r->kind));
        return std::nullopt;
    }
    QVector<AllanCurve> curves;
    for (const auto &v : r->coefficients.value(QStringLiteral("curves")).toArray())
        curves.push_back(curveFrom(v.toObject()));
    return curves;
}

} // namespace imulab::ui
