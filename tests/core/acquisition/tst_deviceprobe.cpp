// The bench-device probe behind the wizard's set-up: the rate from the samples' own times, robust to
// the burst buffered before the port opened; the accelerometer noise of the last seconds; a device
// that reconnects with its clock gone back starts a new estimate.
#include "acquisition/DeviceProbe.h"
#include "io/ImuSource.h"

#include <QRandomGenerator>
#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::acquisition;

namespace {

class ScriptedSource : public io::ImuSource
{
public:
    void start() override {}
    void stop() override {}
    /// `n` samples at `rate` from host time `t0`, still, with white noise of `sigma` m/s².
    void send(double t0, double rate, int n, double sigma, double step = -1)
    {
        SampleBlock b;
        b.reserve(std::size_t(n), false);
        for (int i = 0; i < n; ++i) {
            b.t.push_back(t0 + i * (step > 0 ? step : 1.0 / rate));
            for (int a = 0; a < 3; ++a) {
                b.acc[std::size_t(a)].push_back((a == 2 ? 9.81 : 0.0) + sigma * gauss());
                b.gyro[std::size_t(a)].push_back(0.0);
            }
            b.counter.push_back(std::uint64_t(m_counter++));
        }
        Q_EMIT samplesReady(b);
    }

private:
    double gauss()
    {
        const double u1 = 1.0 - m_random.generateDouble(), u2 = m_random.generateDouble();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
    }
    QRandomGenerator m_random{7};
    qint64 m_counter = 0;
};

} // namespace

class TestDeviceProbe : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void rateAndNoiseFromTheSamples()
    {
        ScriptedSource source;
        acquisition::DeviceProbe probe;
        probe.watch(&source);
        QVERIFY(probe.watching());
        for (int k = 0; k < 10; ++k)
            source.send(k * 0.25, 200, 50, 0.02);
        QTRY_COMPARE(probe.samplesSeen(), qint64(500));
        QCOMPARE(probe.rate(), 200.0);
        QVERIFY2(std::abs(probe.accelNoise(2.0) - 0.02) < 0.004, qPrintable(QString::number(probe.accelNoise(2.0))));
        QCOMPARE(probe.accelNoise(10.0), 0.0); // not yet 10 s of samples
        QVERIFY(!probe.hasTemperature());
    }

    void aBurstAtTheOpeningDoesNotInflateTheRate()
    {
        // 0.6 s buffered before the port opened arrives squeezed into 0.1 s of host time, then the
        // stream runs at 100 Hz: count / span would say ~120 Hz over the first seconds.
        ScriptedSource source;
        acquisition::DeviceProbe probe;
        probe.watch(&source);
        source.send(0.0, 100, 60, 0.01, 0.1 / 60);
        for (int k = 0; k < 8; ++k)
            source.send(0.1 + k * 0.25, 100, 25, 0.01);
        QTRY_COMPARE(probe.samplesSeen(), qint64(260));
        QCOMPARE(probe.rate(), 100.0);
    }

    void aReconnectedDeviceStartsAgain()
    {
        ScriptedSource source;
        acquisition::DeviceProbe probe;
        probe.watch(&source);
        for (int k = 0; k < 8; ++k)
            source.send(100 + k * 0.25, 100, 25, 0.01);
        QTRY_COMPARE(probe.rate(), 100.0);
        // The device restarts at a new rate, its clock back at zero.
        for (int k = 0; k < 8; ++k)
            source.send(k * 0.25, 400, 100, 0.01);
        QTRY_COMPARE(probe.samplesSeen(), qint64(1000));
        QCOMPARE(probe.rate(), 400.0);
        // Watching nothing forgets it all.
        probe.watch(nullptr);
        QVERIFY(!probe.watching());
        QCOMPARE(probe.rate(), 0.0);
        QCOMPARE(probe.samplesSeen(), qint64(0));
    }
};

QTEST_GUILESS_MAIN(TestDeviceProbe)
#include "tst_deviceprobe.moc"
