// The IEEE 1057 fits as properties: on random sines (amplitude, phase, offset, frequency) with white
// noise on an uneven time base with a gap, the 3- and 4-parameter fits recover the truth with an rms
// error within twice the Cramér–Rao bound over 200 trials; the 4-parameter fit converges from the
// DFT estimate alone; the chirp fit is exact on clean data and unbiased where a fit at the centre
// frequency is not; the sweep's start is found without a trigger; THD of a known harmonic; bad input is a clear error, not a number.
#include "analysis/signal/SineFit.h"
#include "analysis/signal/Windows.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imulab::signaltest;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Truth
{
    double f, r, theta, c;
};

/// fs nominal, times jittered by ±30 % of a period and 10 % of the record missing in the middle.
void makeRecord(std::mt19937_64 &rng, const Truth &s, double fs, std::size_t n, double sigma, std::vector<double> &t,
                std::vector<double> &y)
{
    std::uniform_real_distribution<double> jitter(-0.3 / fs, 0.3 / fs);
    std::normal_distribution<double> noise(0.0, sigma);
    t.clear();
    y.clear();
    const double t0 = 12.5; // the record's own clock does not start at 0
    for (std::size_t i = 0; i < n; ++i) {
        if (i > n * 45 / 100 && i < n * 55 / 100)
            continue;
        const double ti = t0 + double(i) / fs + (i == 0 ? 0.0 : jitter(rng));
        t.push_back(ti);
        y.push_back(s.r * std::cos(2 * kPi * s.f * (ti - t0) + s.theta) + s.c + noise(rng));
    }
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

} // namespace

