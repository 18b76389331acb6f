#include "io/protocol/VectorNavDecoder.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/Numbers.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace imulab::io::protocol {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxSentence = 512; // longest VN sentence is ~200 characters
constexpr unsigned char kSync = 0xFA;

// Field sizes of the six binary groups (vnproglib BinaryPacketGroupLengths; PROTOCOLS.md §2).
constexpr unsigned char kFieldSize[6][16] = {
    {8, 8, 8, 12, 16, 12, 24, 12, 12, 24, 20, 28, 2, 4, 8, 0},
    {8, 8, 8, 2, 8, 8, 8, 4, 0, 0, 0, 0, 0, 0, 0, 0},
    {2, 12, 12, 12, 4, 4, 16, 12, 12, 12, 12, 2, 40, 0, 0, 0},
    {8, 8, 2, 1, 1, 24, 24, 12, 12, 12, 4, 4, 32, 0, 0, 0},
    {2, 12, 16, 36, 12, 12, 12, 12, 12, 12, 28, 24, 0, 0, 0, 0},
    {2, 24, 24, 12, 12, 12, 12, 12, 12, 4, 4, 68, 64, 0, 0, 0},
};

int hexDigit(unsigned char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

/// Parses comma-separated numbers of a sentence body after the header; false on any bad field.
bool parseNumbers(const unsigned char *p, std::size_t n, double *v, int count)
{
    const char *c = reinterpret_cast<const char *>(p);
    std::size_t pos = 0;
    for (int k = 0; k < count; ++k) {
        if (pos >= n || c[pos] != ',')
            return false;
        ++pos;
        std::size_t end = pos;
        while (end < n && c[end] != ',')
            ++end;
        if (!parseNumber(c + pos, end - pos, v + k))
            return false;
        pos = end;
    }
    return pos == n; // no trailing fields
}

void vec3(const unsigned char *p, double *out)
{
    for (int k = 0; k < 3; ++k)
        out[k] = bytes::f32FromBits(bytes::le32(p + 4 * k));
}
} // namespace

unsigned VectorNavDecoder::binaryFieldSize(int group, int bit)
{
    if (group < 0 || group > 5 || bit < 0 || bit > 15)
        return 0;
    return kFieldSize[group][bit];
}

void VectorNavDecoder::decode(SampleBlock &out)
{
    const std::size_t size = m_buf.size();
    std::size_t i = m_pos;
    while (i < size) {
        const unsigned char c = m_buf[i];
        if (c == '$') {
            if (!decodeAscii(i, out))
                break;
        } else if (c == kSync) {
            if (!decodeBinary(i, out))
                break;
        } else {
            std::size_t j = i + 1;
            while (j < size && m_buf[j] != '$' && m_buf[j] != kSync)
                ++j;
            // Line endings after a sentence are expected, not garbage.
            for (std::size_t k = i; k < j; ++k)
                if (m_buf[k] != '\r' && m_buf[k] != '\n')
                    ++m_counters.discardedBytes;
            i = j;
        }
    }
    m_pos = i;
}

bool VectorNavDecoder::decodeAscii(std::size_t &i, SampleBlock &out)
{
    const unsigned char *b = m_buf.data();
    const std::size_t size = m_buf.size();
    // A sentence ends at CR or LF; a '$' or 0xFA before it means this one was cut short.
    std::size_t end = i + 1;
    while (end < size && end - i <= kMaxSentence && b[end] != '\r' && b[end] != '\n' && b[end] != '$' &&
           b[end] != kSync)
        ++end;
    if (end == size && end - i <= kMaxSentence && !m_atEnd)
        return false; // wait for the terminator (at the end of the stream, the sentence ends there)
    const std::size_t n = end - i;
    if (n > kMaxSentence || (end < size && (b[end] == '$' || b[end] == kSync))) {
        ++m_counters.malformed;
        m_counters.discardedBytes += n;
        i = end;
        return true;
    }
    // Locate the checksum separator from the end: "*HH" or "*HHHH".
    const unsigned char *s = b + i;
    std::size_t star = n;
    for (std::size_t k = n; k-- > 1;)
        if (s[k] == '*') {
            star = k;
            break;
        }
    bool ok = false;
    if (star < n) {
        const std::size_t digits = n - star - 1;
        const unsigned char *body = s + 1;
        const std::size_t bodyLen = star - 1;
        if (digits == 2 && s[star + 1] == 'X' && s[star + 2] == 'X') {
            ok = true; // "no checksum" (host commands in VNERRORDETECTIONMODE_NONE)
        } else if (digits == 2 || digits == 4) {
            unsigned value = 0;
            bool hex = true;
            for (std::size_t k = 0; k < digits; ++k) {
                const int d = hexDigit(s[star + 1 + k]);
                hex = hex && d >= 0;
                value = value * 16 + unsigned(d < 0 ? 0 : d);
            }
            if (hex)
                ok = digits == 2 ? checksum::xor8(body, bodyLen) == value : checksum::xmodem(body, bodyLen) == value;
        }
        if (ok) {
            ++m_counters.frames;
            handleSentence(body, bodyLen, out);
        } else {
            ++m_counters.checksumErrors;
        }
    } else {
        ++m_counters.malformed;
    }
    if (!ok)
        m_counters.discardedBytes += n;
    i = end;
    return true;
}

