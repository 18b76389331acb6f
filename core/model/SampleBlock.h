#pragma once

#include <QMetaType>

#include <array>
#include <cstdint>
#include <vector>

namespace imulab {

/// Channels of a recording or a read, as bits: the six motion channels in the order acc x, y, z,
/// gyro x, y, z (value channel index 0…5), temperature (6); for reads also time and counter.
using ChannelMask = unsigned;
inline constexpr int kValueChannels = 7;
inline constexpr ChannelMask kAccChannels = 0x07, kGyroChannels = 0x38, kMotionChannels = 0x3f;
inline constexpr ChannelMask kTemperatureChannel = 0x40, kTimeChannel = 0x80, kCounterChannel = 0x100;
inline constexpr ChannelMask valueChannelBit(int channel) { return 1u << channel; }
/// "acc_x" … "gyro_z", "temp": the column names of every file the project writes.
const char *valueChannelName(int channel);
/// The value channel of a column name, or −1.
int valueChannelIndex(const char *name);

/// A batch of IMU samples in structure-of-arrays form, SI units throughout:
/// t in s, acceleration (specific force) in m/s², angular rate in rad/s, temperature in °C.
/// Sources emit blocks of 20–50 ms; consumers (recorder, live view, analyses) never see single samples.
struct SampleBlock
{
    std::vector<double> t;
    std::array<std::vector<double>, 3> acc;
    std::array<std::vector<double>, 3> gyro;
    std::vector<double> temp;        ///< empty when the source has no temperature channel
    std::vector<std::uint64_t> counter; ///< device sample counter; gaps mean missing samples

    [[nodiscard]] std::size_t size() const { return t.size(); }
    [[nodiscard]] bool empty() const { return t.empty(); }
    [[nodiscard]] bool hasTemperature() const { return !temp.empty(); }

    /// Value channel 0…6: acc x, y, z, gyro x, y, z, temperature.
    std::vector<double> &values(int channel) { return channel < 3 ? acc[std::size_t(channel)] : channel < 6 ? gyro[std::size_t(channel - 3)] : temp; }
    [[nodiscard]] const std::vector<double> &values(int channel) const
    {
        return channel < 3 ? acc[std::size_t(channel)] : channel < 6 ? gyro[std::size_t(channel - 3)] : temp;
    }

    void reserve(std::size_t n, bool withTemperature);
    void clear();
    /// Appends every sample of `other`; both blocks must agree on the temperature channel.
    void append(const SampleBlock &other);
};

} // namespace imulab

Q_DECLARE_METATYPE(imulab::SampleBlock)
