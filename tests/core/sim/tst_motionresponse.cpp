// The virtual unit under a signal test (paper §5.3): the paper's unit has a 5 Hz bandwidth, so a
// 0.3 g sine at 1.5, 6 and 8 Hz reads with the second-order Butterworth gain and lag of that band
// (fitted with the IEEE 1057 fit); a damaged unit reads it less regularly: a second harmonic and a
// slow amplitude modulation, measured as THD and as the windows' coefficient of variation.
#include "analysis/signal/SineFit.h"
#include "analysis/signal/Windows.h"
#include "sim/ImuModel.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "units/Units.h"

#include <QTest>

#include <cmath>

using namespace imulab;

namespace {

/// 30 s of the y accelerometer under 0.3 g at `hz`, its times and values.
void run(const sim::ImuModel &model, double hz, std::vector<double> &t, std::vector<double> &y)
{
    sim::VirtualImu imu(model, sim::Environment::torino(), 11);
    imu.setPose(sim::Pose{});
    imu.setVibration({sim::SineMotion{1, 0.3 * units::kStandardGravity, hz, 0.0}});
    const SampleBlock b = imu.generate(std::size_t(30 * model.sampleRate));
    t = b.t;
    y = b.values(1);
}

} // namespace

class TestMotionResponse : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void thePapersUnitReadsThroughItsBandwidth_data()
    {
        QTest::addColumn<double>("hz");
        QTest::newRow("1.5 Hz") << 1.5;
        QTest::newRow("6 Hz") << 6.0;
        QTest::newRow("8 Hz") << 8.0;
    }
    void thePapersUnitReadsThroughItsBandwidth()
    {
        QFETCH(double, hz);
        const auto model = *sim::preset(QStringLiteral("paper"));
        QCOMPARE(model.motion.bandwidthHz, 5.0);
        std::vector<double> t, y;
        run(model, hz, t, y);
        QString error;
        const auto fit = signaltest::fit3(t, y, hz, &error);
        QVERIFY2(fit, qPrintable(error));
        const double r = hz / 5.0, gain = 1 / std::sqrt(1 + r * r * r * r);
        const double scale = 1 + model.accel.sensitivity(1, 1) - 1; // the unit's own scale factor on y
        QVERIFY2(std::abs(fit->amplitude / (0.3 * units::kStandardGravity * scale) - gain) < 2e-3,
                 qPrintable(QStringLiteral("%1 Hz: read %2 of the motion, the band passes %3").arg(hz).arg(fit->amplitude / (0.3 * units::kStandardGravity)).arg(gain)));
        if (hz > 5) // clearly attenuated: 0.57 at 6 Hz, 0.36 at 8 Hz
            QVERIFY(fit->amplitude < 0.6 * 0.3 * units::kStandardGravity);
        // sin(ωt) = cos(ωt − π/2), then the band's lag.
        const double lag = std::atan2(std::sqrt(2.0) * r, 1 - r * r);
        QVERIFY(std::abs(std::remainder(fit->phaseRad - (-M_PI / 2 - lag), 2 * M_PI)) < 5e-3);
    }

    void aSweepsPhaseIsTheIntegralOfItsFrequency()
    {
        sim::SineMotion m{1, 1.0, 5.0, 0.3, 0.5, 10.0, true, 2.0}; // 5 → 10 → 5 Hz at 0.5 Hz/s from t = 2 s
        QCOMPARE(m.frequencyAt(1.0), 5.0);
        QCOMPARE(m.frequencyAt(12.0), 10.0);
        QCOMPARE(m.frequencyAt(17.0), 7.5);
        QCOMPARE(m.frequencyAt(30.0), 5.0);
        for (double t = 0.05; t < 30; t += 0.37) {
            const double h = 1e-5, slope = (m.phaseAt(t + h) - m.phaseAt(t - h)) / (2 * h);
            QVERIFY2(std::abs(slope - 2 * M_PI * m.frequencyAt(t)) < 1e-4, qPrintable(QStringLiteral("t = %1 s").arg(t)));
        }
        m.sweepBack = false;
        QCOMPARE(m.frequencyAt(25.0), 10.0);
        QVERIFY(std::abs((m.phaseAt(25 + 1e-5) - m.phaseAt(25 - 1e-5)) / 2e-5 - 2 * M_PI * 10) < 1e-4);
    }

    void aDamagedUnitReadsASineLessRegularly()
    {
        const auto before = *sim::preset(QStringLiteral("paper"));
        const auto after = sim::DamageModel::paperVibration().apply(before);
        QCOMPARE(after.motion.secondHarmonic, 0.02);
        std::vector<double> t, y;
        QString error;
        double thd[2], cv[2];
        int k = 0;
        for (const auto *m : {&before, &after}) {
            run(*m, 1.5, t, y);
            const auto h = signaltest::harmonics(t, y, 1.5, 5, &error);
            QVERIFY2(h, qPrintable(error));
            const auto w = signaltest::windowFits(t, y, signaltest::Model::ThreeParameter, 1.5, {}, 2.0, 0, &error);
            QVERIFY2(w, qPrintable(error));
            thd[k] = h->thd;
            cv[k] = signaltest::stability(*w).cv;
            ++k;
        }
        QVERIFY2(thd[0] < 2e-3, qPrintable(QString::number(thd[0])));
        QVERIFY2(std::abs(thd[1] - 0.02) < 2e-3, qPrintable(QString::number(thd[1])));
        QVERIFY2(cv[1] > 5 * cv[0] && cv[1] > 0.01, qPrintable(QStringLiteral("%1 → %2").arg(cv[0]).arg(cv[1])));
        // Half the exposure, half the distortion.
        QCOMPARE(sim::DamageModel::paperVibration().scaled(0.5).apply(before).motion.modulationDepth, 0.015);
    }
};

QTEST_GUILESS_MAIN(TestMotionResponse)
#include "tst_motionresponse.moc"
