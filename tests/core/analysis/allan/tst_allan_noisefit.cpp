// The IEEE 952 five-term fit: exact recovery from a noiseless model curve, and recovery of known
// truth from 12-hour, 100 Hz virtual-IMU recordings with fixed seeds.
#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/Coefficients.h"
#include "analysis/allan/NoiseFit.h"
#include "analysis/allan/PhaseData.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "units/Units.h"

#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::allan;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// 12 h at 100 Hz of the three accelerometer axes of a virtual unit with only the given noise.
std::array<std::vector<double>, 3> record(const sim::NoiseParams &noise, std::uint64_t seed, double hours = 12)
{
    sim::ImuModel m = *sim::preset(QStringLiteral("paper"));
    m.accel.noise = noise;
    m.gyro.noise = sim::NoiseParams{};
    m.accel.resolution = m.gyro.resolution = 0;
    m.accel.range = m.gyro.range = 0;
    sim::VirtualImu imu(m, sim::Environment::torino(), seed);
    imu.setPose(sim::Pose{sim::Face::ZUp});
    const auto n = static_cast<std::size_t>(hours * 3600 * m.sampleRate);
    SampleBlock b;
    imu.generate(n, b);
    return {std::move(b.acc[0]), std::move(b.acc[1]), std::move(b.acc[2])};
}

NoiseFit fitChannel(std::vector<double> y)
{
    rateToPhaseInPlace(y, 0.01);
    AllanOptions o;
    o.grid = *TauGrid::parse(QStringLiteral("20"), nullptr);
    const auto r = analyzePhase(y, 0.01, o);
    QString error;
    const auto fit = fitNoiseModel(r.rows, &error);
    if (!fit)
        qFatal("%s", qPrintable(error));
    return *fit;
}

} // namespace

