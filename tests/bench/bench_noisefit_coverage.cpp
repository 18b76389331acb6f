// The IEEE 952 fit's honesty over many random records, by hand (the CTest property test runs a few
// dozen): bench_noisefit_coverage [cases] [hours|mix] [rate] [subset-bits]
//   e.g. bench_noisefit_coverage 400 2 100     2 h at 100 Hz, random term subsets
//        bench_noisefit_coverage 200 12 100    12 h at 100 Hz
//        bench_noisefit_coverage 300 mix       1–24 h at 10–200 Hz (at most 2 M samples)
//        bench_noisefit_coverage 100 2 100 10  white noise and random walk only (bits: Q1 N2 B4 K8 R16)
// Prints, per term, the share of resolved values within 1σ and 2σ of the truth, how often an absent
// term was reported and how often a missed term's upper bound held; also the K error when K is the
// only long-τ term. VERBOSE=1 prints every record: truth, fit, z = error/σ, MISS where a bound failed.
#include "../core/analysis/allan/NoiseFitTrials.h"

#include <QCoreApplication>

#include <chrono>
#include <cstdio>

using namespace imulab;
using namespace imulab::allan;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const int cases = argc > 1 ? std::atoi(argv[1]) : 200;
    const QString hours = argc > 2 ? QString::fromLatin1(argv[2]) : QStringLiteral("2");
    const double rate = argc > 3 ? std::atof(argv[3]) : 100;
    const int subset = argc > 4 ? std::atoi(argv[4]) : -1;
    const bool verbose = qEnvironmentVariableIsSet("VERBOSE");
    sim::Rng rng(20261218);
    trials::Tally tally;
    double worstK = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < cases; ++i) {
        double h = hours.toDouble(), fs = rate;
        if (hours == QLatin1String("mix")) {
            h = std::pow(10.0, rng.uniform() * std::log10(24.0));
            fs = std::min(std::pow(10.0, 1 + rng.uniform() * std::log10(20.0)), 2e6 / (h * 3600));
        }
        const auto spec = trials::randomSpec(rng, h, fs, subset);
        const auto fit = trials::run(spec);
        tally.add(spec, fit);
        if (verbose && fit) {
            const Coefficient *c[trials::kTerms] = {&fit->Q, &fit->N, &fit->B, &fit->K, &fit->R};
            std::printf("%5.1f h %6.1f Hz |", spec.hours, spec.rate);
            for (int j = 0; j < trials::kTerms; ++j) {
                const double truth = spec.truth[std::size_t(j)];
                if (c[j]->resolved())
                    std::printf(" %s %9.3g =%9.3g z%+5.1f", trials::kTermNames[j], truth, c[j]->value,
                                (c[j]->value - truth) / c[j]->sigma);
                else
                    std::printf(" %s %9.3g <%9.3g %s", trials::kTermNames[j], truth, c[j]->upperBound,
                                truth > c[j]->upperBound ? "MISS " : "     ");
            }
            std::printf("\n");
        }
        if (fit && spec.truth[3] > 0 && spec.truth[2] == 0 && spec.truth[4] == 0 && fit->K.resolved())
            worstK = std::max(worstK, std::abs(fit->K.value / spec.truth[3] - 1));
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s", qPrintable(tally.summary()));
    std::printf("worst |K error| where K is the only long-tau term: %.1f %%\n", 100 * worstK);
    std::printf("%.1f s, %.2f s per record\n", s, s / std::max(1, cases));
    return 0;
}
