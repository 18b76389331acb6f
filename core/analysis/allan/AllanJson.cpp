#include "analysis/allan/AllanJson.h"

#include <QJsonArray>

#include <cmath>

namespace imulab::allan {

QJsonValue jsonNumber(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
double numberFrom(const QJsonValue &v) { return v.isDouble() ? v.toDouble() : std::nan(""); }

QJsonObject coefficientToJson(const Coefficient &k)
{
    QJsonObject o{{QStringLiteral("value"), jsonNumber(k.value)},
                  {QStringLiteral("sigma"), jsonNumber(k.sigma)},
                  {QStringLiteral("resolved"), k.resolved()},
                  {QStringLiteral("points"), k.dominantPoints}};
    if (k.atZero) {
        o[QStringLiteral("at_zero")] = true; // kept for scripts written before "resolved"
        o[QStringLiteral("upper_bound")] = jsonNumber(k.upperBound);
    }
    if (k.fewPoints)
        o[QStringLiteral("few_points")] = true;
    return o;
}

Coefficient coefficientFromJson(const QJsonObject &o)
{
    Coefficient c;
    c.value = numberFrom(o.value(QStringLiteral("value")));
    c.sigma = numberFrom(o.value(QStringLiteral("sigma")));
    c.atZero = o.contains(QStringLiteral("resolved")) ? !o.value(QStringLiteral("resolved")).toBool()
                                                      : o.value(QStringLiteral("at_zero")).toBool();
    // Results stored before the bound was kept: their sigma was the upper limit.
    c.upperBound = o.contains(QStringLiteral("upper_bound")) ? numberFrom(o.value(QStringLiteral("upper_bound")))
                                                             : (c.atZero ? c.sigma : 0.0);
    c.dominantPoints = o.value(QStringLiteral("points")).toInt();
    c.fewPoints = o.value(QStringLiteral("few_points")).toBool();
    return c;
}

QJsonObject noiseFitToJson(const NoiseFit &f, Quantity q)
{
    QJsonObject o{{QStringLiteral("Q"), coefficientToJson(f.Q)},
                  {QStringLiteral("N"), coefficientToJson(f.N)},
                  {QStringLiteral("B"), coefficientToJson(f.B)},
                  {QStringLiteral("tau_B"), QJsonObject{{QStringLiteral("value"), f.tauMin}, {QStringLiteral("sigma"), QJsonValue()}}},
                  {QStringLiteral("K"), coefficientToJson(f.K)},
                  {QStringLiteral("R"), coefficientToJson(f.R)},
                  {QStringLiteral("sigma_min"), jsonNumber(f.sigmaMin)},
                  {QStringLiteral("tau_min"), jsonNumber(f.tauMin)}};
    QJsonObject units;
    for (char t : {'Q', 'N', 'B', 'K', 'R'})
        units[QString(QLatin1Char(t))] = coefficientUnit(t, q);
    units[QStringLiteral("tau_B")] = QStringLiteral("s");
    o[QStringLiteral("units")] = units;
    QJsonObject sheet;
    for (const auto &d : datasheetValues(f, q))
        sheet[d.key] = QJsonObject{{QStringLiteral("value"), jsonNumber(d.value)}, {QStringLiteral("sigma"), jsonNumber(d.sigma)},
                                   {QStringLiteral("unit"), d.unit}, {QStringLiteral("name"), d.name}};
    o[QStringLiteral("datasheet")] = sheet;
    QJsonObject readings;
    if (f.readingN)
        readings[QStringLiteral("N_at_1s")] = *f.readingN;
    if (f.readingB)
        readings[QStringLiteral("B_from_min")] = *f.readingB;
    readings[QStringLiteral("sigma_min")] = f.sigmaMin;
    readings[QStringLiteral("tau_at_min")] = f.tauMin;
    if (f.readingK)
        readings[QStringLiteral("K_at_3s")] = *f.readingK;
    o[QStringLiteral("readings")] = readings;
    o[QStringLiteral("warnings")] = QJsonArray::fromStringList(f.warnings);
    return o;
}

NoiseFit noiseFitFromJson(const QJsonObject &o)
{
    NoiseFit f;
    f.Q = coefficientFromJson(o.value(QStringLiteral("Q")).toObject());
    f.N = coefficientFromJson(o.value(QStringLiteral("N")).toObject());
    f.B = coefficientFromJson(o.value(QStringLiteral("B")).toObject());
    f.K = coefficientFromJson(o.value(QStringLiteral("K")).toObject());
    f.R = coefficientFromJson(o.value(QStringLiteral("R")).toObject());
    f.sigmaMin = o.value(QStringLiteral("sigma_min")).toDouble();
    f.tauMin = o.value(QStringLiteral("tau_min")).toDouble();
    const QJsonObject readings = o.value(QStringLiteral("readings")).toObject();
    if (readings.contains(QStringLiteral("N_at_1s")))
        f.readingN = readings.value(QStringLiteral("N_at_1s")).toDouble();
    if (readings.contains(QStringLiteral("B_from_min")))
        f.readingB = readings.value(QStringLiteral("B_from_min")).toDouble();
    if (readings.contains(QStringLiteral("K_at_3s")))
        f.readingK = readings.value(QStringLiteral("K_at_3s")).toDouble();
    for (const auto &w : o.value(QStringLiteral("warnings")).toArray())
        f.warnings << w.toString();
    return f;
}

QJsonObject regionToJson(const BiasInstabilityRegion &r)
{
    return {{QStringLiteral("c"), r.c},           {QStringLiteral("level"), r.level},
            {QStringLiteral("tau_lo"), r.tauLo},  {QStringLiteral("tau_hi"), r.tauHi},
            {QStringLiteral("width"), r.width},   {QStringLiteral("open_lo"), r.openLo},
            {QStringLiteral("open_hi"), r.openHi}};
}

BiasInstabilityRegion regionFromJson(const QJsonObject &g)
{
    BiasInstabilityRegion r;
    r.c = g.value(QStringLiteral("c")).toDouble();
    r.level = g.value(QStringLiteral("level")).toDouble();
    r.tauLo = g.value(QStringLiteral("tau_lo")).toDouble();
    r.tauHi = g.value(QStringLiteral("tau_hi")).toDouble();
    r.width = r.tauHi - r.tauLo;
    r.openLo = g.value(QStringLiteral("open_lo")).toBool();
    r.openHi = g.value(QStringLiteral("open_hi")).toBool();
    return r;
}

QJsonObject curveToJson(const AllanCurve &c)
{
    QJsonArray rows;
    for (const auto &r : c.rows)
        rows.append(QJsonArray{qint64(r.m), r.tau, qint64(r.n), jsonNumber(r.dev), r.alpha, int(r.alphaSource),
                               jsonNumber(r.edf), jsonNumber(r.lo), jsonNumber(r.hi)});
    QJsonObject o{{QStringLiteral("channel"), c.channel}, {QStringLiteral("label"), c.label},
                  {QStringLiteral("quantity"), int(c.quantity)},
                  {QStringLiteral("estimator"), c.rows.empty() ? QString() : estimatorName(c.rows.front().estimator)},
                  {QStringLiteral("rows"), rows}};
    if (c.fit)
        o[QStringLiteral("fit")] = noiseFitToJson(*c.fit, c.quantity);
    if (c.region)
        o[QStringLiteral("region")] = regionToJson(*c.region);
    return o;
}

AllanCurve curveFromJson(const QJsonObject &o)
{
    AllanCurve c;
    c.channel = o.value(QStringLiteral("channel")).toString();
    c.label = o.value(QStringLiteral("label")).toString();
    c.quantity = Quantity(o.value(QStringLiteral("quantity")).toInt());
    const auto estimator = parseEstimator(o.value(QStringLiteral("estimator")).toString()).value_or(Estimator::OADEV);
    for (const auto &v : o.value(QStringLiteral("rows")).toArray()) {
        const QJsonArray a = v.toArray();
        AllanRow r{estimator, std::size_t(a[0].toInteger()), a[1].toDouble(), std::size_t(a[2].toInteger()), numberFrom(a[3])};
        r.alpha = a[4].toInt();
        r.alphaSource = AlphaSource(a[5].toInt());
        r.edf = numberFrom(a[6]);
        r.lo = numberFrom(a[7]);
        r.hi = numberFrom(a[8]);
        c.rows.push_back(r);
    }
    if (o.contains(QStringLiteral("fit")))
        c.fit = noiseFitFromJson(o.value(QStringLiteral("fit")).toObject());
    if (o.contains(QStringLiteral("region")))
        c.region = regionFromJson(o.value(QStringLiteral("region")).toObject());
    return c;
}

} // namespace imulab::allan
