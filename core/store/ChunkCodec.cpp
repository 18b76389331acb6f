#include "store/ChunkCodec.h"

#include "platform/Sha256.h"

#include <QtEndian>

#include <algorithm>
#include <cstring>
#include <limits>

namespace imulab::store::chunk {

namespace {

void putDoubles(char *&p, const double *v, std::size_t n)
{
    for (std::size_t i = 0; i < n; ++i) {
        quint64 bits;
        std::memcpy(&bits, &v[i], 8);
        qToLittleEndian(bits, p);
        p += 8;
    }
}

std::vector<const std::vector<double> *> valueChannels(const SampleBlock &b, ChannelMask stored)
{
    std::vector<const std::vector<double> *> c;
    for (int k = 0; k < kValueChannels; ++k)
        if (stored & valueChannelBit(k))
            c.push_back(&b.values(k));
    return c;
}

} // namespace

QByteArray encode(const SampleBlock &b, std::size_t from, std::size_t n, ChannelMask stored)
{
    QByteArray data(static_cast<qsizetype>(byteSize(n, stored)), Qt::Uninitialized);
    char *p = data.data();
    putDoubles(p, b.t.data() + from, n);
    for (const auto *c : valueChannels(b, stored))
        putDoubles(p, c->data() + from, n);
    for (std::size_t i = 0; i < n; ++i, p += 8)
        qToLittleEndian<quint64>(b.counter[from + i], p);
    return data;
}

std::vector<int> columnsOf(ChannelMask want, ChannelMask stored)
{
    std::vector<int> out;
    if (want & kTimeChannel)
        out.push_back(0);
    int column = 0;
    for (int c = 0; c < kValueChannels; ++c) {
        if (!(stored & valueChannelBit(c)))
            continue;
        ++column;
        if (want & valueChannelBit(c))
            out.push_back(column);
    }
    if (want & kCounterChannel)
        out.push_back(column + 1);
    return out;
}

QByteArray columnDigests(QByteArrayView data, std::size_t n, ChannelMask stored)
{
    if (static_cast<std::size_t>(data.size()) != byteSize(n, stored))
        return {};
    QByteArray out;
    out.reserve(32 * columnCount(stored));
    for (int k = 0; k < columnCount(stored); ++k)
        out += platform::sha256(data.constData() + 8 * n * std::size_t(k), 8 * n);
    return out;
}

namespace {

/// Appends k little-endian 8-byte values to `v`: one memcpy on a little-endian host.
template<typename T>
void appendRaw(std::vector<T> &v, const char *src, std::size_t k)
{
    const std::size_t at = v.size();
    v.resize(at + k);
    if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
        std::memcpy(v.data() + at, src, 8 * k);
    } else {
        for (std::size_t i = 0; i < k; ++i, src += 8) {
            const quint64 bits = qFromLittleEndian<quint64>(src);
            std::memcpy(&v[at + i], &bits, 8);
        }
    }
}

double timeAt(const char *data, std::size_t i)
{
    const quint64 bits = qFromLittleEndian<quint64>(data + 8 * i);
    double t;
    std::memcpy(&t, &bits, 8);
    return t;
}

} // namespace

bool appendRange(QByteArrayView data, std::size_t n, ChannelMask stored, ChannelMask want, std::size_t from,
                 std::size_t to, SampleBlock &out)
{
    if (static_cast<std::size_t>(data.size()) != byteSize(n, stored))
        return false;
    to = std::min(to, n);
    if (from >= to)
        return true;
    const std::size_t k = to - from;
    const char *base = data.constData();
    // The layout: t, then each value channel present, then the counters; n values each.
    if (want & kTimeChannel)
        appendRaw(out.t, base + 8 * from, k);
    int channels = 0; // stored channels so far: the position of the next one in the layout
    for (int c = 0; c < kValueChannels; ++c) {
        if (!(stored & valueChannelBit(c)))
            continue;
        ++channels;
        if (want & valueChannelBit(c))
            appendRaw(out.values(c), base + 8 * (n * std::size_t(channels) + from), k);
    }
    if (want & kCounterChannel)
        appendRaw(out.counter, base + 8 * (n * std::size_t(1 + channels) + from), k);
    return true;
}

std::pair<std::size_t, std::size_t> timeRange(QByteArrayView data, std::size_t n, double t0, double t1)
{
    const char *base = data.constData();
    if (static_cast<std::size_t>(data.size()) < 8 * n)
        return {0, 0};
    std::size_t lo = 0, hi = n; // first index with t ≥ t0
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (timeAt(base, mid) < t0)
            lo = mid + 1;
        else
            hi = mid;
    }
    std::size_t end = lo, top = n; // first index with t > t1
    while (end < top) {
        const std::size_t mid = (end + top) / 2;
        if (timeAt(base, mid) <= t1)
            end = mid + 1;
        else
            top = mid;
    }
    return {lo, end};
}

void MinMax::reset(int channels)
{
    min.assign(static_cast<std::size_t>(channels), std::numeric_limits<double>::infinity());
    max.assign(static_cast<std::size_t>(channels), -std::numeric_limits<double>::infinity());
}

void MinMax::merge(const MinMax &o)
{
    if (empty()) {
        *this = o;
        return;
    }
    for (std::size_t c = 0; c < min.size() && c < o.min.size(); ++c) {
        min[c] = std::min(min[c], o.min[c]);
        max[c] = std::max(max[c], o.max[c]);
    }
}

MinMax minMax(const SampleBlock &b, std::size_t from, std::size_t n, ChannelMask stored)
{
    const auto channels = valueChannels(b, stored);
    MinMax m;
    m.reset(static_cast<int>(channels.size()));
    for (std::size_t c = 0; c < channels.size(); ++c) {
        const auto first = channels[c]->begin() + static_cast<std::ptrdiff_t>(from);
        const auto [lo, hi] = std::minmax_element(first, first + static_cast<std::ptrdiff_t>(n));
        m.min[c] = *lo;
        m.max[c] = *hi;
    }
    return m;
}

QByteArray encodeMinMax(const MinMax &m)
{
    QByteArray data(static_cast<qsizetype>(m.min.size() * 16), Qt::Uninitialized);
    char *p = data.data();
    for (std::size_t c = 0; c < m.min.size(); ++c) {
        putDoubles(p, &m.min[c], 1);
        putDoubles(p, &m.max[c], 1);
    }
    return data;
}

bool decodeMinMax(const QByteArray &data, int channels, MinMax &out)
{
    if (data.size() != channels * 16)
        return false;
    out.min.clear();
    out.max.clear();
    const char *p = data.constData();
    for (int c = 0; c < channels; ++c) {
        appendRaw(out.min, p, 1);
        appendRaw(out.max, p + 8, 1);
        p += 16;
    }
    return true;
}

} // namespace imulab::store::chunk
