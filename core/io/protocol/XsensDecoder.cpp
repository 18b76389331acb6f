#include "io/protocol/XsensDecoder.h"

#include "io/protocol/FrameScan.h"

#include <cmath>
#include <limits>

namespace imulab::io::protocol {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr unsigned char kPreamble = 0xFA;

struct Header
{
    std::size_t size = 0, len = 0;
    [[nodiscard]] std::size_t total() const { return size + len + 1; }
};

/// The header of the candidate frame at b (n bytes there); false when it is incomplete.
bool readHeader(const unsigned char *b, std::size_t n, Header *h)
{
    if (n < 4)
        return false;
    h->len = b[3];
    h->size = 4;
    if (h->len == 0xFF) { // extended length: two big-endian bytes follow
        if (n < 6)
            return false;
        h->len = bytes::be16(b + 4);
        h->size = 6;
    }
    return true;
}

bool sumIsZero(const unsigned char *b, std::size_t total)
{
    unsigned sum = 0;
    for (std::size_t k = 1; k < total; ++k)
        sum += b[k];
    return (sum & 0xFF) == 0;
}

/// MTData2 items (id u16, size u8, data) fill the payload exactly.
bool itemsFill(const unsigned char *p, std::size_t n)
{
    std::size_t pos = 0;
    while (pos + 3 <= n)
        pos += 3 + p[pos + 2];
    return pos == n;
}

/// Whether an MTData2 frame whose sum and items both check starts at b (n bytes there).
Verdict verifies(const unsigned char *b, std::size_t n)
{
    Header h;
    if (!readHeader(b, n, &h))
        return Verdict::NeedMore;
    if (b[2] != XsensDecoder::kMtData2 || h.len > XsensDecoder::kMaxPayload)
        return Verdict::DoesNot;
    if (n < h.total())
        return Verdict::NeedMore;
    return sumIsZero(b, h.total()) && itemsFill(b + h.size, h.len) ? Verdict::Verifies : Verdict::DoesNot;
}

} // namespace

std::size_t xsensNumber(const unsigned char *p, unsigned precision, double *out)
{
    switch (precision & 3u) {
    case 0: *out = bytes::f32FromBits(bytes::be32(p)); return 4;
    case 1: *out = double(std::int32_t(bytes::be32(p))) / 1048576.0; return 4; // Fp12.20
    case 2: // Fp16.32: the 32-bit fraction first, then the signed 16-bit integer part
        *out = double(std::int16_t(bytes::be16(p + 4))) + double(bytes::be32(p)) / 4294967296.0;
        return 6;
    default: *out = bytes::f64FromBits(bytes::be64(p)); return 8;
    }
}

void XsensDecoder::decode(SampleBlock &out)
{
    const unsigned char *b = m_buf.data();
    const std::size_t size = m_buf.size();
    std::size_t i = m_pos;
    // Not a frame here: resync at the next byte, as 0xFA is common inside big-endian floats.
    const auto resync = [&] {
        ++m_counters.discardedBytes;
        ++i;
    };
    while (i < size) {
        if (b[i] != kPreamble) {
            std::size_t j = i + 1;
            while (j < size && b[j] != kPreamble)
                ++j;
            m_counters.discardedBytes += j - i;
            i = j;
            continue;
        }
        const std::size_t avail = size - i;
        Header h;
        if (!readHeader(b + i, avail, &h)) {
            if (!m_atEnd)
                break;
            resync();
            continue;
        }
        if (h.len > kMaxPayload) {
            ++m_counters.malformed;
            resync();
            continue;
        }
        const std::size_t total = h.total();
        if (avail < total) {
            if (!m_atEnd)
                break;
            resync();
            continue;
        }
        if (!sumIsZero(b + i, total)) {
            ++m_counters.checksumErrors;
            resync();
            continue;
        }
        const unsigned mid = b[i + 2];
        const unsigned char *payload = b + i + h.size;
        if (mid == kMtData2 && itemsFill(payload, h.len)) {
            ++m_counters.frames;
            handleMtData2(payload, h.len, out);
            i += total;
            continue;
        }
        // Only the 8-bit sum vouches for this one, and one garbage header in 256 passes it: skip it
        // only when no MTData2 frame that verifies starts inside it, or it would swallow those.
        const Verdict hidden = hidesFrame(b + i, total, avail, [](unsigned char c) { return c == kPreamble; }, verifies);
        if (hidden == Verdict::NeedMore && !m_atEnd)
            break;
        if (hidden == Verdict::Verifies) {
            resync();
            continue;
        }
        ++m_counters.frames;
        if (mid == kMtData2)
            ++m_counters.malformed; // its items do not fill it
        else
            ++m_counters.unknownMessages;
        i += total;
    }
    m_pos = i;
}

void XsensDecoder::handleMtData2(const unsigned char *p, std::size_t n, SampleBlock &out)
{
    double acc[3] = {kNaN, kNaN, kNaN}, gyro[3] = {kNaN, kNaN, kNaN}, t = kNaN, temp = kNaN;
    bool haveAcc = false, haveGyro = false, clipped = false;
    bool haveCounter = false;
    unsigned counter = 0;
    std::size_t pos = 0;
    while (pos < n) { // the items fill the payload exactly (checked before)
        const unsigned id = bytes::be16(p + pos);
        const std::size_t sz = p[pos + 2];
        const unsigned char *d = p + pos + 3;
        const unsigned quantity = id & 0xFFF0u, precision = id & 3u;
        const std::size_t width = precision == 0 || precision == 1 ? 4 : precision == 2 ? 6 : 8;
        switch (quantity) {
        case 0x4020: // Acceleration, m/s²
        case 0x8020: // RateOfTurn, rad/s
            if (sz == 3 * width) {
                double *v = quantity == 0x4020 ? acc : gyro;
                for (int k = 0; k < 3; ++k)
                    xsensNumber(d + k * width, precision, v + k);
                (quantity == 0x4020 ? haveAcc : haveGyro) = true;
            } else {
                ++m_counters.malformed;
            }
            break;
        case 0x0810: // Temperature, °C
            if (sz == width)
                xsensNumber(d, precision, &temp);
            break;
        case 0x1020: // PacketCounter
            if (sz == 2)
                counter = bytes::be16(d), haveCounter = true;
            break;
        case 0x1060: // SampleTimeFine, 10 kHz ticks, wraps at 2^32
            if (sz == 4) {
                const std::uint32_t ticks = bytes::be32(d);
                if (m_haveTicks && ticks < m_lastTicks)
                    ++m_tickWraps;
                m_lastTicks = ticks;
                m_haveTicks = true;
                t = (double(m_tickWraps) * 4294967296.0 + ticks) * 1e-4;
            }
            break;
        case 0xE020: // StatusWord
            if (sz == 4)
                clipped = (bytes::be32(d) & kClipMask) != 0;
            break;
        default: break; // orientation, GNSS, ... not an IMU sample
        }
        pos += 3 + sz;
    }
    if (haveCounter)
        noteDeviceCounter(counter);
    if (!haveAcc && !haveGyro) {
        ++m_counters.unknownMessages;
        return;
    }
    if (clipped)
        ++m_counters.clippedSamples;
    pushSample(out, t, acc, gyro, temp);
}

} // namespace imulab::io::protocol