void VectorNavDecoder::handleSentence(const unsigned char *body, std::size_t n, SampleBlock &out)
{
    if (n < 5 || body[0] != 'V' || body[1] != 'N') {
        ++m_counters.unknownMessages;
        return;
    }
    const auto is = [&](const char *name) { return std::memcmp(body + 2, name, 3) == 0 && (n == 5 || body[5] == ','); };
    double v[16];
    double acc[3] = {kNaN, kNaN, kNaN}, gyro[3] = {kNaN, kNaN, kNaN}, temp = kNaN;
    const unsigned char *fields = body + 5;
    const std::size_t fn = n - 5;
    int accAt = -1, gyroAt = -1, count = 0;
    if (is("IMU")) {
        count = 11, accAt = 3, gyroAt = 6;
    } else if (is("YMR")) {
        count = 12, accAt = 6, gyroAt = 9;
    } else if (is("QMR")) {
        count = 13, accAt = 7, gyroAt = 10;
    } else if (is("MAR")) {
        count = 9, accAt = 3, gyroAt = 6;
    } else if (is("ACC")) {
        count = 3, accAt = 0;
    } else if (is("GYR")) {
        count = 3, gyroAt = 0;
    } else {
        ++m_counters.unknownMessages; // register replies, VNERR, attitude-only sentences
        return;
    }
    if (!parseNumbers(fields, fn, v, count)) {
        ++m_counters.malformed;
        return;
    }
    for (int k = 0; k < 3; ++k) {
        if (accAt >= 0)
            acc[k] = v[accAt + k];
        if (gyroAt >= 0)
            gyro[k] = v[gyroAt + k];
    }
    if (is("IMU"))
        temp = v[9];
    pushSample(out, kNaN, acc, gyro, temp);
}

bool VectorNavDecoder::decodeBinary(std::size_t &i, SampleBlock &out)
{
    const unsigned char *b = m_buf.data();
    const std::size_t size = m_buf.size();
    // Too short for what it claims: wait, or at the end of the stream, not a packet.
    const auto incomplete = [&] {
        if (!m_atEnd)
            return false;
        ++m_counters.discardedBytes;
        ++i;
        return true;
    };
    if (size - i < 2)
        return incomplete();
    const unsigned groups = b[i + 1];
    const auto resync = [&](bool badCrc) {
        if (badCrc)
            ++m_counters.checksumErrors;
        else
            ++m_counters.malformed;
        ++m_counters.discardedBytes;
        ++i;
        return true;
    };
    if (groups == 0 || groups > 0x3F)
        return resync(false);
    int ngroups = 0;
    for (int g = 0; g < 6; ++g)
        ngroups += (groups >> g) & 1;
    const std::size_t header = 2 + 2 * std::size_t(ngroups);
    if (size - i < header)
        return incomplete();
    std::uint16_t masks[6] = {};
    std::size_t payload = 0;
    int gi = 0;
    for (int g = 0; g < 6; ++g) {
        if (!((groups >> g) & 1))
            continue;
        masks[g] = bytes::le16(b + i + 2 + 2 * gi++);
        if (masks[g] == 0)
            return resync(false);
        for (int bit = 0; bit < 16; ++bit)
            if ((masks[g] >> bit) & 1) {
                const unsigned fs = kFieldSize[g][bit];
                if (fs == 0) // unknown or variable-size field: the packet cannot be delimited
                    return resync(false);
                payload += fs;
            }
    }
    const std::size_t total = header + payload + 2;
    if (size - i < total)
        return incomplete();
    if (checksum::xmodem(b + i + 1, total - 1) != 0)
        return resync(true);
    ++m_counters.frames;

    // Walk the payload in group order then bit order, picking the IMU fields.
    const unsigned char *p = b + i + header;
    double t = kNaN, temp = kNaN;
    double acc[3] = {kNaN, kNaN, kNaN}, gyro[3] = {kNaN, kNaN, kNaN};
    double accComp[3] = {kNaN, kNaN, kNaN}, gyroComp[3] = {kNaN, kNaN, kNaN};
    bool haveAcc = false, haveGyro = false, haveAccComp = false, haveGyroComp = false;
    for (int g = 0; g < 6; ++g) {
        for (int bit = 0; bit < 16; ++bit) {
            if (!((masks[g] >> bit) & 1))
                continue;
            const unsigned fs = kFieldSize[g][bit];
            if ((g == 0 || g == 1) && bit == 0) {
                t = double(bytes::le64(p)) * 1e-9; // TimeStartup, ns
            } else if (g == 0 && bit == 5) {
                vec3(p, gyroComp), haveGyroComp = true;
            } else if (g == 0 && bit == 8) {
                vec3(p, accComp), haveAccComp = true;
            } else if (g == 0 && bit == 9) {
                vec3(p, acc), vec3(p + 12, gyro), haveAcc = haveGyro = true;
            } else if (g == 0 && bit == 10) {
                temp = bytes::f32FromBits(bytes::le32(p + 12));
            } else if (g == 2 && bit == 2) {
                vec3(p, acc), haveAcc = true;
            } else if (g == 2 && bit == 3) {
                vec3(p, gyro), haveGyro = true;
            } else if (g == 2 && bit == 4) {
                temp = bytes::f32FromBits(bytes::le32(p));
            } else if (g == 2 && bit == 9) {
                vec3(p, accComp), haveAccComp = true;
            } else if (g == 2 && bit == 10) {
                vec3(p, gyroComp), haveGyroComp = true;
            }
            p += fs;
        }
    }
    if (!haveAcc && haveAccComp)
        std::memcpy(acc, accComp, sizeof acc), haveAcc = true;
    if (!haveGyro && haveGyroComp)
        std::memcpy(gyro, gyroComp, sizeof gyro), haveGyro = true;
    if (haveAcc || haveGyro)
        pushSample(out, t, acc, gyro, temp);
    else
        ++m_counters.unknownMessages;
    i += total;
    return true;
}

} // namespace imulab::io::protocol
