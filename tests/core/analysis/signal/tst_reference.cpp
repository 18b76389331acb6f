// The IMU against the reference accelerometer: a known gain and delay between the two, each record
// on its own clock and rate, come back as the amplitude error, the phase difference and the delay;
// over a sweep, H1 has that gain and the phase of that delay, with a coherence near one in the band.
#include "analysis/signal/Reference.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imulab::signaltest;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Record
{
    std::vector<double> t, y;
};

/// `gain`·A·cos(φ(t − delay)) + noise, sampled at `rate` from `t0` for `seconds`; φ is a sine's at
/// `f` or a sweep's from `f` at `sweep` Hz/s (starting at 0 on the common clock).
Record sample(double rate, double t0, double seconds, double f, double sweep, double gain, double delay, double noise,
              unsigned seed)
{
    std::mt19937 gen(seed);
    std::normal_distribution<double> n(0, noise);
    Record r;
    for (double t = t0; t < t0 + seconds; t += 1 / rate) {
        const double s = t - delay;
        r.t.push_back(t);
        r.y.push_back(gain * 2.94 * std::cos(2 * kPi * (f * s + 0.5 * sweep * s * s) + 0.3) + 9.8 + n(gen));
    }
    return r;
}

} // namespace

class TestReference : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aSineGivesTheAmplitudeErrorAndTheDelay()
    {
        // The IMU at 100 Hz starting 3 ms after a 1 kHz reference; it reads 10 % low and 4.2 ms late.
        const Record ref = sample(1000, 0, 30, 6, 0, 1.0, 0, 1e-3, 1);
        const Record imu = sample(100, 0.003, 29.9, 6, 0, 0.9, 0.0042, 1e-3, 2);
        QString error;
        const auto fit = fit3(imu.t, imu.y, 6, &error);
        QVERIFY2(fit, qPrintable(error));
        const auto c = compareWithReference(*fit, imu.t.front(), Model::ThreeParameter, {}, ref.t, ref.y, &error);
        QVERIFY2(c, qPrintable(error));
        QVERIFY2(std::fabs(c->amplitudeError + 0.1) < 1e-4, qPrintable(QString::number(c->amplitudeError)));
        QVERIFY2(std::fabs(c->delayS - 0.0042) < 2e-6, qPrintable(QString::number(c->delayS, 'g', 8)));
        QVERIFY(std::fabs(c->phaseDiffRad + 2 * kPi * 6 * 0.0042) < 1e-4);
        QVERIFY(std::fabs(c->reference.amplitude - 2.94) < 1e-4);
    }

    void aSweepsTransferFunctionHasTheGainAndTheDelaysPhase()
    {
        const Record ref = sample(500, 0, 20, 5, 0.25, 1.0, 0, 1e-3, 3); // 5 → 10 Hz
        const Record imu = sample(100, 0.5, 19, 5, 0.25, 0.8, 0.01, 1e-3, 4);
        QString error;
        const auto h = transferFunction(imu.t, imu.y, ref.t, ref.y, 2.56, 5.5, 9.5, &error);
        QVERIFY2(h, qPrintable(error));
        QVERIFY(h->size() >= 8);
        for (const auto &p : *h) {
            QVERIFY2(p.coherence > 0.99, qPrintable(QStringLiteral("%1 Hz: %2").arg(p.frequencyHz).arg(p.coherence)));
            QVERIFY2(std::fabs(p.gain - 0.8) < 0.02, qPrintable(QStringLiteral("%1 Hz: %2").arg(p.frequencyHz).arg(p.gain)));
            QVERIFY2(std::fabs(p.phaseRad + 2 * kPi * p.frequencyHz * 0.01) < 0.02,
                     qPrintable(QStringLiteral("%1 Hz: %2 rad").arg(p.frequencyHz).arg(p.phaseRad)));
        }
    }

    void aReferenceThatDoesNotCoverTheRecordIsNamed()
    {
        const Record ref = sample(1000, 1, 5, 6, 0, 1, 0, 1e-3, 5);
        const Record imu = sample(100, 0, 10, 6, 0, 1, 0, 1e-3, 6);
        QString error;
        QVERIFY(!resampleAt(imu.t, ref.t, ref.y, &error));
        QVERIFY2(error.contains(QStringLiteral("does not cover")), qPrintable(error));
        QVERIFY(!transferFunction(imu.t, imu.y, ref.t, ref.y, 1, 1, 10, &error));
        const auto fit = fit3(imu.t, imu.y, 6, &error);
        QVERIFY(!compareWithReference(*fit, 0, Model::ThreeParameter, {}, {0, 1}, {0, 1}, &error));
        QVERIFY2(error.contains(QStringLiteral("too few")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestReference)
#include "tst_reference.moc"
