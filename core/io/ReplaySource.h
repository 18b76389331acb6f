#pragma once

#include "io/ImuSource.h"
#include "io/protocol/FrameDecoder.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

namespace imulab::io {

/// Plays a file back as if it were a device: a raw capture (the bytes a serial port delivered, e.g.
/// from SerialSettings::rawCapturePath) through a protocol decoder, or a CSV recording in the
/// `imulab-cli simulate` format. Paced by sample time at `speed` × real time, or unpaced (speed 0).
class ReplaySource : public ImuSource
{
    Q_OBJECT
public:
    /// A raw capture decoded by `decoder`.
    ReplaySource(const QString &path, std::unique_ptr<protocol::FrameDecoder> decoder, QObject *parent = nullptr);
    /// A CSV recording in the simulate format (t,acc_x,...,gyro_z[,temp], SI units).
    static std::unique_ptr<ReplaySource> csv(const QString &path, QObject *parent = nullptr);

    void setSpeed(double speed) { m_speed = speed; }
    /// Sample period used when the protocol carries no device time (t = counter / rate).
    void setNominalRate(double hz) { m_nominalRate = hz; }

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    void tick();
    void emitDue();
    void publishCounters();
    void noteIntervals(const SampleBlock &b);

    QString m_path;
    std::unique_ptr<protocol::FrameDecoder> m_decoder;
    QFile m_file;
    QTimer m_timer;
    QElapsedTimer m_clock;
    SampleBlock m_pending;
    double m_speed = 0;
    double m_nominalRate = 100;
    double m_t0 = 0;
    bool m_haveT0 = false;
    bool m_eof = false;
    std::vector<double> m_intervals; ///< s, the first sample intervals emitted
    std::optional<double> m_lastT;
    double m_rateHz = 0;             ///< of the recording, from m_intervals (0 = not yet known)
};

} // namespace imulab::io