class TestSineFit : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void fitsAreWithinTwiceTheCramerRaoBound()
    {
        std::mt19937_64 rng(20261221);
        std::uniform_real_distribution<double> u(0, 1);
        const double fs = 100, sigma = 0.003;
        const std::size_t n = 1000;
        double e3r = 0, e3p = 0, e4f = 0, e4r = 0, e4p = 0, crbR = 0, crbP3 = 0, crbF = 0, crbP4 = 0;
        const int trials = 200;
        std::vector<double> t, y;
        for (int k = 0; k < trials; ++k) {
            const Truth s{1.0 + 9.0 * u(rng), 0.05 + 0.6 * u(rng), kPi * (2 * u(rng) - 1), 0.02 * (2 * u(rng) - 1)};
            makeRecord(rng, s, fs, n, sigma, t, y);
            QString error;
            const auto a = fit3(t, y, s.f, &error);
            QVERIFY2(a, qPrintable(error));
            const auto b = fit4(t, y, std::nullopt, &error); // started from the DFT estimate
            QVERIFY2(b, qPrintable(error));
            e3r += std::pow(a->amplitude - s.r, 2);
            e3p += std::pow(wrap(a->phaseRad - s.theta), 2);
            e4f += std::pow(b->frequencyHz - s.f, 2);
            e4r += std::pow(b->amplitude - s.r, 2);
            e4p += std::pow(wrap(b->phaseRad - s.theta), 2);
            // The bounds on this time base (white noise σ): R and θ at a known frequency, and f and θ
            // (referred to the first sample) when the frequency is fitted too.
            double mean = 0, spread = 0;
            for (double ti : t)
                mean += (ti - t.front()) / double(t.size());
            for (double ti : t)
                spread += std::pow(ti - t.front() - mean, 2);
            const double m = double(t.size());
            crbR += 2 * sigma * sigma / m;
            crbP3 += 2 * sigma * sigma / (m * s.r * s.r);
            crbF += 2 * sigma * sigma / (s.r * s.r * 4 * kPi * kPi * spread);
            crbP4 += 2 * sigma * sigma / (s.r * s.r) * (1 / m + mean * mean / spread);
        }
        auto within = [&](double squaredErrors, double bound, const char *what) {
            const double rms = std::sqrt(squaredErrors / trials), limit = 2 * std::sqrt(bound / trials);
            QVERIFY2(rms <= limit, qPrintable(QStringLiteral("%1: rms error %2 > 2 × CRB %3").arg(QLatin1String(what)).arg(rms).arg(limit / 2)));
            QVERIFY2(rms >= 0.5 * limit / 2, qPrintable(QStringLiteral("%1: rms error %2 far below the bound %3 (is the noise there?)")
                                                         .arg(QLatin1String(what)).arg(rms).arg(limit / 2)));
        };
        within(e3r, crbR, "3-parameter amplitude");
        within(e3p, crbP3, "3-parameter phase");
        within(e4f, crbF, "4-parameter frequency");
        within(e4r, crbR, "4-parameter amplitude");
        within(e4p, crbP4, "4-parameter phase");
    }

    void theFourParameterFitConvergesFromAnywhereWithinTheDftResolution()
    {
        std::vector<double> t, y;
        for (int i = 0; i < 3000; ++i) { // 30 s at 100 Hz: resolution 1/30 Hz
            t.push_back(i / 100.0);
            y.push_back(0.3 * std::cos(2 * kPi * 6.0123 * t.back() + 0.4) + 0.01);
        }
        for (double start : {6.0123 - 1 / 30.0, 6.0123 - 0.5 / 30.0, 6.0123 + 0.5 / 30.0, 6.0123 + 1 / 30.0}) {
            QString error;
            const auto f = fit4(t, y, start, &error);
            QVERIFY2(f, qPrintable(error));
            QVERIFY2(std::abs(f->frequencyHz - 6.0123) < 1e-9, qPrintable(QString::number(f->frequencyHz, 'g', 12)));
            QVERIFY(std::abs(f->amplitude - 0.3) < 1e-9);
            QVERIFY(std::abs(f->phaseRad - 0.4) < 1e-8);
        }
        QString error;
        const auto dft = estimateFrequency(t, y, &error);
        QVERIFY2(dft && std::abs(*dft - 6.0123) < 0.25 / 30.0, qPrintable(QString::number(dft.value_or(0))));
    }

    void theChirpFitIsExactWhereTheCentreFrequencyFitIsBiased()
    {
        // A 5 → 10 Hz sweep at 0.5 Hz/s (the paper's), 100 Hz: a 2 s window fitted with the sweep law
        // is exact; a 3-parameter fit at the window's centre frequency is not.
        const ChirpLaw law{5.0, 0.5, 1.0};
        std::vector<double> t, y;
        for (int i = 0; i < 1200; ++i) {
            t.push_back(1.0 + i / 100.0);
            const double tau = t.back() - law.startS;
            y.push_back(0.6 * std::cos(2 * kPi * (law.f0Hz * tau + 0.5 * law.rateHzPerS * tau * tau) - 0.7) + 0.002);
        }
        std::vector<double> wt(t.begin() + 600, t.begin() + 800), wy(y.begin() + 600, y.begin() + 800);
        QString error;
        const auto chirp = fitChirp(wt, wy, law, &error);
        QVERIFY2(chirp, qPrintable(error));
        QVERIFY(std::abs(chirp->amplitude - 0.6) < 1e-12);
        QVERIFY(std::abs(chirp->phaseRad + 0.7) < 1e-10);
        QVERIFY(std::abs(chirp->offset - 0.002) < 1e-12);
        QVERIFY(chirp->residualRms < 1e-12);
        QVERIFY(std::abs(chirp->frequencyHz - law.frequencyAt(0.5 * (wt.front() + wt.back()))) < 1e-12);
        const auto centre = fit3(wt, wy, chirp->frequencyHz, &error);
        QVERIFY(centre);
        QVERIFY2(std::abs(centre->amplitude / 0.6 - 1) > 1e-3, qPrintable(QString::number(centre->amplitude, 'g', 10)));
    }

    void theSweepStartIsFoundWithoutATrigger()
    {
        // The record runs before and after the sweep (a shaker started by hand); up and down,
        // clean and noisy, the estimated start finds where the law fits.
        for (const double rate : {0.5, -0.5}) {
            const double f0 = rate > 0 ? 5.0 : 10.0, start = 3.37, duration = 10.0;
            for (const double sigma : {0.0, 0.02}) {
                std::mt19937_64 rng(7);
                std::normal_distribution<double> noise(0.0, 1.0);
                std::vector<double> t, y;
                for (int i = 0; i < 1800; ++i) {
                    const double ti = 20.0 + i / 100.0, tau = ti - 20.0 - start;
                    t.push_back(ti);
                    const double motion = tau >= 0 && tau <= duration ? 0.3 * std::cos(2 * kPi * (f0 * tau + 0.5 * rate * tau * tau)) : 0.0;
                    y.push_back(motion + 0.01 + sigma * noise(rng));
                }
                QString error;
                const auto found = estimateChirpStart(t, y, f0, rate, duration, &error);
                QVERIFY2(found, qPrintable(error));
                const double tolerance = sigma == 0 ? 1e-6 : 2e-3;
                QVERIFY2(std::abs(*found - (20.0 + start)) < tolerance, qPrintable(QString::number(*found - 20.0 - start, 'g', 6)));
                // Without its start the chirp fit would be wrong; with the estimate it reads the amplitude.
                std::vector<double> wt, wy;
                for (std::size_t i = 0; i < t.size(); ++i)
                    if (t[i] >= *found + 2 && t[i] < *found + 3)
                        wt.push_back(t[i]), wy.push_back(y[i]);
                const auto fit = fitChirp(wt, wy, ChirpLaw{f0, rate, *found}, &error);
                QVERIFY(fit);
                QVERIFY2(std::abs(fit->amplitude / 0.3 - 1) < (sigma == 0 ? 1e-6 : 0.02), qPrintable(QString::number(fit->amplitude)));
            }
        }
        // Noise alone, and a record shorter than the sweep, are errors.
        std::mt19937_64 rng(3);
        std::normal_distribution<double> noise(0.0, 0.1);
        std::vector<double> t, y;
        for (int i = 0; i < 1500; ++i)
            t.push_back(i / 100.0), y.push_back(noise(rng));
        QString error;
        QVERIFY(!estimateChirpStart(t, y, 5.0, 0.5, 10.0, &error));
        QVERIFY2(error.contains(QLatin1String("noise")), qPrintable(error));
        QVERIFY(!estimateChirpStart(std::vector<double>(t.begin(), t.begin() + 500), std::vector<double>(y.begin(), y.begin() + 500), 5.0, 0.5,
                                    10.0, &error));
        QVERIFY2(error.contains(QLatin1String("cannot hold")), qPrintable(error));
    }

    void windowsOfASteadySineShareItsPhase()
    {
        // Three cycles per window, overlapping by half (a step of 1.5 cycles), sampled off the window
        // edges: every window's phase is the record's.
        std::vector<double> t, y;
        for (int i = 0; i < 2000; ++i) {
            t.push_back(3.0 + i / 100.0);
            y.push_back(0.2 * std::cos(2 * kPi * 6.3 * (t.back() - 3.0) + 1.1));
        }
        QString error;
        for (Model m : {Model::ThreeParameter, Model::FourParameter}) {
            const auto w = windowFits(t, y, m, 6.3, {}, 3 / 6.3, 0.5, &error);
            QVERIFY2(w, qPrintable(error));
            QVERIFY(w->size() > 20);
            for (const auto &x : *w)
                QVERIFY2(std::abs(std::remainder(x.fit.phaseRad - 1.1, 2 * kPi)) < 1e-8,
                         qPrintable(QStringLiteral("window at %1 s: %2 rad").arg(x.tStart).arg(x.fit.phaseRad)));
            QVERIFY(std::abs(stability(*w).phaseDriftRadPerMin) < 1e-6);
        }
    }

    void theThdOfAKnownHarmonicIsItsRatio()
    {
        std::vector<double> t, y;
        for (int i = 0; i < 777; ++i) { // not an integer number of cycles: least squares, no leakage
            t.push_back(i / 200.0);
            y.push_back(0.5 * std::cos(2 * kPi * 7.3 * t.back()) + 0.01 * std::sin(2 * kPi * 14.6 * t.back()) +
                        0.005 * std::cos(2 * kPi * 21.9 * t.back() + 1));
        }
        QString error;
        const auto h = harmonics(t, y, 7.3, 4, &error);
        QVERIFY2(h, qPrintable(error));
        QCOMPARE(h->amplitudes.size(), std::size_t(4));
        QVERIFY(std::abs(h->amplitudes[1] - 0.01) < 1e-12);
        QVERIFY(std::abs(h->thd - std::hypot(0.01, 0.005) / 0.5) < 1e-12);
        QVERIFY(h->residualRms < 1e-12);
        QCOMPARE(sinadDb(1.0, 0.0), std::numeric_limits<double>::infinity());
        QVERIFY(std::abs(*enob(4.0, 4.0 / std::sqrt(12.0) / 1024) - 10) < 1e-12);
        QVERIFY(!enob(0, 1e-3));
    }

    void whatTheFitLeavesIsThdPlusNoiseAndItsPeak()
    {
        // A 1 % second harmonic and no noise: THD+N is the harmonic; one clipped sample is the peak.
        std::vector<double> t, y;
        for (int i = 0; i < 3000; ++i) {
            t.push_back(i / 100.0);
            y.push_back(0.5 * std::cos(2 * kPi * 6 * t.back() + 0.4) + 0.005 * std::cos(2 * kPi * 12 * t.back()) + 9.8);
        }
        QString error;
        auto fit = fit3(t, y, 6, &error);
        QVERIFY2(fit, qPrintable(error));
        auto left = residualFigures(t, y, *fit);
        QVERIFY2(std::abs(left.thdPlusNoise - 0.01) < 1e-6, qPrintable(QString::number(left.thdPlusNoise)));
        QVERIFY(std::abs(left.peak - 0.005) < 1e-4);
        QVERIFY(std::abs(left.nrmse - (0.005 / std::sqrt(2.0)) / (y.empty() ? 1 : (*std::max_element(y.begin(), y.end()) -
                                                                                      *std::min_element(y.begin(), y.end())))) < 1e-5);
        y[1500] = 10.0; // clipped at the top of the range
        fit = fit3(t, y, 6, &error);
        left = residualFigures(t, y, *fit);
        QVERIFY2(left.peak > 0.1, qPrintable(QString::number(left.peak)));
        // A chirp's residual is taken with its law: none on a clean sweep.
        std::vector<double> tc, yc;
        const ChirpLaw law{5, 0.5, 0};
        for (int i = 0; i < 1000; ++i) {
            tc.push_back(i / 100.0);
            yc.push_back(0.3 * std::cos(2 * kPi * (5 * tc.back() + 0.25 * tc.back() * tc.back()) + 0.1));
        }
        const auto chirp = fitChirp(tc, yc, law, &error);
        QVERIFY2(chirp, qPrintable(error));
        QVERIFY(residualFigures(tc, yc, *chirp, &law).peak < 1e-9);
    }

    void badInputIsAClearError()
    {
        QString error;
        QVERIFY(!fit3({0, 1}, {0, 1}, 1, &error));
        QVERIFY2(error.contains(QStringLiteral("too few")), qPrintable(error));
        QVERIFY(!fit3({0, 1, 2, 3}, {0, 1, 2}, 1, &error));
        QVERIFY(!fit3({0, 1, 2, 3}, {0, 1, NAN, 3}, 1, &error));
        QVERIFY2(error.contains(QStringLiteral("sample 3")), qPrintable(error));
        QVERIFY(!fit3({0, 1, 2, 3}, {0, 1, 2, 3}, 0, &error));
        QVERIFY(!fit3({0, 0, 0, 0}, {0, 1, 2, 3}, 1, &error)); // one time: singular
        QVERIFY2(error.contains(QStringLiteral("singular")), qPrintable(error));
        std::vector<double> t(64), y(64, 1.0);
        for (int i = 0; i < 64; ++i)
            t[std::size_t(i)] = i;
        QVERIFY(!estimateFrequency(t, y, &error)); // constant
        QVERIFY(!fit4(t, y, std::nullopt, &error));
        QVERIFY(!harmonics(t, y, 0.25, 2, &error)); // the second harmonic at Nyquist
    }
};

QTEST_GUILESS_MAIN(TestSineFit)
#include "tst_sinefit.moc"
