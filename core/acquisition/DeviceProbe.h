#pragma once

#include "model/SampleBlock.h"

#include <QObject>
#include <QPointer>

#include <deque>

namespace imulab::io {
class ImuSource;
}

namespace imulab::acquisition {

/// Watches the bench device before the six-position run, so that its set-up can rest on the real
/// unit: the sample rate from the samples' own times (not the wall clock, which a replay runs faster)
/// and the accelerometer noise of the last seconds, which gives the stillness and level thresholds.
/// Samples reach it queued, on the GUI thread.
class DeviceProbe : public QObject
{
    Q_OBJECT
public:
    explicit DeviceProbe(QObject *parent = nullptr);

    /// Starts watching `source` (null: none); forgets what the previous one gave.
    void watch(io::ImuSource *source);
    [[nodiscard]] bool watching() const { return m_source != nullptr; }
    /// Nominal rate, Hz (0 until a second of samples has arrived).
    [[nodiscard]] double rate() const { return m_rate; }
    /// Largest per-axis standard deviation of the specific force over the last `seconds`, m/s²
    /// (0 until that much has arrived). Meaningful only while the unit stands still.
    [[nodiscard]] double accelNoise(double seconds = 2.0) const;
    /// Whether the samples carry a temperature channel.
    [[nodiscard]] bool hasTemperature() const { return m_temperature; }
    [[nodiscard]] qint64 samplesSeen() const { return m_seen; }

Q_SIGNALS:
    void updated();

private:
    void onSamples(const SampleBlock &block);
    [[nodiscard]] double medianInterval() const; ///< s, of the recent samples (0 = none)

    struct Point
    {
        double t;
        double a[3];
    };
    QPointer<io::ImuSource> m_source;
    QMetaObject::Connection m_connection;
    std::deque<Point> m_recent; ///< the last few seconds
    double m_rate = 0;
    double m_rateAt = -1e300; ///< sample time of the last rate estimate
    bool m_temperature = false;
    qint64 m_seen = 0;
};

} // namespace imulab::acquisition
