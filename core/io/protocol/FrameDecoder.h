#pragma once

#include "model/AcquisitionCounters.h"
#include "model/SampleBlock.h"

#include <QString>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace imulab::io::protocol {

/// Bytes in, SI samples out. Pure: no event loop, no clock, no I/O. A decoder keeps the bytes of an
/// incomplete frame between feed() calls, so frames may be split at any byte boundary.
///
/// Output conventions (shared by all protocols so sources can treat them alike):
///  - t is the DEVICE time in seconds when the frame carries one, NaN otherwise (the source maps it
///    to host time);
///  - counter grows by exactly one per sample, plus the number of samples the device counter says
///    were lost, so a jump in it is a gap;
///  - temp is always filled, NaN when the frame has no temperature;
///  - a triad the frame does not carry is NaN.
class FrameDecoder
{
public:
    virtual ~FrameDecoder() = default;

    /// Decodes `n` bytes, appending complete samples to `out`.
    void feed(const char *data, std::size_t n, SampleBlock &out);
    void feed(const std::vector<char> &data, SampleBlock &out) { feed(data.data(), data.size(), out); }
    /// The end of the stream (end of a file, a hang-up, a stop): decodes what is buffered as if no byte
    /// followed, so a header whose claimed frame never completes cannot hold back the frames after it;
    /// what is left is counted as skipped. The sequence history is kept; feed() may follow.
    void finish(SampleBlock &out);

    [[nodiscard]] virtual QString protocolName() const = 0;
    [[nodiscard]] const AcquisitionCounters &counters() const { return m_counters; }
    void resetCounters() { m_counters = {}; }

    /// Forgets the partial frame and the sequence history, as after a reconnection: the next counter
    /// value does not count as a gap (the source measures the gap itself). The sample counter continues.
    void resetStream();

    /// The raw device counter of the last sample and its modulus (0 = the protocol has none).
    [[nodiscard]] std::uint64_t lastDeviceCounter() const { return m_lastRawCounter; }
    [[nodiscard]] virtual std::uint64_t deviceCounterModulus() const { return 0; }
    /// The value channels this decoder's frames can carry, so a recording stores those and no others
    /// (every block still has all seven arrays, NaN where a frame has no value).
    [[nodiscard]] virtual ChannelMask valueChannels() const { return kMotionChannels | kTemperatureChannel; }
    /// Adds to every later sample counter (the source's correction after a measured gap).
    void advanceSampleCounter(std::uint64_t by) { m_nextCounter += by; }
    [[nodiscard]] std::uint64_t nextSampleCounter() const { return m_nextCounter; }

protected:
    /// Consumes what it can from m_buf starting at m_pos; must leave an incomplete frame in place,
    /// unless m_atEnd: then an incomplete candidate is not a frame (resynchronise after its first byte).
    virtual void decode(SampleBlock &out) = 0;
    virtual void onResetStream() {}

    /// Appends one sample; `rawCounter`/`hasCounter` feed the gap counting against `modulus`.
    void pushSample(SampleBlock &out, double t, const double acc[3], const double gyro[3], double temp);
    /// Registers a device counter value (from any frame, IMU or not) for gap counting.
    void noteDeviceCounter(std::uint64_t raw);

    std::vector<unsigned char> m_buf; ///< unconsumed input
    std::size_t m_pos = 0;            ///< first unconsumed byte of m_buf
    bool m_atEnd = false;             ///< within finish(): no more bytes will come
    AcquisitionCounters m_counters;

private:
    std::uint64_t m_nextCounter = 0;
    std::uint64_t m_lastRawCounter = 0;
    bool m_haveRaw = false;
};

/// Byte helpers for the decoders and encoders (explicit endianness, no aliasing tricks).
namespace bytes {
inline std::uint16_t le16(const unsigned char *p) { return std::uint16_t(p[0] | (p[1] << 8)); }
inline std::uint32_t le32(const unsigned char *p)
{
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}
inline std::uint64_t le64(const unsigned char *p) { return le32(p) | (std::uint64_t(le32(p + 4)) << 32); }
inline std::uint16_t be16(const unsigned char *p) { return std::uint16_t((p[0] << 8) | p[1]); }
inline std::uint32_t be32(const unsigned char *p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}
inline std::uint64_t be64(const unsigned char *p) { return (std::uint64_t(be32(p)) << 32) | be32(p + 4); }
float f32FromBits(std::uint32_t bits);
double f64FromBits(std::uint64_t bits);
std::uint32_t bitsOf(float f);
std::uint64_t bitsOf(double d);
} // namespace bytes

/// The protocols imulab speaks, by the names used on the command line.
enum class Protocol { MavLink, VectorNav, Xsens, Text };
QStringList protocolNames();
/// "mavlink", "vectornav", "xsens", "text" (also "csv"); nullopt-like false when unknown.
bool parseProtocol(const QString &name, Protocol *out);
/// A decoder with default options for `p`.
std::unique_ptr<FrameDecoder> makeDecoder(Protocol p);

} // namespace imulab::io::protocol
