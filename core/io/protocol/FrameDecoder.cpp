#include "io/protocol/FrameDecoder.h"

#include "io/protocol/MavLinkDecoder.h"
#include "io/protocol/TextLineDecoder.h"
#include "io/protocol/VectorNavDecoder.h"
#include "io/protocol/XsensDecoder.h"
#include "platform/VectorState.h"

#include <QStringList>

#include <cmath>
#include <cstring>

namespace imulab::io::protocol {

void FrameDecoder::feed(const char *data, std::size_t n, SampleBlock &out)
{
    platform::clearUpperVectorState();
    m_counters.bytes += n;
    // Compact before appending so the buffer never holds more than one partial frame plus the new bytes.
    if (m_pos > 0) {
        m_buf.erase(m_buf.begin(), m_buf.begin() + static_cast<std::ptrdiff_t>(m_pos));
        m_pos = 0;
    }
    m_buf.insert(m_buf.end(), reinterpret_cast<const unsigned char *>(data),
                 reinterpret_cast<const unsigned char *>(data) + n);
    decode(out);
}

void FrameDecoder::finish(SampleBlock &out)
{
    platform::clearUpperVectorState();
    m_atEnd = true;
    decode(out);
    m_atEnd = false;
    m_counters.discardedBytes += m_buf.size() - m_pos;
    m_buf.clear();
    m_pos = 0;
}

void FrameDecoder::resetStream()
{
    m_buf.clear();
    m_pos = 0;
    m_haveRaw = false;
    onResetStream();
}

void FrameDecoder::noteDeviceCounter(std::uint64_t raw)
{
    const std::uint64_t mod = deviceCounterModulus();
    if (m_haveRaw && mod > 0) {
        const std::uint64_t step = (raw % mod + mod - (m_lastRawCounter % mod)) % mod;
        // step 0 is a repeated frame; step 1 the normal case; more means frames were lost. A wide
        // counter (a text column) that jumps back by more than half its range restarted instead.
        const bool restarted = mod > 65536 && step > mod / 2;
        if (step > 1 && !restarted) {
            m_counters.missingSamples += step - 1;
            m_nextCounter += step - 1;
        }
    }
    m_lastRawCounter = raw;
    m_haveRaw = true;
}

void FrameDecoder::pushSample(SampleBlock &out, double t, const double acc[3], const double gyro[3], double temp)
{
    out.t.push_back(t);
    for (int k = 0; k < 3; ++k) {
        out.acc[k].push_back(acc[k]);
        out.gyro[k].push_back(gyro[k]);
    }
    out.temp.push_back(temp);
    out.counter.push_back(m_nextCounter++);
    ++m_counters.samples;
}

namespace bytes {
float f32FromBits(std::uint32_t bits)
{
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}
double f64FromBits(std::uint64_t bits)
{
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}
std::uint32_t bitsOf(float f)
{
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}
std::uint64_t bitsOf(double d)
{
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}
} // namespace bytes

QStringList protocolNames()
{
    return {QStringLiteral("mavlink"), QStringLiteral("vectornav"), QStringLiteral("xsens"), QStringLiteral("text")};
}

bool parseProtocol(const QString &name, Protocol *out)
{
    const QString n = name.toLower();
    if (n == QLatin1String("mavlink"))
        *out = Protocol::MavLink;
    else if (n == QLatin1String("vectornav") || n == QLatin1String("vn"))
        *out = Protocol::VectorNav;
    else if (n == QLatin1String("xsens") || n == QLatin1String("xbus"))
        *out = Protocol::Xsens;
    else if (n == QLatin1String("text") || n == QLatin1String("csv"))
        *out = Protocol::Text;
    else
        return false;
    return true;
}

std::unique_ptr<FrameDecoder> makeDecoder(Protocol p)
{
    switch (p) {
    case Protocol::MavLink: return std::make_unique<MavLinkDecoder>();
    case Protocol::VectorNav: return std::make_unique<VectorNavDecoder>();
    case Protocol::Xsens: return std::make_unique<XsensDecoder>();
    case Protocol::Text: return std::make_unique<TextLineDecoder>();
    }
    return nullptr;
}

} // namespace imulab::io::protocol
