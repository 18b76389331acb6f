#pragma once

#include "model/SampleBlock.h"

#include <QByteArray>
#include <QByteArrayView>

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

/// Columns of the layout: t, the stored value channels, the counters.
inline int columnCount(ChannelMask stored) { return 2 + valueChannelCount(stored); }
/// The layout's columns (ascending, 0 = t) that hold the channels `want` names.
std::vector<int> columnsOf(ChannelMask want, ChannelMask stored);
/// The SHA-256 of each column's n·8 bytes, 32 bytes each in the layout's order (schema version 3):
/// a read of a few channels checks the columns it takes, not the whole chunk. Empty when `data`
/// does not hold n samples.
QByteArray columnDigests(QByteArrayView data, std::size_t n, ChannelMask stored);

/// Samples [from, from + n) of the `stored` channels of `block`.
QByteArray encode(const SampleBlock &block, std::size_t from, std::size_t n, ChannelMask stored);
/// Samples [from, to) of a chunk of n samples appended to the arrays of `out` that `want` names
/// (value channels, kTimeChannel, kCounterChannel), each copied straight from the blob; `out`'s
/// arrays are expected to have the capacity already. False when the blob's size does not match n
/// samples (a damaged row).
bool appendRange(QByteArrayView data, std::size_t n, ChannelMask stored, ChannelMask want, std::size_t from,
                 std::size_t to, SampleBlock &out);
/// The range [from, to) of a chunk's samples with t in [t0, t1] (t is non-decreasing).
std::pair<std::size_t, std::size_t> timeRange(QByteArrayView data, std::size_t n, double t0, double t1);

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
