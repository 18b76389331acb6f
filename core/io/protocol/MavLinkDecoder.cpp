#include "io/protocol/MavLinkDecoder.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/FrameScan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace imulab::io::protocol {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr unsigned char kMagicV1 = 0xFE, kMagicV2 = 0xFD;
constexpr std::size_t kSignatureLen = 13;

bool isMagic(unsigned char c) { return c == kMagicV1 || c == kMagicV2; }

struct Header
{
    std::size_t size = 0; ///< 10 (v2) or 6 (v1) bytes
    unsigned len = 0, seq = 0, sysid = 0, compid = 0, msgid = 0;
    bool parsable = true; ///< false: v2 incompatibility flags we do not know
    bool isSigned = false;
    [[nodiscard]] std::size_t crcEnd() const { return size + len + 2; }
    [[nodiscard]] std::size_t frameLen() const { return crcEnd() + (isSigned ? kSignatureLen : 0); }
};

/// The header of the candidate frame at b (a magic byte, n bytes there); false when it is incomplete.
bool readHeader(const unsigned char *b, std::size_t n, Header *h)
{
    const bool v2 = b[0] == kMagicV2;
    h->size = v2 ? 10 : 6;
    if (n < h->size)
        return false;
    h->len = b[1];
    if (v2) {
        const unsigned incompat = b[2];
        h->parsable = !(incompat & ~0x01u);
        h->isSigned = incompat & 0x01u;
        h->seq = b[4];
        h->sysid = b[5];
        h->compid = b[6];
        h->msgid = unsigned(b[7]) | (unsigned(b[8]) << 8) | (unsigned(b[9]) << 16);
    } else {
        h->seq = b[2];
        h->sysid = b[3];
        h->compid = b[4];
        h->msgid = b[5];
    }
    return true;
}

bool crcMatches(const unsigned char *b, const Header &h, unsigned char crcExtra)
{
    const std::uint16_t crc = checksum::mcrf4xxUpdate(checksum::mcrf4xx(b + 1, h.size - 1 + h.len), crcExtra);
    return crc == bytes::le16(b + h.size + h.len);
}

/// Whether a frame of a known message whose CRC matches starts at b (n bytes there).
Verdict verifies(const unsigned char *b, std::size_t n)
{
    Header h;
    if (!readHeader(b, n, &h))
        return Verdict::NeedMore;
    unsigned char extra = 0;
    unsigned maxLen = 0;
    if (!h.parsable || !MavLinkDecoder::messageInfo(h.msgid, &extra, &maxLen) || h.len > maxLen)
        return Verdict::DoesNot;
    if (n < h.crcEnd())
        return Verdict::NeedMore;
    return crcMatches(b, h, extra) ? Verdict::Verifies : Verdict::DoesNot;
}

} // namespace

bool MavLinkDecoder::messageInfo(unsigned msgid, unsigned char *crcExtra, unsigned *maxLen)
{
    // CRC_EXTRA values from the message definitions (mavparse.message_checksum), see PROTOCOLS.md §1.
    switch (msgid) {
    case kHeartbeat: *crcExtra = 50; *maxLen = 9; return true;
    case kScaledImu: *crcExtra = 170; *maxLen = 24; return true;
    case kRawImu: *crcExtra = 144; *maxLen = 29; return true;
    case kHighresImu: *crcExtra = 93; *maxLen = 63; return true;
    case kScaledImu2: *crcExtra = 76; *maxLen = 24; return true;
    case kScaledImu3: *crcExtra = 46; *maxLen = 24; return true;
    default: return false;
    }
}

