#pragma once

#include "io/protocol/FrameDecoder.h"

namespace imulab::io::protocol {

/// Xsens Xbus frames (FA | BID | MID | LEN [| LENH LENL] | payload | CS), decoding MTData2 (MID 0x36):
/// Acceleration (0x4020), RateOfTurn (0x8020), Temperature (0x0810), PacketCounter (0x1020),
/// SampleTimeFine (0x1060, 10 kHz ticks), StatusWord (0xE020, clipping flags), in Float32, Fp12.20,
/// Fp16.32 or Float64. Other MIDs (acks, DeviceID, ...) are valid frames counted as unknownMessages.
/// Samples come only from MTData2 frames whose items fill them exactly; a frame that only its 8-bit
/// sum vouches for (another MID, or items that do not fit) is skipped only when no such MTData2 frame
/// starts inside it, so a false header that passes the sum by chance never hides a frame.
class XsensDecoder : public FrameDecoder
{
public:
    QString protocolName() const override { return QStringLiteral("xsens"); }
    std::uint64_t deviceCounterModulus() const override { return 65536; }

    static constexpr unsigned kMtData2 = 0x36;
    static constexpr std::size_t kMaxPayload = 2048; // longer "frames" are garbage
    /// StatusWord clipping bits: acc x/y/z 8..10, gyro x/y/z 11..13, mag 14..16, and the summary bit 19.
    static constexpr std::uint32_t kClipMask = 0x0001FF00u | (1u << 19);

protected:
    void decode(SampleBlock &out) override;
    void onResetStream() override { m_haveTicks = false; }

private:
    /// `p` holds items that fill its `n` bytes exactly.
    void handleMtData2(const unsigned char *p, std::size_t n, SampleBlock &out);

    std::uint32_t m_lastTicks = 0;
    std::uint64_t m_tickWraps = 0;
    bool m_haveTicks = false;
};

/// Decodes one Xsens numeric item value (`precision` = the low two bits of the data id) at `p`;
/// returns the number of bytes used (4, 6 or 8).
std::size_t xsensNumber(const unsigned char *p, unsigned precision, double *out);

} // namespace imulab::io::protocol
