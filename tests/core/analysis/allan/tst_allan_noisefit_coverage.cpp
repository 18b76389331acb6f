// Property test of the IEEE 952 fit: over random records (durations, rates, random subsets of the
// five terms), the reported 1σ means what it says, terms that are not there are not reported, a
// term left out has an upper bound that holds, and K is within 25 % on 2-hour records where it is
// the only long-τ term. IMULAB_PROPERTY_CASES scales the case count (default 40 per group; by hand,
// bench_noisefit_coverage runs hundreds).
#include "NoiseFitTrials.h"

#include <QTest>

#include <thread>

using namespace imulab;
using namespace imulab::allan;

namespace {

int cases(int dflt)
{
    const int n = qEnvironmentVariableIntValue("IMULAB_PROPERTY_CASES");
    return n > 0 ? n : dflt;
}

/// Runs the records on both cores; results in the specs' order, so the test is deterministic.
std::vector<std::optional<NoiseFit>> runAll(const std::vector<trials::Spec> &specs)
{
    std::vector<std::optional<NoiseFit>> fits(specs.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < specs.size();)
            fits[i] = trials::run(specs[i]);
    };
    std::thread a(worker), b(worker);
    a.join();
    b.join();
    return fits;
}

trials::Tally tally(const std::vector<trials::Spec> &specs)
{
    const auto fits = runAll(specs);
    trials::Tally t;
    for (std::size_t i = 0; i < specs.size(); ++i)
        t.add(specs[i], fits[i]);
    return t;
}

/// "About 68 % and 95 %": bands wide enough for the binomial scatter of a few dozen cases.
void checkCoverage(const trials::Tally &t, const char *group)
{
    qInfo("%s:\n%s", group, qPrintable(t.summary()));
    QCOMPARE(t.failed, 0);
    for (int j : {1, 2, 3}) { // N, B, K, as the issue asks; Q and R are printed
        const auto r = t.resolved[std::size_t(j)];
        if (r < 12)
            continue;
        const double sd = std::sqrt(0.68 * 0.32 / r);
        QVERIFY2(std::abs(t.fraction1(j) - 0.683) < std::max(0.12, 2.5 * sd),
                 qPrintable(QStringLiteral("%1 %2: %3 % within 1σ").arg(QLatin1String(group), QLatin1String(trials::kTermNames[j])).arg(100 * t.fraction1(j))));
        QVERIFY2(t.fraction2(j) >= 0.85,
                 qPrintable(QStringLiteral("%1 %2: %3 % within 2σ").arg(QLatin1String(group), QLatin1String(trials::kTermNames[j])).arg(100 * t.fraction2(j))));
    }
    for (int j = 0; j < trials::kTerms; ++j) {
        // A term that is not there is reported in few records (the selection's penalty: ~2 %).
        QVERIFY2(t.invented[std::size_t(j)] <= std::max(1.0, 0.06 * t.absent[std::size_t(j)]),
                 qPrintable(QStringLiteral("%1: %2 absent, reported in %3").arg(QLatin1String(trials::kTermNames[j])).arg(t.absent[std::size_t(j)]).arg(t.invented[std::size_t(j)])));
        // A term that is there but left out: its 95 % bound holds.
        if (t.missed[std::size_t(j)] >= 5)
            QVERIFY2(t.boundHeld[std::size_t(j)] >= 0.8 * t.missed[std::size_t(j)],
                     qPrintable(QStringLiteral("%1: bound held in %2 of %3").arg(QLatin1String(trials::kTermNames[j])).arg(t.boundHeld[std::size_t(j)]).arg(t.missed[std::size_t(j)])));
    }
}

} // namespace

class TestAllanNoiseFitCoverage : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void twoHourRecords()
    {
        sim::Rng rng(2);
        std::vector<trials::Spec> specs;
        for (int i = 0; i < cases(40); ++i)
            specs.push_back(trials::randomSpec(rng, 2, 100 + 100 * rng.uniform()));
        checkCoverage(tally(specs), "2 h");
    }

    void twelveHourRecords()
    {
        // 12 h at 10–25 Hz: the long-τ statistics of a 12 h record at a fraction of the samples.
        sim::Rng rng(12);
        std::vector<trials::Spec> specs;
        for (int i = 0; i < cases(40); ++i)
            specs.push_back(trials::randomSpec(rng, 12, 10 + 15 * rng.uniform()));
        checkCoverage(tally(specs), "12 h");
    }

    void anyDurationFromOneToTwentyFourHours()
    {
        sim::Rng rng(24);
        std::vector<trials::Spec> specs;
        for (int i = 0; i < cases(40); ++i) {
            const double hours = std::pow(24.0, rng.uniform());
            const double rate = std::min(10 * std::pow(20.0, rng.uniform()), 1e6 / (hours * 3600));
            specs.push_back(trials::randomSpec(rng, hours, rate));
        }
        checkCoverage(tally(specs), "1–24 h");
    }

    void randomWalkWithinTwentyFivePercentOnTwoHours()
    {
        // K the only long-τ term (white noise, maybe quantization), taking over from white noise
        // between 1.4 s and 24 s (T/5000 … T/300) so that it owns the last two decades: the issue's
        // short record (K = 1.9e-5 against N = 1e-4 crosses at 9 s), where a spurious B and R once
        // took the long-τ part and K came out −31 %.
        sim::Rng rng(31);
        std::vector<trials::Spec> specs;
        for (int i = 0; i < cases(40) / 2; ++i) {
            trials::Spec s = trials::randomSpec(rng, 2, 100, rng.uniform() < 0.5 ? 0x02 : 0x03);
            const double tauK = 1.44 * std::pow(24 / 1.44, rng.uniform());
            s.truth[3] = std::sqrt(3.0) * s.truth[1] / tauK; // K²τ/3 = N²/τ at tauK
            specs.push_back(s);
        }
        const auto fits = runAll(specs);
        int invented = 0;
        for (std::size_t i = 0; i < specs.size(); ++i) {
            QVERIFY(fits[i]);
            const double truth = specs[i].truth[3];
            QVERIFY2(fits[i]->K.resolved(), qPrintable(QStringLiteral("case %1: K %2 not resolved").arg(i).arg(truth)));
            QVERIFY2(std::abs(fits[i]->K.value / truth - 1) < 0.25,
                     qPrintable(QStringLiteral("case %1: K %2 against %3").arg(i).arg(fits[i]->K.value).arg(truth)));
            invented += (fits[i]->B.resolved() ? 1 : 0) + (fits[i]->R.resolved() ? 1 : 0);
        }
        QVERIFY2(invented <= std::max(1, int(specs.size()) / 10), qPrintable(QStringLiteral("B or R invented %1 times").arg(invented)));
    }
};

QTEST_GUILESS_MAIN(TestAllanNoiseFitCoverage)
#include "tst_allan_noisefit_coverage.moc"
