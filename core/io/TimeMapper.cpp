#include "io/TimeMapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imulab::io {

namespace {
constexpr double kCreep = 200e-6;   // max offset drift per second of device time
constexpr double kSmoothing = 0.01; // EMA weight of one interval
} // namespace

double nominalRate(double measured)
{
    static const double kRates[] = {1, 2, 4, 5, 8, 10, 16, 20, 25, 32, 40, 50, 64, 80, 100, 125, 128, 160, 200, 250,
                                    256, 400, 500, 800, 1000, 1600, 2000, 3200, 4000, 8000};
    for (double r : kRates)
        if (std::abs(measured - r) <= 0.03 * r)
            return r;
    return measured >= 1 ? std::round(measured) : measured;
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0;
    const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

void TimeMapper::reset() { *this = TimeMapper(); }

namespace {
constexpr std::size_t kEnoughIntervals = 50;
}

double TimeMapper::rateHz() const
{
    return m_deviceIntervals >= kEnoughIntervals && m_period > 0 ? 1.0 / m_period : m_rate;
}

bool TimeMapper::rateSettled() const { return (m_deviceIntervals >= kEnoughIntervals && m_period > 0) || m_windows >= 2; }

double TimeMapper::jitter() const { return std::sqrt(std::max(0.0, m_var)); }

void TimeMapper::noteInterval(double dt)
{
    if (!(dt > 0) || !std::isfinite(dt))
        return;
    if (m_period <= 0) {
        m_period = dt;
        return;
    }
    // Outliers (a gap) should not drag the period; they still count in the jitter, capped.
    const double d = std::min(dt - m_period, 10 * m_period);
    m_period += kSmoothing * d * (std::abs(d) < m_period ? 1.0 : 0.1);
    m_var += kSmoothing * (d * d - m_var);
}

void TimeMapper::map(SampleBlock &b, std::size_t from, double hostArrival)
{
    const std::size_t n = b.size() - std::min(from, b.size());
    if (n == 0)
        return;
    // Measured rate: samples per host second, over windows of at least a second.
    if (m_windowStart < 0)
        m_windowStart = hostArrival;
    m_windowCount += n;
    if (hostArrival - m_windowStart >= 1.0) {
        m_rate = double(m_windowCount) / (hostArrival - m_windowStart);
        m_windowStart = hostArrival;
        m_windowCount = 0;
        ++m_windows;
    }
    // The offset is settled once per read, from its last device-stamped sample (the least delayed:
    // all of them arrived at once). Settling it sample by sample would put every sample of a burst
    // (what the port buffered before it was opened) on the arrival instant; this way they keep the
    // device clock's spacing, before it.
    double readLastDevice = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = b.size(); i-- > from;)
        if (std::isfinite(b.t[i])) {
            readLastDevice = b.t[i];
            break;
        }
    bool offsetSettled = false;
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = from + j;
        const double dev = b.t[i];
        double host;
        if (std::isfinite(dev)) {
            if (m_haveDevice) {
                if (dev < m_lastDevice - 1.0) { // a restarted device clock
                    m_haveOffset = false;
                    offsetSettled = false;
                } else {
                    noteInterval(dev - m_lastDevice);
                    ++m_deviceIntervals;
                }
            }
            if (!offsetSettled) {
                // The read's last sample, unless the clock restarted within the read: then this one.
                const double anchor = readLastDevice >= dev ? readLastDevice : dev;
                const double candidate = hostArrival - anchor;
                if (!m_haveOffset || candidate < m_offset)
                    m_offset = candidate;
                else if (m_haveDevice)
                    m_offset = std::min(candidate, m_offset + kCreep * std::max(0.0, anchor - m_lastDevice));
                m_haveOffset = true;
                offsetSettled = true;
            }
            m_lastDevice = dev;
            m_haveDevice = true;
            host = dev + m_offset;
        } else {
            if (j == 0 && m_lastArrival >= 0 && hostArrival > m_lastArrival)
                noteInterval((hostArrival - m_lastArrival) / double(n));
            host = hostArrival - double(n - 1 - j) * m_period;
            m_haveDevice = false;
            offsetSettled = false;
        }
        // Host times never go backwards, whatever the device clock did.
        if (host <= m_lastHost)
            host = std::nextafter(m_lastHost, std::numeric_limits<double>::infinity());
        b.t[i] = host;
        m_lastHost = host;
    }
    m_lastArrival = hostArrival;
}

} // namespace imulab::io
