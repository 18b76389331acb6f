#include "report/ComparisonTables.h"

#include "units/Units.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>

#include <cmath>

namespace imulab::report {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::report::ComparisonTables", s); }

QString number(const QJsonValue &v, double scale, int decimals)
{
    return v.isDouble() ? QString::number(v.toDouble() * scale, 'f', decimals) : QStringLiteral("—");
}

void fillCriteria(ComparisonTables &t, const QJsonArray &criteria)
{
    for (const auto &v : criteria) {
        const QJsonObject c = v.toObject();
        const QString outcome = c.value(QStringLiteral("outcome")).toString();
        t.criteria.add({c.value(QStringLiteral("name")).toString(), outcome, c.value(QStringLiteral("text")).toString()}, outcomeColour(outcome));
    }
}

void fillCalibration(ComparisonTables &t, const QJsonObject &o)
{
    const QJsonObject c = o.value(QStringLiteral("calibration")).toObject();
    const double mg = 1 / units::kMilliG;
    for (const auto &v : c.value(QStringLiteral("axes")).toArray()) {
        const QJsonObject a = v.toObject();
        t.calibration.add({a.value(QStringLiteral("axis")).toString(), number(a.value(QStringLiteral("bias_before")), mg, 3),
                               number(a.value(QStringLiteral("bias_after")), mg, 3), number(a.value(QStringLiteral("bias_change")), mg, 3),
                               number(a.value(QStringLiteral("bias_change_sigma")), mg, 3), number(a.value(QStringLiteral("scale_before")), 100, 3),
                               number(a.value(QStringLiteral("scale_after")), 100, 3), number(a.value(QStringLiteral("scale_change")), 100, 3)});
    }
    if (!c.isEmpty())
        t.calibration.add(
               {tr("spread (n − 1)"), number(c.value(QStringLiteral("bias_spread_before")), mg, 3), number(c.value(QStringLiteral("bias_spread_after")), mg, 3),
                QString(), QString(), number(c.value(QStringLiteral("scale_spread_before")), 100, 3),
                number(c.value(QStringLiteral("scale_spread_after")), 100, 3), QString()},
               summaryColour());
    // The sensitivity matrix (the unit's own: M_ij, axis i per m/s² along j), the angles, the gyro biases.
    const char *const kPairs[] = {"xy", "xz", "yz"};
    const auto triples = [&](const char *key, const QString &label, double scale, int decimals, const QString &unit, bool matrix,
                             bool pairs = false) {
        const QJsonObject part = c.value(QLatin1String(key)).toObject();
        if (part.isEmpty())
            return;
        const auto cell = [&](const QJsonValue &v, int i, int j) {
            const QJsonValue x = matrix ? v.toArray().at(i).toArray().at(j) : v.toArray().at(j);
            return number(x, scale, decimals);
        };
        for (int i = 0; i < (matrix ? 3 : 1); ++i)
            for (int j = 0; j < 3; ++j)
                t.matrix.add({matrix ? QStringLiteral("%1 %2%3").arg(label).arg(QLatin1Char("xyz"[i])).arg(QLatin1Char("xyz"[j]))
                                  : pairs  ? QStringLiteral("%1 %2").arg(label, QLatin1String(kPairs[j]))
                                           : QStringLiteral("%1 %2").arg(label).arg(QLatin1Char("xyz"[j])),
                                  cell(part.value(QStringLiteral("before")), i, j), cell(part.value(QStringLiteral("after")), i, j),
                                  cell(part.value(QStringLiteral("change")), i, j), unit});
    };
    triples("M", tr("M"), 1, 6, QString(), true);
    triples("misalignment_deg", tr("misalignment"), 1, 4, tr("°"), false);
    triples("non_orthogonality_deg", tr("non-orthogonality"), 1, 4, tr("°"), false, true);
    triples("gyro_bias", tr("gyro bias"), 180 / 3.14159265358979323846 * 3600, 2, tr("°/h"), false);
    const QJsonObject g = o.value(QStringLiteral("gravity")).toObject();
    t.gravity = (g.isEmpty() ? tr("Corrected gravity: no static recording with a calibration of the same phase.")
                                   : tr("Corrected gravity (mean |a| of the first %1 of each static recording): before %2 → %3 m/s², "
                                        "after %4 → %5 m/s², local g %6 m/s².")
                                         .arg(tr("%1 s").arg(g.value(QStringLiteral("seconds")).toDouble()))
                                         .arg(number(g.value(QStringLiteral("before_raw")), 1, 4), number(g.value(QStringLiteral("before_corrected")), 1, 4),
                                              number(g.value(QStringLiteral("after_raw")), 1, 4), number(g.value(QStringLiteral("after_corrected")), 1, 4),
                                              number(g.value(QStringLiteral("local")), 1, 4)));
}

void fillAllan(ComparisonTables &t, const QJsonObject &o)
{
    const QJsonObject a = o.value(QStringLiteral("allan")).toObject();
    for (const auto &v : a.value(QStringLiteral("axes")).toArray()) {
        const QJsonObject x = v.toObject();
        // Each IEEE 952 coefficient before and after, in the channel's SI unit.
        const QString column = x.value(QStringLiteral("column")).toString();
        const bool gyro = column.startsWith(QLatin1String("gyro"));
        const QHash<QString, QString> unit{{QStringLiteral("Q"), gyro ? tr("rad") : tr("m/s")},
                                           {QStringLiteral("N"), gyro ? tr("rad/s/√Hz") : tr("m/s²/√Hz")},
                                           {QStringLiteral("B"), gyro ? tr("rad/s") : tr("m/s²")},
                                           {QStringLiteral("K"), gyro ? tr("rad/s/√s") : tr("m/s²/√s")},
                                           {QStringLiteral("R"), gyro ? tr("rad/s²") : tr("m/s³")}};
        const auto g4 = [](const QJsonValue &v) { return v.isDouble() ? QString::number(v.toDouble(), 'g', 4) : QStringLiteral("—"); };
        const double limit = o.value(QStringLiteral("criteria_used")).toObject().value(QStringLiteral("coefficient_sigmas")).toDouble(3);
        for (const auto &c : x.value(QStringLiteral("coefficients")).toArray()) {
            const QJsonObject k = c.toObject();
            const bool resolved = k.value(QStringLiteral("resolved")).toBool();
            const double z = k.value(QStringLiteral("z")).toDouble();
            t.coefficients.add(
                   {column, k.value(QStringLiteral("name")).toString(),
                    QStringLiteral("%1 ± %2").arg(g4(k.value(QStringLiteral("before"))), g4(k.value(QStringLiteral("sigma_before")))),
                    QStringLiteral("%1 ± %2").arg(g4(k.value(QStringLiteral("after"))), g4(k.value(QStringLiteral("sigma_after")))),
                    g4(k.value(QStringLiteral("change"))), resolved ? QString::number(z, 'f', 1) : tr("not resolved"),
                    unit.value(k.value(QStringLiteral("name")).toString())},
                   resolved && std::fabs(z) > limit ? outcomeColour(QStringLiteral("fail")) : QColor());
        }
        const auto width = [&](const char *w, const char *s) {
            return x.contains(QLatin1String(w)) ? QStringLiteral("%1 ± %2").arg(number(x.value(QLatin1String(w)), 1, 0), number(x.value(QLatin1String(s)), 1, 0))
                                                : tr("no region");
        };
        t.allan.add({x.value(QStringLiteral("column")).toString(), width("region_before_s", "region_before_sigma_s"),
                         width("region_after_s", "region_after_sigma_s"),
                         x.contains(QStringLiteral("region_change"))
                             ? QStringLiteral("%1 %%2").arg(number(x.value(QStringLiteral("region_change")), 100, 0),
                                                            x.value(QStringLiteral("significant")).toBool() ? tr(" (significant)") : QString())
                             : QString(),
                         number(x.value(QStringLiteral("region_z")), 1, 1)});
    }
    if (a.contains(QStringLiteral("mean_region_before_s")))
        t.allan.add(
               {tr("mean of the accelerometers"), number(a.value(QStringLiteral("mean_region_before_s")), 1, 0),
                number(a.value(QStringLiteral("mean_region_after_s")), 1, 0), QStringLiteral("%1 %").arg(number(a.value(QStringLiteral("mean_region_change")), 100, 0)),
                number(a.value(QStringLiteral("mean_region_z")), 1, 1)},
               summaryColour());
}

} // namespace

