// Random noise-fit trials against known truth, shared by the coverage property test (CTest) and the
// by-hand benchmark with many more cases (tests/bench/bench_noisefit_coverage).
#pragma once

#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/NoiseFit.h"
#include "analysis/allan/PhaseData.h"
#include "sim/ChannelNoise.h"
#include "sim/Random.h"

#include <QString>

#include <array>
#include <cmath>
#include <cstdio>

namespace imulab::allan::trials {

constexpr int kTerms = 5;
constexpr const char *kTermNames[kTerms] = {"Q", "N", "B", "K", "R"};
constexpr double kFlicker = 0.44127218812745944; // 2 ln2 / π

/// One record: its truth (squared-coefficient model of NoiseFit), length and rate.
struct Spec
{
    std::array<double, kTerms> truth{}; ///< Q, N, B, K, R; 0 = absent
    double hours = 2;
    double rate = 100;
    std::uint64_t seed = 1;
};

/// A random subset of Q, B, K, R on top of white noise (every real sensor has it), each term at a
/// level where it takes over for a stretch of the record's τ range [τ0, T/4]: Q below 10 τ0, B from
/// between 0.5 s and T/1000 on, K and R in the last decades but at least one decade before the end.
/// `forced` ≥ 0 fixes the subset (bit j = term j of Q, N, B, K, R).
inline Spec randomSpec(sim::Rng &rng, double hours, double rate, int forced = -1)
{
    Spec s;
    s.hours = hours;
    s.rate = rate;
    s.seed = rng.nextU64();
    const unsigned subset = forced >= 0 ? unsigned(forced) : unsigned(rng.nextU64() & 0x1d) | 0x2;
    const double T = hours * 3600, tau0 = 1 / rate, N = 1e-4;
    auto logUniform = [&](double lo, double hi) {
        hi = std::max(hi, lo);
        return std::pow(10.0, std::log10(lo) + rng.uniform() * std::log10(hi / lo));
    };
    s.truth[1] = N;
    if (subset & 0x1)
        s.truth[0] = N * std::sqrt(logUniform(2 * tau0, 10 * tau0) / 3); // 3Q²/τ² = N²/τ there
    double tauB = 0;
    if (subset & 0x4) {
        tauB = logUniform(300 * tau0, T / 1000); // far enough from τ0 for the floor to be flat there
        s.truth[2] = N / std::sqrt(kFlicker * tauB); // the floor meets white noise at tauB
    }
    auto base = [&](double tau) { return N * N / tau + kFlicker * s.truth[2] * s.truth[2] + s.truth[3] * s.truth[3] * tau / 3; };
    double tauK = 0;
    if (subset & 0x8) {
        tauK = tauB > 0 ? logUniform(10 * tauB, T / 40) : logUniform(T / 5000, T / 40);
        s.truth[3] = std::sqrt(3 * base(tauK) / tauK);
    }
    if (subset & 0x10) {
        const double tauR = logUniform(std::max(T / 200, 3 * tauK), T / 10);
        s.truth[4] = std::sqrt(2 * base(tauR)) / tauR;
    }
    return s;
}

/// Simulates the record with the virtual IMU's noise generator and fits its OADEV curve
/// (20 τ per decade, with noise ID and EDF), as `imulab-cli allan --taus 20 --ci --fit` does.
inline std::optional<NoiseFit> run(const Spec &s)
{
    sim::NoiseParams p;
    p.quantization = s.truth[0];
    p.whiteNoise = s.truth[1];
    p.biasInstability = s.truth[2];
    p.rateRandomWalk = s.truth[3];
    p.rateRamp = s.truth[4];
    p.flickerTauMin = 1 / s.rate; // the floor reaches τ0 (a shorter process would add white noise)
    p.flickerTauMax = 20 * s.hours * 3600;
    sim::ChannelNoise noise(p, s.rate, s.seed, 0);
    std::vector<double> y(static_cast<std::size_t>(s.hours * 3600 * s.rate));
    y.reserve(y.size() + 1);
    for (auto &v : y)
        v = noise.next();
    const double tau0 = 1 / s.rate;
    rateToPhaseInPlace(y, tau0);
    AllanOptions o;
    o.grid = *TauGrid::parse(QStringLiteral("20"), nullptr);
    const auto r = analyzePhase(y, tau0, o);
    return fitNoiseModel(r.rows);
}

/// Per term: how often the truth was within 1σ and 2σ of a resolved value, how often an absent term
/// was reported resolved, how often a present term was not resolved and whether its bound held.
struct Tally
{
    std::array<int, kTerms> resolved{}, within1{}, within2{}, invented{}, absent{}, missed{}, boundHeld{};
    int trials = 0, failed = 0;

    void add(const Spec &s, const std::optional<NoiseFit> &fit)
    {
        ++trials;
        if (!fit) {
            ++failed;
            return;
        }
        const Coefficient *c[kTerms] = {&fit->Q, &fit->N, &fit->B, &fit->K, &fit->R};
        for (int j = 0; j < kTerms; ++j) {
            const double truth = s.truth[std::size_t(j)];
            if (truth == 0) {
                ++absent[std::size_t(j)];
                invented[std::size_t(j)] += c[j]->resolved() ? 1 : 0;
            } else if (c[j]->resolved()) {
                ++resolved[std::size_t(j)];
                const double z = std::abs(c[j]->value - truth) / c[j]->sigma;
                within1[std::size_t(j)] += z <= 1 ? 1 : 0;
                within2[std::size_t(j)] += z <= 2 ? 1 : 0;
            } else {
                ++missed[std::size_t(j)];
                boundHeld[std::size_t(j)] += truth <= c[j]->upperBound ? 1 : 0;
            }
        }
    }
    [[nodiscard]] double fraction1(int j) const { return resolved[std::size_t(j)] ? double(within1[std::size_t(j)]) / resolved[std::size_t(j)] : 0; }
    [[nodiscard]] double fraction2(int j) const { return resolved[std::size_t(j)] ? double(within2[std::size_t(j)]) / resolved[std::size_t(j)] : 0; }

    [[nodiscard]] QString summary() const
    {
        QString out = QStringLiteral("%1 trials, %2 without a fit\n").arg(trials).arg(failed);
        for (int j = 0; j < kTerms; ++j)
            out += QStringLiteral("  %1: resolved %2, within 1σ %3 %, within 2σ %4 %; not resolved %5 (bound held %6); "
                                  "absent %7, reported anyway %8\n")
                       .arg(QLatin1String(kTermNames[j]))
                       .arg(resolved[std::size_t(j)])
                       .arg(100 * fraction1(j), 0, 'f', 1)
                       .arg(100 * fraction2(j), 0, 'f', 1)
                       .arg(missed[std::size_t(j)])
                       .arg(boundHeld[std::size_t(j)])
                       .arg(absent[std::size_t(j)])
                       .arg(invented[std::size_t(j)]);
        return out;
    }
};

} // namespace imulab::allan::trials