class TestAllanNoiseFit : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void recoversAnExactModelCurve()
    {
        NoiseFit truth;
        truth.Q.value = 2e-5;
        truth.N.value = 1e-4;
        truth.B.value = 3e-5;
        truth.K.value = 4e-7;
        truth.R.value = 1e-8; // above K by τ ≈ 10 s: every term dominates somewhere
        std::vector<AllanRow> rows;
        const std::size_t samples = 100'000'000; // 11.6 days at 100 Hz
        for (double m = 1; m < 2e6; m = std::ceil(m * 1.12)) {
            const double tau = 0.01 * m;
            rows.push_back(AllanRow{Estimator::OADEV, std::size_t(m), tau, samples - 2 * std::size_t(m), truth.model(tau), 0,
                                    AlphaSource::Given, 1e4, 0, 0});
        }
        const auto fit = fitNoiseModel(rows);
        QVERIFY(fit);
        const Coefficient *got[] = {&fit->Q, &fit->N, &fit->B, &fit->K, &fit->R};
        const double want[] = {2e-5, 1e-4, 3e-5, 4e-7, 1e-8};
        for (int j = 0; j < 5; ++j) {
            QVERIFY(got[j]->resolved());
            QVERIFY2(rel(got[j]->value, want[j]) < 1e-6, qPrintable(QString::number(got[j]->value, 'g', 10)));
        }
        QVERIFY(fit->N.sigma > 0 && fit->N.sigma < 1e-6);
    }

    void whiteNoiseAndRandomWalkWithinFivePercent()
    {
        sim::NoiseParams p;
        p.whiteNoise = 1e-4;     // m/s²/√Hz
        p.rateRandomWalk = 1e-5; // m/s²/√s: crosses white at τ = √3·N/K ≈ 17 s
        const auto axes = record(p, 2026);
        for (const auto &y : axes) {
            const NoiseFit f = fitChannel(y);
            QVERIFY2(rel(f.N.value, 1e-4) < 0.05, qPrintable(QString::number(f.N.value)));
            QVERIFY2(rel(f.K.value, 1e-5) < 0.05, qPrintable(QString::number(f.K.value)));
            // The uncertainty is honest: the truth is within 4σ.
            QVERIFY(std::abs(f.N.value - 1e-4) < 4 * f.N.sigma + 1e-9);
            QVERIFY(std::abs(f.K.value - 1e-5) < 4 * f.K.sigma + 1e-9);
            // The classic readings agree with the fit where their line exists.
            QVERIFY(f.readingN && rel(*f.readingN, 1e-4) < 0.05);
        }
    }

    void twoHoursOfWhiteNoiseAndRandomWalkNeedNoOtherTerm()
    {
        // The short record: a five-term fit kept a B flagged few_points and an R of ~2σ that
        // took the long-τ part, and K came out −31 %. Only N and K are there; only they are kept.
        sim::NoiseParams p;
        p.whiteNoise = 1e-4;
        p.rateRandomWalk = 1.9e-5;
        const auto axes = record(p, 2026, 2);
        for (const auto &y : axes) {
            const NoiseFit f = fitChannel(y);
            QVERIFY2(rel(f.N.value, 1e-4) < 0.01, qPrintable(QString::number(f.N.value)));
            QVERIFY2(rel(f.K.value, 1.9e-5) < 0.25, qPrintable(QString::number(f.K.value)));
            QVERIFY(f.K.sigma > 0 && f.K.sigma < 0.25 * f.K.value);
            for (const Coefficient *c : {&f.B, &f.R}) {
                QVERIFY(!c->resolved());
                QVERIFY(c->upperBound > 0 && c->sigma == c->upperBound);
            }
        }
    }

    void refusesCurvesTheModelDoesNotDescribe()
    {
        std::vector<AllanRow> rows;
        for (std::size_t m = 1; m < 1000; m *= 2)
            rows.push_back(AllanRow{Estimator::MDEV, m, 0.01 * double(m), 10000, 1e-3, 0, AlphaSource::Given, 100, 0, 0});
        QString error;
        QVERIFY(!fitNoiseModel(rows, &error));
        QVERIFY2(error.contains(QLatin1String("mdev")), qPrintable(error));
    }

    void biasInstabilityWithinTwentyPercent()
    {
        sim::NoiseParams p;
        p.whiteNoise = 1e-4;
        p.biasInstability = 2e-5; // flat at 1.33e-5 from τ ≈ 60 s on
        p.rateRandomWalk = 2e-7;
        p.flickerTauMin = 0.01;   // a flicker floor across the whole record
        p.flickerTauMax = 1e5;
        const auto axes = record(p, 7);
        for (const auto &y : axes) {
            const NoiseFit f = fitChannel(y);
            QVERIFY2(rel(f.B.value, 2e-5) < 0.20, qPrintable(QString::number(f.B.value)));
            QVERIFY2(rel(f.N.value, 1e-4) < 0.05, qPrintable(QString::number(f.N.value)));
            QVERIFY(f.readingB && rel(*f.readingB, 2e-5) < 0.25);
        }
    }

    void quantizationAndRampWhereTheyDominateADecade()
    {
        sim::NoiseParams q;
        q.quantization = 1e-4;   // m/s: dominates below τ ≈ 1 s
        q.whiteNoise = 1e-5;
        const NoiseFit fq = fitChannel(record(q, 3, 2)[0]);
        QVERIFY2(rel(fq.Q.value, 1e-4) < 0.05, qPrintable(QString::number(fq.Q.value)));
        QVERIFY(!fq.Q.fewPoints);

        sim::NoiseParams r;
        r.whiteNoise = 1e-4;
        r.rateRamp = 1e-8;       // m/s³: dominates above τ ≈ 500 s
        const NoiseFit fr = fitChannel(record(r, 4, 12)[1]);
        QVERIFY2(rel(fr.R.value, 1e-8) < 0.10, qPrintable(QString::number(fr.R.value)));
    }

    void flagsTermsWithoutSupport()
    {
        sim::NoiseParams p;
        p.whiteNoise = 1e-4;
        const NoiseFit f = fitChannel(record(p, 5, 1)[0]);
        QVERIFY(rel(f.N.value, 1e-4) < 0.05);
        // Nothing but white noise: the other terms are zero or barely supported, and said so.
        for (const Coefficient *c : {&f.Q, &f.B, &f.K, &f.R})
            QVERIFY(c->atZero || c->fewPoints || c->value < 0.2 * f.N.value);
        QVERIFY(!f.warnings.isEmpty());
    }

    void datasheetUnitsAreTheConventionalOnes()
    {
        NoiseFit f;
        f.N.value = 1e-3;                       // rad/√s
        f.B.value = 10 * units::kDegreePerHour; // rad/s
        f.K.value = 1e-6;
        const auto gyro = datasheetValues(f, Quantity::AngularRate);
        QCOMPARE(gyro[1].unit, QStringLiteral("deg/sqrt(h)"));
        QVERIFY(rel(gyro[1].value, 1e-3 * 180 / units::kPi * 60) < 1e-12);
        QVERIFY(rel(gyro[2].value, 10.0) < 1e-12);
        QCOMPARE(gyro[3].unit, QStringLiteral("deg/h/sqrt(h)"));
        f.B.value = 50 * units::kMicroG;
        const auto acc = datasheetValues(f, Quantity::Acceleration);
        QCOMPARE(acc[1].unit, QStringLiteral("m/s/sqrt(h)"));
        QVERIFY(rel(acc[3].value, 50.0) < 1e-12);
        QVERIFY(acc[4].name.contains(QLatin1String("not bias instability")));
        QCOMPARE(quantityForColumn(QStringLiteral("acc_x")), Quantity::Acceleration);
        QCOMPARE(quantityForColumn(QStringLiteral("gyro_z")), Quantity::AngularRate);
        QCOMPARE(quantityForColumn(QStringLiteral("phase")), Quantity::Other);
    }

    void biasInstabilityRegionIsInterpolatedOnTheLogLogCurve()
    {
        // σ(τ) = τ^−½ + τ^½/100: minimum 0.2 at τ = 100, √2·σmin crossed where the sum is 0.2828.
        std::vector<AllanRow> rows;
        for (double tau = 1; tau <= 1e5; tau *= 1.05)
            rows.push_back(AllanRow{Estimator::OADEV, 1, tau, 100, 1 / std::sqrt(tau) + std::sqrt(tau) / 100});
        const auto region = biasInstabilityRegion(rows, std::sqrt(2.0));
        QVERIFY(region);
        // Exact roots of 1/√τ + √τ/100 = 0.2√2: √τ = 100(0.1414 ∓ 0.1)… τ = 17.16 and 582.8.
        const double s = 0.2 * std::sqrt(2.0), d = std::sqrt(s * s - 0.04);
        const double lo = std::pow(50 * (s - d), 2), hi = std::pow(50 * (s + d), 2);
        QVERIFY2(rel(region->tauLo, lo) < 2e-3, qPrintable(QString::number(region->tauLo)));
        QVERIFY2(rel(region->tauHi, hi) < 2e-3, qPrintable(QString::number(region->tauHi)));
        QVERIFY(!region->openLo && !region->openHi);
        QVERIFY(rel(region->width, hi - lo) < 3e-3);
        rows.resize(40); // the curve now ends on its way down: the upper end is open
        QVERIFY(biasInstabilityRegion(rows, std::sqrt(2.0))->openHi);
    }
};

QTEST_GUILESS_MAIN(TestAllanNoiseFit)
#include "tst_allan_noisefit.moc"