QColor outcomeColour(const QString &outcome)
{
    return outcome == QLatin1String("fail") ? QColor(0xf6, 0xc9, 0xc9) : outcome == QLatin1String("pass") ? QColor(0xcf, 0xec, 0xcf)
                                                                                                          : QColor(0xfb, 0xe9, 0xb0);
}

QColor summaryColour() { return QColor(0xe8, 0xee, 0xf6); }

ComparisonTables comparisonTables(const QJsonObject &o)
{
    ComparisonTables t;
    t.criteria.header = {tr("Criterion"), tr("Outcome"), tr("Value and limit")};
    t.calibration.header = {tr("Axis"), tr("Bias before (mg)"), tr("Bias after (mg)"), tr("Change (mg)"), tr("± 1σ (mg)"),
                            tr("S before (%)"), tr("S after (%)"), tr("Change (%)")};
    t.matrix.header = {tr("Quantity"), tr("Before"), tr("After"), tr("Change"), tr("Unit")};
    t.allan.header = {tr("Channel"), tr("Region before (s)"), tr("Region after (s)"), tr("Change"), tr("z")};
    t.coefficients.header = {tr("Channel"), tr("IEEE 952"), tr("Before ± 1σ"), tr("After ± 1σ"), tr("Change"), tr("z"), tr("Unit")};
    t.signal.header = {tr("Run"), tr("Amplitude before (g)"), tr("Amplitude after (g)"), tr("Change (%)"), tr("THD before (%)"),
                       tr("THD after (%)"), tr("vs reference before (%)"), tr("vs reference after (%)"), tr("Lag before (ms)"),
                       tr("Lag after (ms)")};
    fillCriteria(t, o.value(QStringLiteral("criteria")).toArray());
    fillCalibration(t, o);
    fillAllan(t, o);
    for (const auto &v : o.value(QStringLiteral("signal_tests")).toArray()) {
        const QJsonObject s = v.toObject();
        t.signal.add({s.value(QStringLiteral("run")).toString(), number(s.value(QStringLiteral("amplitude_before")), 1 / units::kStandardGravity, 5),
                      number(s.value(QStringLiteral("amplitude_after")), 1 / units::kStandardGravity, 5),
                      number(s.value(QStringLiteral("amplitude_change")), 100, 2), number(s.value(QStringLiteral("thd_before")), 100, 3),
                      number(s.value(QStringLiteral("thd_after")), 100, 3), number(s.value(QStringLiteral("reference_error_before")), 100, 2),
                      number(s.value(QStringLiteral("reference_error_after")), 100, 2), number(s.value(QStringLiteral("delay_before_s")), 1000, 2),
                      number(s.value(QStringLiteral("delay_after_s")), 1000, 2)});
    }
    return t;
}

} // namespace imulab::report
