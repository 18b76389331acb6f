// Device time → host time: the least-delayed samples anchor the offset, a restarted device clock
// re-anchors, samples without a device clock are spread back from their read; rate and jitter.
#include "io/TimeMapper.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace imulab;
using namespace imulab::io;

namespace {
SampleBlock deviceTimes(std::initializer_list<double> t)
{
    SampleBlock b;
    for (double v : t) {
        b.t.push_back(v);
        b.counter.push_back(b.counter.size());
        for (int k = 0; k < 3; ++k)
            b.acc[k].push_back(0), b.gyro[k].push_back(0);
    }
    return b;
}
} // namespace

class TestTimeMapper : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void theLeastDelayedSampleAnchorsTheOffset()
    {
        TimeMapper m;
        // Device clock starts at 1000 s; reads arrive 30 ms, then 10 ms, then 50 ms after their last sample.
        SampleBlock b = deviceTimes({1000.00, 1000.01});
        m.map(b, 0, 5.04);
        SampleBlock c = deviceTimes({1000.02, 1000.03});
        m.map(c, 0, 5.04);
        SampleBlock d = deviceTimes({1000.04, 1000.05});
        m.map(d, 0, 5.10);
        // The second read had the least delay: its last sample is stamped with its arrival
        QCOMPARE(c.t[1], 5.04);
        // (plus the allowed creep of 200 ppm of the 20 ms from the anchor to this read's last sample)
        QVERIFY(std::abs(d.t[0] - (1000.04 - 1000.03 + 5.04)) <= 4.1e-6);
        QVERIFY(d.t[1] < 5.10); // not stamped with its late arrival
    }

    void aBurstBufferedBeforeTheOpeningKeepsTheDeviceSpacing()
    {
        // 1.5 s of 100 Hz samples the port held when it was opened, all in the first read at 2 ms.
        TimeMapper m;
        SampleBlock b;
        for (int i = 0; i < 151; ++i) {
            b.t.push_back(1000.0 + i * 0.01);
            b.counter.push_back(std::uint64_t(i));
            for (int k = 0; k < 3; ++k)
                b.acc[k].push_back(0), b.gyro[k].push_back(0);
        }
        m.map(b, 0, 0.002);
        QVERIFY(std::abs(b.t.back() - 0.002) < 1e-9); // the last one arrived as it was sampled
        for (std::size_t i = 1; i < b.size(); ++i)
            QVERIFY2(std::abs(b.t[i] - b.t[i - 1] - 0.01) < 1e-9, qPrintable(QString::number(b.t[i] - b.t[i - 1])));
        QVERIFY(std::abs(b.t.front() - (0.002 - 1.5)) < 1e-9); // before the port was opened
    }

    void aRestartedDeviceClockReanchors()
    {
        TimeMapper m;
        SampleBlock b = deviceTimes({500.0, 500.01});
        m.map(b, 0, 1.0);
        SampleBlock c = deviceTimes({0.0, 0.01}); // the unit rebooted
        m.map(c, 0, 2.0);
        QVERIFY(std::abs(c.t[1] - 2.0) < 1e-12);
        QVERIFY(c.t[0] > b.t[1]);
    }

    void samplesWithoutAClockAreSpreadBackAtTheMeasuredPeriod()
    {
        TimeMapper m;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (int read = 1; read <= 50; ++read) {
            SampleBlock b = deviceTimes({nan, nan, nan, nan});
            m.map(b, 0, 0.04 * read); // 4 samples per 40 ms read: 100 Hz
            if (read == 50) {
                QVERIFY(std::abs(b.t[3] - 2.0) < 1e-12);
                QVERIFY(std::abs((b.t[3] - b.t[0]) - 0.03) < 1e-3);
            }
        }
        QVERIFY(std::abs(m.period() - 0.01) < 1e-4);
        QVERIFY(std::abs(m.rateHz() - 100) < 5);
    }

    void aBurstAtTheOpeningDoesNotInflateADeviceClockedRate()
    {
        // 0.5 s buffered before the port opened arrives at once, then 100 Hz as it comes: samples per
        // host second would say 150 Hz for the first window; the device clock says 100 Hz.
        TimeMapper m;
        int k = 0;
        for (; k < 50; ++k) {
            SampleBlock b = deviceTimes({k * 0.01});
            m.map(b, 0, 0.5);
        }
        for (int read = 1; read <= 110; ++read, ++k) {
            SampleBlock b = deviceTimes({k * 0.01});
            m.map(b, 0, 0.5 + read * 0.01);
        }
        QVERIFY2(std::abs(m.rateHz() - 100) < 0.01, qPrintable(QString::number(m.rateHz())));
    }

    void oneHostWindowDoesNotNameTheRate()
    {
        // No device clock, a loaded PC: the first second delivers half the samples, then 100 Hz. The
        // first window says 50 Hz; a recording must not take that for the device's rate.
        TimeMapper m;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        double t = 0;
        for (int read = 0; read < 26; ++read, t += 0.04) { // 2 samples per 40 ms: 50 Hz
            SampleBlock b = deviceTimes({nan, nan});
            m.map(b, 0, t);
        }
        QVERIFY2(std::abs(m.rateHz() - 50) < 3, qPrintable(QString::number(m.rateHz())));
        QVERIFY(!m.rateSettled());
        for (int read = 0; read < 60; ++read, t += 0.04) { // 4 per 40 ms: 100 Hz
            SampleBlock b = deviceTimes({nan, nan, nan, nan});
            m.map(b, 0, t);
        }
        QVERIFY(m.rateSettled());
        QVERIFY2(std::abs(m.rateHz() - 100) < 5, qPrintable(QString::number(m.rateHz())));
    }

    void aDeviceClockNamesTheRateWithinAFewDozenSamples()
    {
        TimeMapper m;
        for (int k = 0; k < 60; ++k) {
            SampleBlock b = deviceTimes({k * 0.01});
            m.map(b, 0, 0.3 + k * 0.02); // arriving at half pace: the device clock still says 100 Hz
        }
        QVERIFY(m.rateSettled());
        QVERIFY2(std::abs(m.rateHz() - 100) < 0.5, qPrintable(QString::number(m.rateHz())));
    }

    void jitterIsTheSpreadOfDeviceIntervals()
    {
        TimeMapper steady, jittery;
        double t = 0;
        for (int i = 0; i < 2000; ++i) {
            SampleBlock a = deviceTimes({i * 0.001});
            steady.map(a, 0, 1.0 + i * 0.001);
            t += 0.001 + ((i % 2) ? 1e-4 : -1e-4);
            SampleBlock b = deviceTimes({t});
            jittery.map(b, 0, 1.0 + t);
        }
        QVERIFY(steady.jitter() < 1e-7);
        QVERIFY(jittery.jitter() > 5e-5 && jittery.jitter() < 2e-4);
        QVERIFY(std::abs(steady.period() - 0.001) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestTimeMapper)
#include "tst_timemapper.moc"
