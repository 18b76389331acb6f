// The before/after comparison (paper §6) and its verdict: Table 6 gives the paper's spreads and a
// "degraded" verdict naming them; the bias-instability region's width carries a bootstrap 1σ that
// is deterministic and covers what a second record of the same unit reads; the ±50 % rule is a
// failure only beyond the width's own uncertainty; missing inputs leave the verdict inconclusive;
// the coefficients are judged as one family of tests; the criteria are read back from JSON, and a
// wrong one is refused.
#include "analysis/allan/ChannelAnalysis.h"
#include "analysis/comparison/Verdict.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "units/Units.h"

#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::comparison;

namespace {

/// An hour of the paper unit at rest, acc_x's OADEV with intervals and the noise fit.
allan::AllanCurve staticCurve(std::uint64_t seed)
{
    const auto model = *sim::preset(QStringLiteral("paper"));
    sim::VirtualImu imu(model, sim::Environment::torino(), seed);
    imu.setPose(sim::Pose{});
    SampleBlock b;
    imu.generate(std::size_t(3600 * model.sampleRate), b);
    allan::ChannelSettings settings;
    QString error;
    auto r = allan::analyseChannel(QStringLiteral("test"), QStringLiteral("acc_x"), b.acc[0], 1 / model.sampleRate, settings, &error);
    if (!r)
        qFatal("%s", qPrintable(error));
    allan::AllanCurve c;
    c.channel = QStringLiteral("acc_x");
    c.rows = r->curve;
    c.fit = r->fit;
    c.region = r->region;
    return c;
}

RegionEstimate region(double width, double sigma)
{
    RegionEstimate e;
    e.region.width = width;
    e.region.tauLo = 10;
    e.region.tauHi = 10 + width;
    e.widthSigma = sigma;
    e.draws = 400;
    return e;
}

AllanChannelComparison channel(const char *name, double before, double after, double sigma)
{
    AllanChannelComparison c;
    c.column = QLatin1String(name);
    c.before = region(before, sigma);
    c.after = region(after, sigma);
    c.regionChange = after / before - 1;
    c.regionZ = (after - before) / std::hypot(sigma, sigma);
    return c;
}

const CriterionResult &named(const Assessment &a, const char *name)
{
    for (const auto &c : a.criteria)
        if (c.name == QLatin1String(name))
            return c;
    qFatal("no criterion %s", name);
}

} // namespace

