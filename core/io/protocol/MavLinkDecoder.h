#pragma once

#include "io/protocol/FrameDecoder.h"

namespace imulab::io::protocol {

/// MAVLink v1 (0xFE) and v2 (0xFD) frames carrying HIGHRES_IMU (105), SCALED_IMU/2/3 (26/116/129)
/// or RAW_IMU (27). CRC-16/MCRF4XX with CRC_EXTRA; v2 payloads zero-filled after trailing-zero
/// truncation; signed v2 frames (incompat bit 0) skipped over their 13-byte signature; HEARTBEAT
/// accepted (it advances the sequence). Any length up to the message's maximum is accepted and
/// zero-filled (node-mavlink's v1 frames carry the extension byte). A frame of another message id,
/// whose CRC cannot be checked, is skipped only when a magic byte follows it and no frame that
/// verifies starts inside it, so a false magic in garbage never hides a frame we can check.
class MavLinkDecoder : public FrameDecoder
{
public:
    struct Options
    {
        int systemId = -1;    ///< accept only this sysid; -1 = any
        int componentId = -1; ///< accept only this compid; -1 = any
        /// Decode only this message id; 0 = lock onto the first IMU message seen, so a unit that
        /// sends both HIGHRES_IMU and SCALED_IMU does not yield every sample twice.
        unsigned messageId = 0;
        double rawAccScale = 1e-3 * 9.80665; ///< RAW_IMU: m/s² per count (sensor-specific; default 1 mg)
        double rawGyroScale = 1e-3;          ///< RAW_IMU: rad/s per count (default 1 mrad/s)
    };

    MavLinkDecoder() = default;
    explicit MavLinkDecoder(const Options &o) : m_opt(o) {}
    QString protocolName() const override { return QStringLiteral("mavlink"); }
    std::uint64_t deviceCounterModulus() const override { return 256; }

    static constexpr unsigned kHeartbeat = 0, kScaledImu = 26, kRawImu = 27, kHighresImu = 105,
                              kScaledImu2 = 116, kScaledImu3 = 129;
    /// CRC_EXTRA and maximum payload length of the messages we know; false for others.
    static bool messageInfo(unsigned msgid, unsigned char *crcExtra, unsigned *maxLen);
    [[nodiscard]] unsigned lockedMessageId() const { return m_locked; }

protected:
    void decode(SampleBlock &out) override;
    void onResetStream() override { m_haveSeq = false; }

private:
    void handlePayload(unsigned msgid, unsigned sysid, unsigned compid, unsigned seq, const unsigned char *payload,
                       unsigned len, SampleBlock &out);

    Options m_opt;
    unsigned m_locked = 0;
    bool m_haveSeq = false;
};

} // namespace imulab::io::protocol
