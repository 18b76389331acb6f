#include "acquisition/DeviceProbe.h"

#include "io/ImuSource.h"
#include "io/TimeMapper.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace imulab::acquisition {

namespace {
constexpr double kKeepSeconds = 5.0;
}

DeviceProbe::DeviceProbe(QObject *parent) : QObject(parent) {}

void DeviceProbe::watch(io::ImuSource *source)
{
    disconnect(m_connection);
    m_source = source;
    m_recent.clear();
    m_rate = 0;
    m_rateAt = -1e300;
    m_temperature = false;
    m_seen = 0;
    if (source)
        m_connection = connect(source, &io::ImuSource::samplesReady, this, &DeviceProbe::onSamples, Qt::QueuedConnection);
    Q_EMIT updated();
}

void DeviceProbe::onSamples(const SampleBlock &block)
{
    for (std::size_t i = 0; i < block.size(); ++i) {
        if (!std::isfinite(block.t[i]))
            continue;
        // A clock gone back by seconds is a reconnected device: start again. A few milliseconds back
        // is the host-clock offset settling after the burst buffered before the port opened.
        if (!m_recent.empty() && block.t[i] < m_recent.back().t - 1.0) {
            m_recent.clear();
            m_rateAt = -1e300;
        }
        m_recent.push_back({block.t[i], {block.acc[0][i], block.acc[1][i], block.acc[2][i]}});
    }
    m_seen += qint64(block.size());
    m_temperature = block.hasTemperature();
    while (m_recent.size() > 2 && m_recent.back().t - m_recent.front().t > kKeepSeconds)
        m_recent.pop_front();
    const double span = m_recent.size() > 1 ? m_recent.back().t - m_recent.front().t : 0;
    if (span >= 1.0 && m_recent.back().t - m_rateAt >= 0.5) {
        m_rateAt = m_recent.back().t;
        if (const double dt = medianInterval(); dt > 0)
            m_rate = io::nominalRate(1.0 / dt);
    }
    Q_EMIT updated();
}

double DeviceProbe::medianInterval() const
{
    // The median, not count / span: the first seconds after the port opens carry a burst buffered
    // before, whose host times are pulled together as the clock offset settles.
    std::vector<double> dt;
    dt.reserve(m_recent.size());
    for (std::size_t i = 1; i < m_recent.size(); ++i)
        if (m_recent[i].t > m_recent[i - 1].t)
            dt.push_back(m_recent[i].t - m_recent[i - 1].t);
    return io::median(std::move(dt));
}

double DeviceProbe::accelNoise(double seconds) const
{
    if (m_recent.size() < 11 || m_recent.back().t - m_recent.front().t < seconds * 0.95)
        return 0;
    const double from = m_recent.back().t - seconds;
    double worst = 0;
    for (int a = 0; a < 3; ++a) {
        double n = 0, mean = 0, m2 = 0;
        for (auto it = m_recent.rbegin(); it != m_recent.rend() && it->t >= from; ++it) {
            n += 1;
            const double d = it->a[a] - mean;
            mean += d / n;
            m2 += d * (it->a[a] - mean);
        }
        if (n > 1)
            worst = std::max(worst, std::sqrt(m2 / (n - 1)));
    }
    return worst;
}

} // namespace imulab::acquisition
