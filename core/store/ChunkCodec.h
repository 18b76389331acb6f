#pragma once

#include "model/SampleBlock.h"

#include <QByteArray>

#include <vector>

/// The byte layout of a chunk of samples, fixed by schema version 1: n little-endian doubles for
/// t and for each value channel the recording has (its recording_channels rows, in the order acc_x,
/// acc_y, acc_z, gyro_x, gyro_y, gyro_z, temp), then n little-endian uint64 device counters.
/// Channel-major, so a reader copies whole arrays. `stored` below is the recording's value channels.
namespace imulab::store::chunk {

/// Value channels stored, and summarised in the overview.
inline int valueChannelCount(ChannelMask stored)
{
    int n = 0;
    for (int c = 0; c < kValueChannels; ++c)
        n += (stored & valueChannelBit(c)) ? 1 : 0;
    return n;
}
inline std::size_t byteSize(std::size_t n, ChannelMask stored)
{
    return n * 8 * (1 + static_cast<std::size_t>(valueChannelCount(stored)) + 1);
}

/// Samples [from, from + n) of the `stored` channels of `block`.
QByteArray encode(const SampleBlock &block, std::size_t from, std::size_t n, ChannelMask stored);
/// Samples [from, to) of a chunk of n samples appended to the arrays of `out` that `want` names
/// (value channels, kTimeChannel, kCounterChannel), each copied straight from the blob; `out`'s
/// arrays are expected to have the capacity already. False when the blob's size does not match n
/// samples (a damaged row).
bool appendRange(const QByteArray &data, std::size_t n, ChannelMask stored, ChannelMask want, std::size_t from,
                 std::size_t to, SampleBlock &out);
/// The range [from, to) of a chunk's samples with t in [t0, t1] (t is non-decreasing).
std::pair<std::size_t, std::size_t> timeRange(const QByteArray &data, std::size_t n, double t0, double t1);

/// Minimum and maximum of each value channel over a span of samples.
struct MinMax
{
    std::vector<double> min, max;
    void reset(int channels);
    void merge(const MinMax &other);
    [[nodiscard]] bool empty() const { return min.empty(); }
};
/// Per stored channel, in the layout's order.
MinMax minMax(const SampleBlock &block, std::size_t from, std::size_t n, ChannelMask stored);
QByteArray encodeMinMax(const MinMax &m);
bool decodeMinMax(const QByteArray &data, int channels, MinMax &out);

} // namespace imulab::store::chunk
