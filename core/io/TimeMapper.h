#pragma once

#include "model/SampleBlock.h"

#include <cstddef>
#include <limits>
#include <vector>

namespace imulab::io {

/// The nominal rate from a measured one, Hz. The first one-second window is noisy (a burst buffered
/// before the port opened, scheduling), so a rate within 3 % of an output rate IMUs are configured to
/// is taken as that rate (405 → 400); otherwise whole hertz.
double nominalRate(double measured);

/// The median of `values` (0 when empty): a sample interval that a burst or a gap does not move.
double median(std::vector<double> values);

/// Puts device-stamped samples on the host clock and measures the rate and timing jitter.
///
/// With a device clock: host = device + offset, where offset tracks the smallest observed
/// (arrival − device time), i.e. the least-delayed samples; it may creep up by at most 200 ppm of
/// elapsed device time so a device clock slower than the host's does not leave samples in the future.
/// A device clock that jumps backwards (a reboot) re-anchors the offset.
/// The offset is settled once per read (SerialWorker makes a burst the port already held one read),
/// so a burst keeps the device's spacing.
/// Without one: the samples of one read are spread back from its arrival at the measured period;
/// before it is known they share the arrival instant (RecordingSink spreads them at the nominal rate).
class TimeMapper
{
public:
    void reset();
    /// Rewrites b.t[from..] from device time (NaN = none) to host time, given the read's arrival (s).
    void map(SampleBlock &b, std::size_t from, double hostArrival);

    /// Measured rate, Hz: from the device clock's intervals once there are a few dozen (exact from
    /// the start, whatever burst arrived when the port opened), else samples per host second over
    /// the last window of a second.
    [[nodiscard]] double rateHz() const;
    /// rateHz() rests on enough to name the device's rate: a few dozen device-clock intervals, or
    /// two whole host windows. A first host window alone can be short by half on a loaded PC.
    [[nodiscard]] bool rateSettled() const;
    [[nodiscard]] double jitter() const;
    [[nodiscard]] double period() const { return m_period; } ///< s, smoothed sample interval (0 = unknown)
    [[nodiscard]] double lastHostTime() const { return m_lastHost; }
    [[nodiscard]] double lastDeviceTime() const ///< NaN when unknown
    {
        return m_haveDevice ? m_lastDevice : std::numeric_limits<double>::quiet_NaN();
    }
    /// Forget the device clock (after a reconnection the device may have restarted), keep the rate.
    void reanchor()
    {
        m_haveOffset = false;
        m_haveDevice = false; // the interval across a gap is not a sample interval
        m_lastArrival = -1;
    }

private:
    void noteInterval(double dt);

    bool m_haveOffset = false;
    double m_offset = 0;
    double m_lastDevice = 0;
    bool m_haveDevice = false;
    double m_lastHost = -std::numeric_limits<double>::infinity(); ///< a burst from before the start is negative
    double m_lastArrival = -1;
    double m_period = 0;
    double m_var = 0;
    double m_rate = 0;
    double m_windowStart = -1;
    std::size_t m_windowCount = 0;
    std::size_t m_windows = 0; ///< host windows completed
    std::size_t m_deviceIntervals = 0; ///< intervals of the device clock seen
};

} // namespace imulab::io