void MavLinkDecoder::decode(SampleBlock &out)
{
    const unsigned char *b = m_buf.data();
    const std::size_t size = m_buf.size();
    std::size_t i = m_pos;
    // Not a frame here: resync at the byte after this magic, as a 0xFD/0xFE can sit inside a payload.
    const auto resync = [&] {
        ++m_counters.discardedBytes;
        ++i;
    };
    while (i < size) {
        if (!isMagic(b[i])) {
            // Skip to the next candidate magic in one go (memchr for each is slower than a scan of both).
            std::size_t j = i + 1;
            while (j < size && !isMagic(b[j]))
                ++j;
            m_counters.discardedBytes += j - i;
            i = j;
            continue;
        }
        const std::size_t avail = size - i;
        Header h;
        if (!readHeader(b + i, avail, &h)) {
            if (!m_atEnd)
                break; // incomplete header: wait for more
            resync();
            continue;
        }
        if (!h.parsable) {
            resync();
            continue;
        }
        unsigned char extra = 0;
        unsigned maxLen = 0;
        if (!messageInfo(h.msgid, &extra, &maxLen)) {
            // Without CRC_EXTRA the CRC cannot be checked. An autopilot sends many such messages, so the
            // claimed frame is skipped when the next frame starts right after it (a magic byte there, or
            // the end of the stream) and no frame whose CRC does verify starts inside it: a false magic
            // with a large length in garbage must not swallow the frames behind it.
            const std::size_t n = h.frameLen();
            if (avail <= n && !m_atEnd)
                break;
            if (avail < n || (avail > n && !isMagic(b[i + n]))) {
                resync();
                continue;
            }
            const Verdict hidden = hidesFrame(b + i, n, avail, [](unsigned char c) { return isMagic(c); }, verifies);
            if (hidden == Verdict::NeedMore && !m_atEnd)
                break;
            if (hidden == Verdict::Verifies) {
                resync();
                continue;
            }
            ++m_counters.unknownMessages;
            i += n;
            continue;
        }
        if (h.len > maxLen) {
            // Longer than the message can be: a corrupted length byte. Reject now rather than wait
            // for bytes that would swallow the frames behind it.
            ++m_counters.malformed;
            resync();
            continue;
        }
        // At the end of the stream a signature cut short does not stop the frame before it.
        if (avail < (m_atEnd ? h.crcEnd() : h.frameLen())) {
            if (!m_atEnd)
                break;
            resync();
            continue;
        }
        if (!crcMatches(b + i, h, extra)) {
            ++m_counters.checksumErrors;
            resync();
            continue;
        }
        ++m_counters.frames;
        handlePayload(h.msgid, h.sysid, h.compid, h.seq, b + i + h.size, h.len, out);
        i += std::min(h.frameLen(), avail); // a signed frame's signature is skipped, not verified (we hold no key)
    }
    m_pos = i;
}

void MavLinkDecoder::handlePayload(unsigned msgid, unsigned sysid, unsigned compid, unsigned seq,
                                   const unsigned char *src, unsigned len, SampleBlock &out)
{
    if ((m_opt.systemId >= 0 && unsigned(m_opt.systemId) != sysid) ||
        (m_opt.componentId >= 0 && unsigned(m_opt.componentId) != compid)) {
        ++m_counters.filtered;
        return;
    }
    // The sequence counts every message the component sends, so gaps are measured on all accepted frames.
    noteDeviceCounter(seq);
    if (msgid == kHeartbeat) {
        ++m_counters.unknownMessages;
        return;
    }
    const unsigned wanted = m_opt.messageId ? m_opt.messageId : m_locked;
    if (wanted && msgid != wanted) {
        ++m_counters.filtered;
        return;
    }
    m_locked = msgid;

    // Zero-fill: v2 truncates trailing zeros; v1 never carries extensions.
    unsigned char p[64] = {};
    std::memcpy(p, src, len);
    double acc[3], gyro[3], t = kNaN, temp = kNaN;
    switch (msgid) {
    case kHighresImu: {
        t = double(bytes::le64(p)) * 1e-6;
        for (int k = 0; k < 3; ++k) {
            acc[k] = bytes::f32FromBits(bytes::le32(p + 8 + 4 * k));
            gyro[k] = bytes::f32FromBits(bytes::le32(p + 20 + 4 * k));
        }
        // fields_updated is not trusted: ArduPilot sends 0 for fields it does update.
        temp = bytes::f32FromBits(bytes::le32(p + 56));
        break;
    }
    case kScaledImu:
    case kScaledImu2:
    case kScaledImu3: {
        t = double(bytes::le32(p)) * 1e-3;
        for (int k = 0; k < 3; ++k) {
            acc[k] = double(std::int16_t(bytes::le16(p + 4 + 2 * k))) * 1e-3 * 9.80665; // mG
            gyro[k] = double(std::int16_t(bytes::le16(p + 10 + 2 * k))) * 1e-3;         // mrad/s
        }
        const auto cdeg = std::int16_t(bytes::le16(p + 22));
        if (cdeg != 0) // 0 means "not provided"; 0 °C is sent as 1
            temp = cdeg * 0.01;
        break;
    }
    case kRawImu: {
        t = double(bytes::le64(p)) * 1e-6;
        for (int k = 0; k < 3; ++k) {
            acc[k] = double(std::int16_t(bytes::le16(p + 8 + 2 * k))) * m_opt.rawAccScale;
            gyro[k] = double(std::int16_t(bytes::le16(p + 14 + 2 * k))) * m_opt.rawGyroScale;
        }
        const auto cdeg = std::int16_t(bytes::le16(p + 27));
        if (cdeg != 0)
            temp = cdeg * 0.01;
        break;
    }
    default: return;
    }
    pushSample(out, t, acc, gyro, temp);
}

} // namespace imulab::io::protocol
