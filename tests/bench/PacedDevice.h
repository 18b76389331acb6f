#pragma once
// Shared by the acquisition benchmarks: the device end of a pty, and CPU clocks.

#include "../core/io/PtyDevice.h"
#include "CpuClock.h"

#include "io/protocol/Encoders.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include <chrono>
#include <ctime>
#include <thread>

namespace imulab::bench {

/// Plays a virtual consumer IMU into `pty` in `protocol` at `rate` Hz, paced in real time, `total`
/// samples, 20 per write (10 ms at 2 kHz, like a UART FIFO drain). Returns this thread's CPU seconds,
/// so a benchmark can subtract the device's work from the process's.
inline double feedPacedDevice(PtyDevice &pty, io::protocol::Protocol protocol, double rate, std::size_t total)
{
    const double c0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    auto model = *sim::preset(QStringLiteral("consumer"));
    model.sampleRate = rate;
    sim::VirtualImu imu(model, sim::Environment::torino(), 1);
    auto enc = io::protocol::makeEncoder(protocol);
    pty.write(enc->preamble());
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t sent = 0; sent < total; sent += 20) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(double(sent) / rate));
        const SampleBlock b = imu.generate(20);
        std::string bytes;
        for (std::size_t i = 0; i < b.size(); ++i)
            enc->encode(b, i, bytes);
        pty.write(bytes);
    }
    return cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - c0;
}

} // namespace imulab::bench
