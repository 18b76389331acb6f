// The exact segment integrals of an ASD breakpoint table: g-rms for every slope (n = −1 included),
// band-limited g-rms, velocity and displacement rms, against integrals worked by hand and against
// an independent numerical quadrature.
#include "analysis/vibration/Asd.h"
#include "analysis/vibration/ProfileFigures.h"
#include "units/Units.h"

#include <QTest>

#include <cmath>

using namespace imulab::vibration;

namespace {
constexpr double kPi = 3.14159265358979323846;
const double g = imulab::units::kStandardGravity;

bool near(double a, double b, double rel) { return std::abs(a - b) <= rel * std::abs(b); }
#define QVERIFY_NEAR(a, b, rel)                                                                                                  \
    QVERIFY2(near((a), (b), (rel)), qPrintable(QStringLiteral("%1 vs %2").arg(double(a), 0, 'g', 17).arg(double(b), 0, 'g', 17)))

Profile profileOf(std::vector<Breakpoint> table)
{
    Profile p;
    p.breakpoints = std::move(table);
    return p;
}

/// Composite Simpson in u = ln f of asdAt(f)·f^(k+1) du, piece by piece between breakpoints (where
/// the integrand is smooth): independent of the closed forms, it only uses the log-log interpolation.
double quadrature(const std::vector<Breakpoint> &t, double lo, double hi, double k)
{
    const int n = 4000;
    double total = 0;
    for (std::size_t j = 1; j < t.size(); ++j) {
        const double a = std::log(std::max(lo, t[j - 1].frequencyHz)), b = std::log(std::min(hi, t[j].frequencyHz));
        if (!(b > a))
            continue;
        const double h = (b - a) / n;
        double s = 0;
        for (int i = 0; i <= n; ++i) {
            const double f = std::exp(i == n ? b : a + i * h);
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            s += w * asdAt(t, std::min(std::max(f, t.front().frequencyHz), t.back().frequencyHz)) * std::pow(f, k + 1);
        }
        total += s * h / 3;
    }
    return total;
}

// A multi-segment table: +3 dB/oct (n = 1), flat, −3 dB/oct (n = −1 exactly), −6 dB/oct (n = −2).
const std::vector<Breakpoint> kMulti{{20, 0.01}, {80, 0.04}, {350, 0.04}, {1400, 0.01}, {2000, 0.01 * 0.49}};
} // namespace

