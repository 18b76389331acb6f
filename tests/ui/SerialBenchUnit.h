#pragma once
// A unit on the bench behind a pseudo-terminal: a virtual IMU that streams MAVLink HIGHRES_IMU at
// real time, for GUI tests of the serial path (device panel, recording, six-position wizard).

#include "core/io/PtyDevice.h"
#include "io/protocol/Encoders.h"
#include "sim/VirtualImu.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>
#include <string>

namespace imulab::test {

/// Generates at real time what is due and writes it to the pty. While `muted` it keeps its clock
/// running but sends nothing (the unit is silent); pullCable() also hangs the port up.
struct SerialBenchUnit
{
    sim::VirtualImu imu;
    std::unique_ptr<io::protocol::FrameEncoder> encoder =
        io::protocol::makeEncoder(io::protocol::Protocol::MavLink);
    PtyDevice pty;
    QTimer timer;
    QElapsedTimer clock;
    qint64 generated = 0;
    qint64 unsent = 0; ///< generated while muted
    bool muted = false;

    SerialBenchUnit(const QString &link, const sim::ImuModel &model, std::uint64_t seed)
        : imu(model, sim::Environment::torino(), seed), pty(link)
    {
        imu.setPose(sim::Pose{sim::Face::ZUp});
        timer.setInterval(10);
        QObject::connect(&timer, &QTimer::timeout, [this] { pump(); });
    }
    bool start()
    {
        if (!pty.plugIn())
            return false;
        clock.start();
        timer.start();
        return true;
    }
    void pullCable()
    {
        muted = true;
        pty.hangUp();
    }
    bool plugBack()
    {
        muted = false;
        return pty.plugIn();
    }
    void pump()
    {
        const qint64 due = qint64(clock.elapsed() * imu.sampleRate() / 1000.0) - generated;
        if (due <= 0)
            return;
        const SampleBlock b = imu.generate(std::size_t(due));
        generated += due;
        if (muted) {
            unsent += due;
            return;
        }
        std::string bytes;
        for (std::size_t i = 0; i < b.size(); ++i)
            encoder->encode(b, i, bytes);
        pty.write(bytes);
    }
};

} // namespace imulab::test
