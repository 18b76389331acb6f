#pragma once

#include "model/SampleBlock.h"

#include <QSqlDatabase>
#include <QString>

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// Min/max per bucket of equal width over [t0, t1], for plotting. Channels: acc x,y,z, gyro x,y,z,
/// temp (when recorded). Empty buckets, and every bucket of a channel the recording lacks, hold NaN;
/// empty buckets a zero count.
struct Overview
{
    double t0 = 0, t1 = 0;
    int buckets = 0;
    int channels = 0;
    ChannelMask present = kMotionChannels; ///< the value channels the recording has
    std::vector<double> min, max; ///< [channel * buckets + bucket]
    std::vector<qint64> count;    ///< samples per bucket
    /// Source of the figures: -1 the samples themselves (exact), else the pyramid level used; then a
    /// bucket takes whole summary spans by their midpoint, so its edges are exact to 1/8 of its width.
    int level = -1;
    [[nodiscard]] double minAt(int channel, int bucket) const { return min[static_cast<std::size_t>(channel * buckets + bucket)]; }
    [[nodiscard]] double maxAt(int channel, int bucket) const { return max[static_cast<std::size_t>(channel * buckets + bucket)]; }
};

/// Where a read took its samples from, one per chunk: the first and last time taken from it and how
/// many. An analysis checks the time base on these without reading the time channel.
struct ReadSpan
{
    double t0 = 0, t1 = 0;
    qint64 n = 0;
};

/// Reads a recording's samples on the calling thread's connection; safe while a RecordingWriter
/// appends to the same recording (WAL readers see the last committed chunk).
class RecordingReader
{
public:
    explicit RecordingReader(const Connection &connection);
    explicit RecordingReader(QSqlDatabase db) : m_db(std::move(db)) {}
    /// Every channel = time, counter and every value channel the recording has.
    static constexpr ChannelMask kEverything = ~0u;
    /// Samples with t in [t0, t1] of the channels `want` names (value channels, kTimeChannel,
    /// kCounterChannel; the others stay empty), each one contiguous array allocated once, from the
    /// recording's sample count, with room for one more value (the phase an Allan analysis makes of
    /// it), and copied straight from the chunks. `spans`, when given, receives a ReadSpan per chunk.
    std::optional<SampleBlock> read(qint64 recordingId, double t0, double t1, QString *error,
                                    ChannelMask want = kEverything, std::vector<ReadSpan> *spans = nullptr) const;
    std::optional<SampleBlock> readAll(qint64 recordingId, QString *error, ChannelMask want = kEverything,
                                       std::vector<ReadSpan> *spans = nullptr) const
    {
        return read(recordingId, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), error,
                    want, spans);
    }
    /// Hands the recording to `sink` one chunk at a time, in order, so an export of a 12-hour 2 kHz
    /// recording never holds it whole. Stops early when `sink` returns false (its own error).
    bool forEachChunk(qint64 recordingId, const std::function<bool(const SampleBlock &)> &sink, QString *error) const;
    /// `buckets` min/max buckets over [t0, t1]; from the write-time pyramid when buckets span at
    /// least 8 chunks, else from the samples.
    std::optional<Overview> overview(qint64 recordingId, double t0, double t1, int buckets, QString *error) const;
    /// Recomputes every chunk's digest and the content hash; false with what differs.
    bool verify(qint64 recordingId, QString *error) const;

private:
    QSqlDatabase m_db;
};

/// A connection for reading the lab database at `databasePath`: never created or migrated; read-only
/// when this user cannot write the file.
std::unique_ptr<Connection> openForReading(const QString &databasePath, QString *error);

/// A whole recording from the lab database at `databasePath`, read on a connection of its own: what
/// a command given `--db FILE --recording ID` instead of a CSV file needs. The recording must not be
/// `recording` (still being written), so an analysis never sees half of one.
/// A file the user cannot write is opened read-only, so a read-only lab database works too. [t0, t1]
/// as read() takes it.
std::optional<SampleBlock> readRecording(const QString &databasePath, qint64 recordingId, QString *error,
                                         double *sampleRate = nullptr, ChannelMask want = RecordingReader::kEverything,
                                         std::vector<ReadSpan> *spans = nullptr,
                                         double t0 = -std::numeric_limits<double>::infinity(),
                                         double t1 = std::numeric_limits<double>::infinity());
/// The same on a connection already open.
std::optional<SampleBlock> readRecording(const Connection &connection, qint64 recordingId, QString *error,
                                         double *sampleRate = nullptr, ChannelMask want = RecordingReader::kEverything,
                                         std::vector<ReadSpan> *spans = nullptr,
                                         double t0 = -std::numeric_limits<double>::infinity(),
                                         double t1 = std::numeric_limits<double>::infinity());

} // namespace imulab::store