class TestComparison : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void table6IsDegradedByItsSpreads()
    {
        using units::kMilliG;
        CalibrationInputs t6{Eigen::Vector3d(-4.9, -4.4, -4.7) * kMilliG, Eigen::Vector3d(-6.8, -8.3, -2.6) * kMilliG,
                             Eigen::Vector3d(-0.02, -0.07, -0.05) * 1e-2, Eigen::Vector3d(-0.14, 0.01, -0.14) * 1e-2};
        const Assessment a = assess(Criteria{}, t6, {}, {});
        const auto &bias = named(a, "bias_spread_ratio");
        QCOMPARE(bias.outcome, Outcome::Fail);
        QVERIFY(std::fabs(bias.value - 2.95466 / 0.25166) < 1e-3);
        QVERIFY2(bias.text.contains(QStringLiteral("×11.7 (0.252 → 2.955 mg")), qPrintable(bias.text));
        const auto &scale = named(a, "scale_spread_ratio");
        QCOMPARE(scale.outcome, Outcome::Fail);
        QVERIFY2(scale.text.contains(QStringLiteral("0.025 → 0.087 %")), qPrintable(scale.text));
        const auto &change = named(a, "bias_change_max");
        QCOMPARE(change.outcome, Outcome::Pass); // 3.9 mg on y, well inside the AIS402's ±20 mg
        QVERIFY(std::fabs(change.value - 3.9 * kMilliG) < 1e-12);
        QCOMPARE(named(a, "region_change").outcome, Outcome::Inconclusive); // no Allan results given
        QCOMPARE(a.overall, Outcome::Fail);
        QVERIFY2(a.verdict.startsWith(QStringLiteral("degraded: bias spread ×11.7")), qPrintable(a.verdict));
        // The same values before and after, with no Allan results: not a pass, the region undecided.
        const CalibrationInputs unchanged{t6.biasBefore, t6.biasBefore, t6.scaleBefore, t6.scaleBefore};
        const Assessment same = assess(Criteria{}, unchanged, {}, {});
        QCOMPARE(same.overall, Outcome::Inconclusive);
        QVERIFY2(same.verdict.startsWith(QStringLiteral("inconclusive: no bias-instability region")), qPrintable(same.verdict));
        // With a region that did not change: no significant change.
        const Assessment whole = assess(Criteria{}, unchanged, {channel("acc_x", 420, 430, 40)}, {});
        QCOMPARE(whole.overall, Outcome::Pass);
        QVERIFY2(whole.verdict.startsWith(QStringLiteral("no significant change")), qPrintable(whole.verdict));
    }

    void theRegionRuleWeighsTheChangeAgainstItsUncertainty()
    {
        // The paper's 420 → 945 s (+125 %): beyond ±50 %; significant with a tight width, not with a loose one.
        std::vector<AllanChannelComparison> tight{channel("acc_x", 420, 945, 40)}, loose{channel("acc_x", 420, 945, 600)},
            within{channel("acc_x", 420, 540, 40)};
        const auto &t = named(assess(Criteria{}, std::nullopt, tight, {}), "region_change");
        QCOMPARE(t.outcome, Outcome::Fail);
        QVERIFY2(t.text.contains(QStringLiteral("+125 %")) && t.text.contains(QStringLiteral("significant")), qPrintable(t.text));
        const auto &l = named(assess(Criteria{}, std::nullopt, loose, {}), "region_change");
        QCOMPARE(l.outcome, Outcome::Inconclusive);
        QVERIFY2(l.text.contains(QStringLiteral("within its uncertainty")), qPrintable(l.text));
        QCOMPARE(named(assess(Criteria{}, std::nullopt, within, {}), "region_change").outcome, Outcome::Pass); // +29 %
        // No uncertainty to weigh it by, or a region the record cut short: not decided.
        std::vector<AllanChannelComparison> unknown{channel("acc_x", 420, 945, 0)};
        const auto &u = named(assess(Criteria{}, std::nullopt, unknown, {}), "region_change");
        QCOMPARE(u.outcome, Outcome::Inconclusive);
        QVERIFY2(u.text.contains(QStringLiteral("unknown")), qPrintable(u.text));
        std::vector<AllanChannelComparison> cut{channel("acc_x", 420, 945, 40)};
        cut[0].after->region.openHi = true;
        const auto &o = named(assess(Criteria{}, std::nullopt, cut, {}), "region_change");
        QCOMPARE(o.outcome, Outcome::Inconclusive);
        QVERIFY2(o.text.contains(QStringLiteral("too short")), qPrintable(o.text));
        // The mean of the axes is what is judged, as the paper's "average among the three axes".
        const auto m = meanRegionChange({channel("acc_x", 400, 900, 40), channel("acc_y", 440, 990, 40), channel("acc_z", 420, 945, 40)});
        QVERIFY(m && m->channels == 3);
        QCOMPARE(m->before, 420.0);
        QCOMPARE(m->after, 945.0);
        QVERIFY(std::fabs(m->sigmaBefore - 40 / std::sqrt(3.0)) < 1e-9);
    }

    void theWidthsUncertaintyCoversASecondRecordOfTheSameUnit()
    {
        const auto a = staticCurve(3), b = staticCurve(4);
        const auto ea = regionWithUncertainty(a.rows, std::sqrt(2.0), 400, 9);
        QVERIFY(ea);
        QVERIFY2(ea->widthSigma > 0 && ea->widthSigma < ea->region.width,
                 qPrintable(QStringLiteral("%1 ± %2 s").arg(ea->region.width).arg(ea->widthSigma)));
        QCOMPARE(regionWithUncertainty(a.rows, std::sqrt(2.0), 400, 9)->widthSigma, ea->widthSigma); // deterministic
        const auto same = compareAllanCurves(a, a, std::sqrt(2.0));
        QVERIFY(same.hasRegions());
        QCOMPARE(same.regionChange, 0.0);
        for (const auto &c : same.coefficients)
            QCOMPARE(c.z, 0.0);
        const auto other = compareAllanCurves(a, b, std::sqrt(2.0));
        QVERIFY(other.hasRegions());
        QVERIFY2(std::fabs(other.regionZ) < 3, qPrintable(QStringLiteral("%1 → %2 s, z %3")
                                                            .arg(other.before->region.width)
                                                            .arg(other.after->region.width)
                                                            .arg(other.regionZ)));
        for (const auto &c : other.coefficients)
            QVERIFY2(!c.resolved || std::fabs(c.z) < 3, qPrintable(QStringLiteral("%1: z %2").arg(c.name).arg(c.z)));
    }

    void manyCoefficientsAreOneFamilyOfTests()
    {
        // 3.3σ alone is beyond 3σ; as the largest of fifteen it is within the Bonferroni limit:
        // erfc(z/√2) = erfc(3/√2)/15 = 1.80e-4 at z = 3.745.
        const auto withZ = [](int count, double largest) {
            AllanChannelComparison c = channel("acc_x", 420, 430, 40);
            for (int i = 0; i < count; ++i)
                c.coefficients.push_back({QStringLiteral("N"), 1, 1, 0.1, 0.1, true, i == 0 ? largest : 0.5});
            return std::vector<AllanChannelComparison>{c};
        };
        const auto &one = named(assess(Criteria{}, std::nullopt, withZ(1, 3.3), {}), "coefficient_change");
        QCOMPARE(one.outcome, Outcome::Fail);
        QVERIFY(std::fabs(one.threshold - 3.0) < 1e-9); // one test: the limit is k itself
        const auto &fifteen = named(assess(Criteria{}, std::nullopt, withZ(15, 3.3), {}), "coefficient_change");
        QCOMPARE(fifteen.outcome, Outcome::Pass);
        QVERIFY2(std::fabs(fifteen.threshold - 3.745) < 0.005, qPrintable(QString::number(fifteen.threshold)));
        QVERIFY2(fifteen.text.contains(QStringLiteral("over 15 coefficients")), qPrintable(fifteen.text));
        QCOMPARE(named(assess(Criteria{}, std::nullopt, withZ(15, 6.4), {}), "coefficient_change").outcome, Outcome::Fail);
    }

    void missingInputsLeaveTheVerdictInconclusive()
    {
        const Assessment a = assess(Criteria{}, std::nullopt, {}, {});
        QCOMPARE(a.overall, Outcome::Inconclusive);
        QVERIFY(a.verdict.startsWith(QStringLiteral("inconclusive")));
        for (const auto &c : a.criteria) {
            QCOMPARE(c.outcome, Outcome::Inconclusive);
            QVERIFY(std::isnan(c.value));
        }
        // A signal-test run that lost amplitude and gained harmonics fails both of its criteria.
        const Assessment s = assess(Criteria{}, std::nullopt, {}, {SignalRunChange{QStringLiteral("sine z"), 1.0, 0.9, 0.001, 0.02}});
        QCOMPARE(named(s, "signal_amplitude_change").outcome, Outcome::Fail);
        QCOMPARE(named(s, "signal_thd").outcome, Outcome::Fail);
    }

    void criteriaAreReadBackAndAWrongOneIsRefused()
    {
        QString error;
        auto c = Criteria::fromJson({{"bias_spread_ratio", 2.0}, {"region_factor", 2.0}}, &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->biasSpreadRatio, 2.0);
        QCOMPARE(c->regionFactor, 2.0);
        QCOMPARE(c->regionChange, 0.5);
        const auto back = Criteria::fromJson(c->toJson(), &error);
        QVERIFY(back && back->toJson() == c->toJson());
        QVERIFY(!Criteria::fromJson({{"bias_spred_ratio", 2.0}}, &error));
        QVERIFY2(error.contains(QStringLiteral("bias_spread_ratio")), qPrintable(error));
        QVERIFY(!Criteria::fromJson({{"region_change", -1.0}}, &error));
        QVERIFY2(error.contains(QStringLiteral("region_change")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestComparison)
#include "tst_comparison.moc"
