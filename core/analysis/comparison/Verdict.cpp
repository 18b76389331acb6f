#include "analysis/comparison/Verdict.h"

#include "analysis/calibration/Calibration.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QStringList>

#include <cmath>
#include <limits>

namespace imulab::comparison {

namespace {

QString tr(const char *s, const char *c = nullptr, int n = -1) { return QCoreApplication::translate("imulab::comparison::Verdict", s, c, n); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Key
{
    const char *name;
    double Criteria::*field;
    double lo, hi;
};
const Key kKeys[] = {{"region_factor", &Criteria::regionFactor, 1.01, 10},
                     {"bias_spread_ratio", &Criteria::biasSpreadRatio, 1, 1e6},
                     {"scale_spread_ratio", &Criteria::scaleSpreadRatio, 1, 1e6},
                     {"static_precision", &Criteria::staticPrecision, 1e-9, 1e3},
                     {"region_change", &Criteria::regionChange, 0.01, 100},
                     {"region_sigmas", &Criteria::regionSigmas, 0, 10},
                     {"coefficient_sigmas", &Criteria::coefficientSigmas, 0.5, 20},
                     {"signal_amplitude_change", &Criteria::signalAmplitudeChange, 1e-6, 10},
                     {"signal_thd", &Criteria::signalThd, 1e-9, 10}};

QString signedPercent(double fraction) { return QStringLiteral("%1%2 %").arg(fraction >= 0 ? "+" : "").arg(fraction * 100, 0, 'f', 0); }

/// The z a family of `tests` two-sided tests must pass for the chance of any false alarm to be
/// that of one test at `sigmas` (Bonferroni): erfc(z/√2) = erfc(sigmas/√2) / tests.
double familyThreshold(double sigmas, int tests)
{
    const double p = std::erfc(sigmas / std::sqrt(2.0)) / std::max(1, tests);
    double lo = sigmas, hi = sigmas + 10;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

CriterionResult missing(const char *name, double threshold, const QString &text)
{
    return {QLatin1String(name), kNaN, threshold, Outcome::Inconclusive, text};
}

} // namespace

QString outcomeKeyword(Outcome o)
{
    return o == Outcome::Pass ? QStringLiteral("pass") : o == Outcome::Fail ? QStringLiteral("fail") : QStringLiteral("inconclusive");
}

QJsonObject Criteria::toJson() const
{
    QJsonObject o;
    for (const auto &k : kKeys)
        o.insert(QLatin1String(k.name), this->*k.field);
    return o;
}

std::optional<Criteria> Criteria::fromJson(const QJsonObject &o, QString *error)
{
    Criteria c;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const Key *key = nullptr;
        for (const auto &k : kKeys)
            if (it.key() == QLatin1String(k.name))
                key = &k;
        QStringList names;
        for (const auto &k : kKeys)
            names << QLatin1String(k.name);
        if (!key) {
            if (error)
                *error = tr("no criterion '%1' (there are %2)").arg(it.key(), names.join(QStringLiteral(", ")));
            return std::nullopt;
        }
        const double v = it.value().toDouble(kNaN);
        if (!(v >= key->lo && v <= key->hi)) {
            if (error)
                *error = tr("criterion %1: %2 is not within %3 … %4").arg(it.key(), it.value().toVariant().toString()).arg(key->lo).arg(key->hi);
            return std::nullopt;
        }
        c.*key->field = v;
    }
    return c;
}

Assessment assess(const Criteria &k, const std::optional<CalibrationInputs> &cal, const std::vector<AllanChannelComparison> &allan,
                  const std::vector<SignalRunChange> &signal)
{
    Assessment a;
    auto &out = a.criteria;
    // Calibration: the spreads across axes and the largest bias change.
    if (cal) {
        const auto c = calibration::compareCalibrations(cal->biasBefore, cal->scaleBefore, cal->biasAfter, cal->scaleAfter);
        const auto ratio = [&](const char *name, double before, double after, double limit, const QString &what, double unit,
                               const QString &unitName) {
            if (!(before > 0))
                return missing(name, limit, tr("%1: no spread before to compare with").arg(what));
            const double r = after / before;
            return CriterionResult{QLatin1String(name), r, limit, r > limit ? Outcome::Fail : Outcome::Pass,
                                   tr("%1 ×%2 (%3 → %4 %5, limit ×%6)")
                                       .arg(what)
                                       .arg(r, 0, 'f', 1)
                                       .arg(before / unit, 0, 'f', 3)
                                       .arg(after / unit, 0, 'f', 3)
                                       .arg(unitName)
                                       .arg(limit, 0, 'g', 3)};
        };
        out.push_back(ratio("bias_spread_ratio", c.biasSpreadBefore, c.biasSpreadAfter, k.biasSpreadRatio, tr("bias spread"),
                            units::kMilliG, tr("mg")));
        out.push_back(ratio("scale_spread_ratio", c.scaleSpreadBefore, c.scaleSpreadAfter, k.scaleSpreadRatio, tr("scale-factor spread"),
                            0.01, tr("%")));
        Eigen::Index worst = 0;
        const double largest = c.biasChange.cwiseAbs().maxCoeff(&worst);
        out.push_back({QStringLiteral("bias_change_max"), largest, k.staticPrecision,
                       largest > k.staticPrecision ? Outcome::Fail : Outcome::Pass,
                       tr("largest bias change %1 mg on %2 (static precision ±%3 mg)")
                           .arg(c.biasChange[worst] / units::kMilliG, 0, 'f', 2)
                           .arg(QLatin1Char("xyz"[worst]))
                           .arg(k.staticPrecision / units::kMilliG, 0, 'g', 3)});
    } else {
        for (const auto &[name, limit] : {std::pair{"bias_spread_ratio", k.biasSpreadRatio}, std::pair{"scale_spread_ratio", k.scaleSpreadRatio},
                                          std::pair{"bias_change_max", k.staticPrecision}})
            out.push_back(missing(name, limit, tr("no six-position results before and after")));
    }
    // Allan: the region's mean width (the paper's figure), then the coefficients.
    if (const auto m = meanRegionChange(allan); m && m->open) {
        out.push_back({QStringLiteral("region_change"), m->change, k.regionChange, Outcome::Inconclusive,
                       tr("bias-instability region %1 (%2 → %3 s), but a region runs off the end of its curve: the record is too short "
                          "to bound it")
                           .arg(signedPercent(m->change))
                           .arg(m->before, 0, 'f', 0)
                           .arg(m->after, 0, 'f', 0)});
    } else if (m) {
        const bool beyond = std::fabs(m->change) > k.regionChange, significant = m->sigmaKnown && std::fabs(m->z) > k.regionSigmas;
        const Outcome o = !beyond ? Outcome::Pass : significant ? Outcome::Fail : Outcome::Inconclusive;
        out.push_back({QStringLiteral("region_change"), m->change, k.regionChange, o,
                       tr("bias-instability region %1 (%2 → %3 s, %4σ%5)")
                           .arg(signedPercent(m->change))
                           .arg(m->before, 0, 'f', 0)
                           .arg(m->after, 0, 'f', 0)
                           .arg(m->z, 0, 'f', 1)
                           .arg(o == Outcome::Fail ? tr(", significant")
                                : o == Outcome::Inconclusive
                                    ? (m->sigmaKnown ? tr(", beyond ±%1 % but within its uncertainty").arg(k.regionChange * 100)
                                                     : tr(", beyond ±%1 % but its uncertainty is unknown (no confidence intervals)")
                                                           .arg(k.regionChange * 100))
                                    : QString())});
    } else {
        out.push_back(missing("region_change", k.regionChange, tr("no bias-instability region before and after")));
    }
    // Every resolved coefficient of every channel is one test: the largest |z| is judged against
    // the threshold that keeps the family's false-alarm chance that of one test at k σ.
    double worstZ = -1;
    int tests = 0;
    QString worstName;
    for (const auto &ch : allan)
        for (const auto &c : ch.coefficients)
            if (c.resolved) {
                ++tests;
                if (std::fabs(c.z) > worstZ) {
                    worstZ = std::fabs(c.z);
                    worstName = tr("%1 of %2 (%3σ)").arg(c.name, ch.column).arg(c.z, 0, 'f', 1);
                }
            }
    const double zLimit = familyThreshold(k.coefficientSigmas, tests);
    out.push_back(worstZ < 0 ? missing("coefficient_change", k.coefficientSigmas, tr("no IEEE 952 coefficient resolved before and after"))
                             : CriterionResult{QStringLiteral("coefficient_change"), worstZ, zLimit,
                                               worstZ > zLimit ? Outcome::Fail : Outcome::Pass,
                                               tr("largest coefficient change: %1, limit %2σ (%3σ over %n coefficients)", nullptr, tests)
                                                   .arg(worstName)
                                                   .arg(zLimit, 0, 'f', 2)
                                                   .arg(k.coefficientSigmas)});
    // Signal tests: the largest amplitude change and THD after.
    if (!signal.empty()) {
        double change = 0, thd = -1;
        QString changeRun, thdRun;
        for (const auto &s : signal) {
            if (std::fabs(s.change()) > std::fabs(change) || changeRun.isEmpty()) {
                change = s.change();
                changeRun = s.run;
            }
            if (s.thdAfter && *s.thdAfter > thd) {
                thd = *s.thdAfter;
                thdRun = s.run;
            }
        }
        out.push_back({QStringLiteral("signal_amplitude_change"), change, k.signalAmplitudeChange,
                       std::fabs(change) > k.signalAmplitudeChange ? Outcome::Fail : Outcome::Pass,
                       tr("largest signal-test amplitude change %1 % (%2), limit ±%3 %")
                           .arg(change * 100, 0, 'f', 2)
                           .arg(changeRun)
                           .arg(k.signalAmplitudeChange * 100)});
        out.push_back(thd < 0 ? missing("signal_thd", k.signalThd, tr("no sine run measured after"))
                              : CriterionResult{QStringLiteral("signal_thd"), thd, k.signalThd, thd > k.signalThd ? Outcome::Fail : Outcome::Pass,
                                                tr("largest THD after %1 % (%2), limit %3 %").arg(thd * 100, 0, 'f', 2).arg(thdRun).arg(k.signalThd * 100)});
    } else {
        out.push_back(missing("signal_amplitude_change", k.signalAmplitudeChange, tr("no signal-test runs before and after")));
        out.push_back(missing("signal_thd", k.signalThd, tr("no signal-test runs before and after")));
    }
    QStringList fails, passes, open, undecided;
    for (const auto &c : out) {
        (c.outcome == Outcome::Fail ? fails : c.outcome == Outcome::Pass ? passes : open) << c.text;
        // "No significant change" needs what the paper judges by: the spreads and the region.
        if (c.outcome == Outcome::Inconclusive &&
            (c.name == QLatin1String("bias_spread_ratio") || c.name == QLatin1String("scale_spread_ratio") || c.name == QLatin1String("region_change")))
            undecided << c.text;
    }
    if (!fails.isEmpty()) {
        a.overall = Outcome::Fail;
        a.verdict = tr("degraded: %1").arg(fails.join(QStringLiteral("; ")));
    } else if (!undecided.isEmpty()) {
        a.verdict = tr("inconclusive: %1").arg(undecided.join(QStringLiteral("; ")));
    } else if (!passes.isEmpty()) {
        a.overall = Outcome::Pass;
        a.verdict = open.isEmpty() ? tr("no significant change (%n criteria passed)", nullptr, int(passes.size()))
                                   : tr("no significant change (%1 passed, %2 inconclusive)").arg(passes.size()).arg(open.size());
    } else {
        a.verdict = tr("inconclusive: %1").arg(open.join(QStringLiteral("; ")));
    }
    return a;
}

} // namespace imulab::comparison