class TestVibrationAsd : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void slopes()
    {
        QVERIFY_NEAR(slopeExponent(20, 0.01, 80, 0.04), 1.0, 1e-15);
        QVERIFY_NEAR(slopeDbPerOctave(20, 0.01, 80, 0.04), 10 * std::log10(2.0), 1e-14);
        QVERIFY_NEAR(slopeDbPerOctave(100, 0.04, 400, 0.04 * std::pow(10, -0.6)), -3.0, 1e-14);
    }

    void flatSegment()
    {
        // 0.04 g²/Hz over 20–2000 Hz: 0.04 × 1980 = 79.2 g².
        QVERIFY_NEAR(weightedIntegral({{20, 0.04}, {2000, 0.04}}, 0, 1e9, 0), 79.2, 1e-14);
        QVERIFY_NEAR(computeFigures(profileOf({{20, 0.04}, {2000, 0.04}})).grms, std::sqrt(79.2), 1e-14);
    }

    void plus3DbPerOctave()
    {
        // P = 0.01·f/20 on 20–80 Hz: ∫ = 0.0005·(80² − 20²)/2 = 1.5 g².
        QVERIFY_NEAR(weightedIntegral({{20, 0.01}, {80, 0.04}}, 20, 80, 0), 1.5, 1e-14);
    }

    void minus3DbPerOctaveIsLogarithmic()
    {
        // n = −1 exactly: P = 0.04·100/f on 100–400 Hz, ∫ = 0.04·100·ln 4 = 4·ln 4 g².
        QVERIFY_NEAR(weightedIntegral({{100, 0.04}, {400, 0.01}}, 100, 400, 0), 4 * std::log(4.0), 1e-14);
        QCOMPARE(powerLawIntegral(100, 0.04, 400, -1.0), 0.04 * 100 * std::log(4.0));
        // The textbook form cancels next to n = −1; the one used here does not: the neighbours of
        // −1 give the logarithm to the precision the slope changes it by.
        for (double dn : {1e-15, -1e-12, 1e-9, -1e-6}) {
            const double exact = 4 * std::log(4.0) * (1 + dn * std::log(4.0) / 2); // first order in dn
            QVERIFY_NEAR(powerLawIntegral(100, 0.04, 400, -1.0 + dn), exact, 1e-11);
        }
        // A nominal −3.0 dB/oct (n = −0.99658), against the quadrature.
        const std::vector<Breakpoint> nominal{{100, 0.04}, {400, 0.04 * std::pow(10, -0.6)}};
        QVERIFY_NEAR(weightedIntegral(nominal, 100, 400, 0), quadrature(nominal, 100, 400, 0), 1e-10);
    }

    void minus6DbPerOctave()
    {
        // n = −2: P = 0.04·(100/f)², ∫ = 400·(1/100 − 1/400) = 3 g².
        QVERIFY_NEAR(weightedIntegral({{100, 0.04}, {400, 0.0025}}, 100, 400, 0), 3.0, 1e-14);
    }

    void multiSegment()
    {
        // 1.5 + 0.04·270 + 0.04·350·ln 4 + 0.01·1400·(1 − 0.7) g².
        const double hand = 1.5 + 10.8 + 14 * std::log(4.0) + 4.2;
        QVERIFY_NEAR(weightedIntegral(kMulti, 0, 1e9, 0), hand, 1e-14);
        QVERIFY_NEAR(computeFigures(profileOf(kMulti)).grms, std::sqrt(hand), 1e-14);
        QVERIFY_NEAR(computeFigures(profileOf(kMulti)).grms, 5.99234, 1e-5); // worked by hand: sqrt(35.9081)
        QVERIFY_NEAR(weightedIntegral(kMulti, 20, 2000, 0), quadrature(kMulti, 20, 2000, 0), 1e-10);
    }

    void interpolationIsLogLog()
    {
        QVERIFY_NEAR(asdAt(kMulti, 40), 0.02, 1e-14);  // n = 1: halfway in octaves, twice the level
        QVERIFY_NEAR(asdAt(kMulti, 700), 0.02, 1e-14); // n = −1
        QCOMPARE(asdAt(kMulti, 350), 0.04);
        QCOMPARE(asdAt(kMulti, 10), 0.0);
        QCOMPARE(asdAt(kMulti, 2001), 0.0);
    }

    void bandLimited()
    {
        const Profile p = profileOf(kMulti);
        // Inside one segment: ∫40..60 0.0005·f df = 0.0005·(3600 − 1600)/2 = 0.5 g².
        QVERIFY_NEAR(bandGrms(p, 40, 60), std::sqrt(0.5), 1e-14);
        // Across a breakpoint: 0.0005·(6400 − 3600)/2 + 0.04·20 = 0.7 + 0.8 g².
        QVERIFY_NEAR(bandGrms(p, 60, 100), std::sqrt(1.5), 1e-14);
        // Across the −3 dB/oct one: 0.04·(350 − 300) + 14·ln(700/350).
        QVERIFY_NEAR(bandGrms(p, 300, 700), std::sqrt(2 + 14 * std::log(2.0)), 1e-14);
        // Beyond the table nothing is added.
        QVERIFY_NEAR(bandGrms(p, 1, 1e6), computeFigures(p).grms, 1e-14);
    }

    void velocityAndDisplacementFlat()
    {
        // Flat P0 on fa–fb: v² = P0·g²/(2π)²·(1/fa − 1/fb), d² = P0·g²/(2π)⁴·(1/fa³ − 1/fb³)/3.
        const Profile p = profileOf({{20, 0.04}, {2000, 0.04}});
        const auto f = computeFigures(p);
        QVERIFY_NEAR(f.velocityRmsMPerS, std::sqrt(0.04 * g * g / (4 * kPi * kPi) * 0.0495), 1e-13);
        const double d2 = 0.04 * g * g / std::pow(2 * kPi, 4) * (1 / 8000.0 - 1 / 8e9) / 3;
        QVERIFY_NEAR(f.displacementRmsM, std::sqrt(d2), 1e-13);
        QVERIFY_NEAR(f.displacementPeakToPeakM, 6 * std::sqrt(d2), 1e-13);
        // The numbers: 0.04·96.1703/39.4784·0.0495 = 4.8234e-3 → 0.069451 m/s; d² = 0.0024682·4.1667e-5 m², d = 0.32069 mm.
        QVERIFY_NEAR(f.velocityRmsMPerS, 0.069451, 1e-4);
        QVERIFY_NEAR(f.displacementRmsM, 0.32069e-3, 1e-4);
    }

    void velocityAndDisplacementSloped()
    {
        // n = 1 makes P/f² a 1/f law: ∫20..80 0.0005/f df = 0.0005·ln 4 (the logarithmic case again).
        const Profile up = profileOf({{20, 0.01}, {80, 0.04}});
        QVERIFY_NEAR(computeFigures(up).velocityRmsMPerS, std::sqrt(g * g / (4 * kPi * kPi) * 0.0005 * std::log(4.0)), 1e-13);
        // n = 3 (+9 dB/oct) makes P/f⁴ one: P = 0.001·(f/10)³ on 10–20 Hz, ∫ = 1e-6·ln 2.
        const Profile steep = profileOf({{10, 0.001}, {20, 0.008}});
        QVERIFY_NEAR(computeFigures(steep).displacementRmsM, std::sqrt(g * g / std::pow(2 * kPi, 4) * 1e-6 * std::log(2.0)),
                     1e-13);
        // Any table, against the quadrature.
        const auto f = computeFigures(profileOf(kMulti));
        QVERIFY_NEAR(f.velocityRmsMPerS, std::sqrt(g * g / (4 * kPi * kPi) * quadrature(kMulti, 20, 2000, -2)), 1e-9);
        QVERIFY_NEAR(f.displacementRmsM, std::sqrt(g * g / std::pow(2 * kPi, 4) * quadrature(kMulti, 20, 2000, -4)), 1e-9);
    }

    void narrowBandEnvelope()
    {
        // A plateau of 0.1 on 45–60 Hz over a 0.04 background replaces it: + 0.06·15 g².
        Profile p = profileOf({{15, 0.04}, {2000, 0.04}});
        p.narrowBands = {{45, 60, 0.1, 0.067}};
        QVERIFY_NEAR(computeFigures(p).grms, std::sqrt(79.4 + 0.9), 1e-14);
        QVERIFY_NEAR(computeFigures(p).grmsBroadband, std::sqrt(79.4), 1e-14);
        QVERIFY_NEAR(bandGrms(p, 45, 60), std::sqrt(1.5), 1e-14);
        QVERIFY_NEAR(bandGrms(p, 50, 100), std::sqrt(1.0 + 0.04 * 40), 1e-14);
        QCOMPARE(envelopeAsdAt(p, 50), 0.1);
        QCOMPARE(envelopeAsdAt(p, 70), 0.04);
        // Velocity: the band's excess 0.06·g²/(2π)²·(1/45 − 1/60) on top of the background's.
        const double v2 = g * g / (4 * kPi * kPi) * (0.04 * (1 / 15.0 - 1 / 2000.0) + 0.06 * (1 / 45.0 - 1 / 60.0));
        QVERIFY_NEAR(computeFigures(p).velocityRmsMPerS, std::sqrt(v2), 1e-13);
        // Only 5 Hz of the band at a time: a third of the excess.
        QVERIFY_NEAR(instantaneousGrms(p, 5), std::sqrt(79.4 + 0.3), 1e-14);
        QVERIFY_NEAR(instantaneousGrms(p, 100), std::sqrt(79.4 + 0.9), 1e-14);
    }

    void sweepTimes()
    {
        QVERIFY_NEAR(sweepSeconds(15, 2000, 0.1, false), 19850, 1e-14);
        QVERIFY_NEAR(sweepSeconds(2000, 15, 0.1, false), 19850, 1e-14);
        // 5 → 500 Hz is log2(100) = 6.644 octaves; at 1 oct/min, 398.6 s.
        QVERIFY_NEAR(sweepSeconds(5, 500, 1.0, true), 60 * std::log2(100.0), 1e-14);
    }
};

QTEST_GUILESS_MAIN(TestVibrationAsd)
#include "tst_vibration_asd.moc"
