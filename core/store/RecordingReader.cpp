#include "store/RecordingReader.h"

#include "store/Keywords.h"
#include "store/ChunkCodec.h"
#include "store/Database.h"
#include "store/DigestCheck.h"
#include "store/Engine.h"
#include "store/RecordingRepository.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFileInfo>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <algorithm>
#include <cstdint>
#include <cmath>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::RecordingReader", s); }

constexpr int kPyramidFactor = 16;
constexpr int kPyramidLevels = 3;
/// A read of at least this many chunks has their digests checked beside it, on a second thread.
constexpr qint64 kParallelDigestChunks = 64;

struct Info
{
    ChannelMask stored = kMotionChannels; ///< the value channels in the chunks
    bool withTemp = false;
    qint64 chunks = 0;
    qint64 samples = 0;
    double tFirst = 0, tLast = 0;
};

std::optional<Info> info(const QSqlDatabase &db, qint64 id, QString *error)
{
    // Counts from the chunks themselves would cost a scan; the writer keeps these current per commit.
    Statement q(db, QStringLiteral("SELECT has_temperature, chunk_count, t_first, t_last, sample_count FROM recordings WHERE id = ?"));
    if (!q.exec({id})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next()) {
        fail(error, tr("no recording with id %1").arg(id));
        return std::nullopt;
    }
    Info i{0, q.value(0).toBool(), q.value(1).toLongLong(), q.value(4).toLongLong(), q.value(2).toDouble(), q.value(3).toDouble()};
    Statement ch(db, QStringLiteral("SELECT name FROM recording_channels WHERE recording_id = ? ORDER BY position"));
    if (!ch.exec({id})) {
        fail(error, ch.error());
        return std::nullopt;
    }
    while (ch.next()) {
        const int k = valueChannelIndex(ch.value(0).toString().toLatin1().constData());
        if (k >= 0)
            i.stored |= valueChannelBit(k);
    }
    if (i.stored == 0) // a recording listed without channels: the layout of schema version 1's first files
        i.stored = kMotionChannels | (i.withTemp ? kTemperatureChannel : 0u);
    return i;
}

class Buckets
{
public:
    Buckets(Overview &o) : m_o(o), m_width((o.t1 - o.t0) / o.buckets) {}
    [[nodiscard]] int at(double t) const
    {
        const double b = std::floor((t - m_o.t0) / m_width);
        return static_cast<int>(std::clamp(b, 0.0, static_cast<double>(m_o.buckets - 1)));
    }
    void add(int b, int channel, double lo, double hi)
    {
        auto &mn = m_o.min[static_cast<std::size_t>(channel * m_o.buckets + b)];
        auto &mx = m_o.max[static_cast<std::size_t>(channel * m_o.buckets + b)];
        mn = std::isnan(mn) ? lo : std::min(mn, lo);
        mx = std::isnan(mx) ? hi : std::max(mx, hi);
    }

private:
    Overview &m_o;
    double m_width;
};

} // namespace

RecordingReader::RecordingReader(const Connection &connection) : RecordingReader(connection.db()) {}

namespace {

/// What every read checks of the chunks it gets: each one's SHA-256 against the digest stored with
/// it, consecutive sequence numbers, and in the end the count the recording row holds. Errors name
/// the recording and the span of time that is damaged or missing; of several, the earliest.
class ChunkCheck
{
public:
    /// `reading`: the check guards a read, and a failure says that nothing was read. `parallel`:
    /// digests are checked on a helper thread (DigestCheck), for a read whose result the caller
    /// sees only once end() has passed.
    ChunkCheck(qint64 recordingId, QString *error, bool reading = true, bool parallel = false)
        : m_id(recordingId), m_error(error), m_outcome(reading ? tr("; nothing was read") : QString()), m_digests(parallel)
    {
    }

    /// The chunk that comes next in the query starts where the previous one ended.
    bool follows(qint64 seq, double t0)
    {
        if (m_last == -2 || seq == m_last + 1)
            return true;
        return digestsMatch() && missing(m_lastT1, t0, m_last + 1, seq - 1);
    }
    /// A chunk that follows(), all of it taken: its samples are what was written (checked now, or
    /// by end()).
    bool take(qint64 seq, double t0, double t1, const QByteArray &data, const QByteArray &digest)
    {
        m_digests.add(seq, t0, t1, data, digest, data);
        return taken(seq, t1);
    }
    /// Chunk `seq` has had its checks added to digests(); false when one has failed so far.
    bool taken(qint64 seq, double t1)
    {
        m_last = seq;
        m_lastT1 = t1;
        return !m_digests.failed() || digestsMatch();
    }
    DigestCheck &digests() { return m_digests; }
    /// After the last row: every digest matched, the scan ended cleanly (`dbError` empty) and, for a
    /// read that goes on to the end, no chunk is missing there (`chunks` is the count the writer
    /// committed).
    bool end(const QString &dbError, bool toTheEnd, qint64 chunks, double tLast)
    {
        if (!digestsMatch())
            return false;
        if (!dbError.isEmpty())
            return fail(m_error, tr("recording %1 is damaged after %2 s: the database cannot be read there (%3)%4")
                                     .arg(m_id).arg(m_last >= 0 ? m_lastT1 : 0.0, 0, 'f', 3).arg(dbError, m_outcome));
        if (toTheEnd && m_last != -2 && m_last + 1 < chunks)
            return missing(m_last >= 0 ? m_lastT1 : std::nan(""), tLast, m_last + 1, chunks - 1);
        return true;
    }
    bool end(const QSqlQuery &q, bool toTheEnd, qint64 chunks, double tLast)
    {
        return end(q.lastError().isValid() ? sqlMessage(q.lastError()) : QString(), toTheEnd, chunks, tLast);
    }
    void expectFirst(qint64 seq) { m_last = seq - 1; }

private:
    /// Waits for the digests of every chunk taken; false, naming the first, when one differs.
    bool digestsMatch()
    {
        const auto bad = m_digests.finish();
        if (!bad)
            return true;
        return fail(m_error, tr("recording %1 is damaged: the samples from %2 s to %3 s (chunk %4) do not match their "
                                "SHA-256 digest%5")
                                 .arg(m_id).arg(bad->t0, 0, 'f', 3).arg(bad->t1, 0, 'f', 3).arg(bad->seq).arg(m_outcome));
    }
    bool missing(double from, double to, qint64 a, qint64 b)
    {
        const QString span = std::isnan(from) ? tr("up to %1 s").arg(to, 0, 'f', 3)
                                              : tr("from %1 s to %2 s").arg(from, 0, 'f', 3).arg(to, 0, 'f', 3);
        return fail(m_error, tr("recording %1 is damaged: the samples %2 (chunks %3 to %4) are missing%5")
                                 .arg(m_id).arg(span).arg(a).arg(b).arg(m_outcome));
    }

    qint64 m_id;
    QString *m_error;
    QString m_outcome;
    qint64 m_last = -2; ///< the last chunk taken; -2: none yet and any may come first
    double m_lastT1 = std::nan("");
    DigestCheck m_digests;
};

/// The channels of `want` that a recording storing `stored` has.
ChannelMask present(ChannelMask want, ChannelMask stored)
{
    return want & (stored | kTimeChannel | kCounterChannel);
}

/// Asks for huge pages under a large array: filling 35 MB of 4 KiB pages is 9,000 page faults,
/// a fifth of the time a 12 h read takes otherwise (bench_stored_allan).
template<typename T>
void preferHugePages(std::vector<T> &v)
{
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t huge = std::uintptr_t(1) << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t lo = (begin + huge - 1) & ~(huge - 1), hi = (begin + v.capacity() * sizeof(T)) & ~(huge - 1);
    if (hi > lo)
        madvise(reinterpret_cast<void *>(lo), hi - lo, MADV_HUGEPAGE); // advice: nothing to do if refused
#else
    Q_UNUSED(v);
#endif
}

void reserveChannels(SampleBlock &b, ChannelMask want, std::size_t n)
{
    auto reserve = [n](auto &v) {
        v.reserve(n);
        preferHugePages(v);
    };
    if (want & kTimeChannel)
        reserve(b.t);
    if (want & kCounterChannel)
        reserve(b.counter);
    for (int c = 0; c < kValueChannels; ++c)
        if (want & valueChannelBit(c))
            reserve(b.values(c));
}

} // namespace

namespace {

/// One of the read's arrays, by its column in the chunk layout, as bytes: where a chunk's column
/// lands when it is copied whole, so the digest helper hashes it there.
struct Destination
{
    int column = 0;
    std::vector<double> *values = nullptr;
    std::vector<std::uint64_t> *counters = nullptr;
    [[nodiscard]] std::size_t size() const { return values ? values->size() : counters->size(); }
    [[nodiscard]] std::size_t capacity() const { return values ? values->capacity() : counters->capacity(); }
    [[nodiscard]] QByteArrayView bytes(std::size_t from, std::size_t n) const
    {
        const char *base = values ? reinterpret_cast<const char *>(values->data()) : reinterpret_cast<const char *>(counters->data());
        return {base + 8 * from, qsizetype(8 * n)};
    }
};

std::vector<Destination> destinations(SampleBlock &out, ChannelMask want, ChannelMask stored)
{
    std::vector<int> channels; // column k (1 …) holds channels[k - 1]
    for (int c = 0; c < kValueChannels; ++c)
        if (stored & valueChannelBit(c))
            channels.push_back(c);
    std::vector<Destination> d;
    for (int column : chunk::columnsOf(want, stored)) {
        if (column == 0)
            d.push_back({column, &out.t, nullptr});
        else if (column > int(channels.size()))
            d.push_back({column, nullptr, &out.counter});
        else
            d.push_back({column, &out.values(channels[std::size_t(column - 1)]), nullptr});
    }
    return d;
}

} // namespace

std::optional<SampleBlock> RecordingReader::read(qint64 recordingId, double t0, double t1, QString *error, ChannelMask want,
                                                 std::vector<ReadSpan> *spans) const
{
    const auto rec = info(m_db, recordingId, error);
    if (!rec)
        return std::nullopt;
    want = present(want, rec->stored);
    SampleBlock out;
    // Sized once from the writer's sample count (current per commit), pro rata for a span, with a
    // chunk's worth of slack for its ends; +1 for an in-place phase.
    double expected = double(std::max<qint64>(0, rec->samples));
    const double span = rec->tLast - rec->tFirst;
    if (span > 0 && (t0 > rec->tFirst || t1 < rec->tLast) && rec->chunks > 0) {
        const double covered = std::max(0.0, std::min(t1, rec->tLast) - std::max(t0, rec->tFirst));
        expected = std::min(expected, std::ceil(expected * covered / span) + 2.0 * expected / double(rec->chunks));
    }
    reserveChannels(out, want, std::size_t(expected) + 1);

    // Chunks are ordered in time: the index on t1 names the first that reaches t0, and from there the
    // scan goes in sequence order until the first chunk that starts after t1. Only a chunk cut by
    // the range has its times looked at.
    const bool fromStart = !(t0 > rec->tFirst);
    qint64 first = 0;
    if (!fromStart) {
        Statement q(m_db, QStringLiteral("SELECT seq FROM chunks WHERE recording_id = ? AND t1 >= ? ORDER BY t1, seq LIMIT 1"));
        if (!q.exec({recordingId, t0})) {
            fail(error, q.error());
            return std::nullopt;
        }
        if (!q.next())
            return out; // the recording ends before t0
        first = q.value(0).toLongLong();
    }
    const auto schema = engineOf(m_db).schemaState(m_db, error);
    if (!schema)
        return std::nullopt;

    // The caller sees `out` only once every digest has passed: the helper may check them.
    ChunkCheck check(recordingId, error, true, rec->chunks >= kParallelDigestChunks);
    if (fromStart)
        check.expectFirst(0); // a missing first chunk is damage too
    // What is checked of a chunk: the columns taken (of one the range cuts, its times too), by
    // their own digests where the chunk has them, else the whole chunk by its digest.
    const int columns = chunk::columnCount(rec->stored);
    const std::vector<int> cutColumns = chunk::columnsOf(want | kTimeChannel, rec->stored);
    const std::vector<Destination> whole = destinations(out, want, rec->stored);
    bool good = true, stoppedEarly = false;
    QString dbError;
    const bool scanned = engineOf(m_db).scanChunks(
        m_db, recordingId, first, schema->version >= 3,
        [&](const ChunkRow &row) {
            if (!check.follows(row.seq, row.t0))
                return good = false;
            if (row.t0 > t1) {
                stoppedEarly = true;
                return false;
            }
            const auto n = static_cast<std::size_t>(row.n);
            const bool all = row.t0 >= t0 && row.t1 <= t1;
            auto [from, to] = all ? std::pair<std::size_t, std::size_t>{0, n} : chunk::timeRange(row.data, n, t0, t1);
            if (spans && to > from) {
                if (all) {
                    spans->push_back({row.t0, row.t1, row.n});
                } else { // the two chunks a range cuts: their times at the cut
                    SampleBlock times;
                    chunk::appendRange(row.data, n, rec->stored, kTimeChannel, from, to, times);
                    if (!times.t.empty())
                        spans->push_back({times.t.front(), times.t.back(), qint64(times.t.size())});
                }
            }
            const auto column = qsizetype(8 * n);
            const bool perColumn = row.columnDigests.size() == 32 * columns && row.data.size() == column * columns;
            // A whole chunk's columns are checked where they land (the bytes are the same on a
            // little-endian host); an array about to grow past its room would move them, so the
            // checks queued so far finish first.
            const bool inPlace = perColumn && all && Q_BYTE_ORDER == Q_LITTLE_ENDIAN;
            std::vector<std::size_t> at;
            if (inPlace) {
                for (const auto &d : whole) {
                    if (d.size() + n > d.capacity())
                        check.digests().finish();
                    at.push_back(d.size());
                }
            }
            if (!chunk::appendRange(row.data, n, rec->stored, want, from, to, out)) {
                fail(error, tr("recording %1: chunk %2 is damaged (its size does not match its sample count)")
                                .arg(recordingId)
                                .arg(row.seq));
                return good = false;
            }
            if (inPlace) {
                for (std::size_t k = 0; k < whole.size(); ++k)
                    check.digests().add(row.seq, row.t0, row.t1, whole[k].bytes(at[k], n),
                                        row.columnDigests.sliced(32 * whole[k].column, 32));
            } else if (perColumn) {
                for (int k : cutColumns)
                    check.digests().checkNow(row.seq, row.t0, row.t1, row.data.sliced(column * k, column),
                                             row.columnDigests.sliced(32 * k, 32));
            } else { // a chunk from before schema version 3: all of it, from a copy the helper may keep
                const QByteArray copy = row.data.toByteArray();
                check.digests().add(row.seq, row.t0, row.t1, copy, row.digest, copy);
            }
            return good = check.taken(row.seq, row.t1);
        },
        &dbError);
    if (!good || !check.end(scanned ? QString() : dbError, !stoppedEarly, rec->chunks, rec->tLast))
        return std::nullopt;
    return out;
}

bool RecordingReader::forEachChunk(qint64 recordingId, const std::function<bool(const SampleBlock &)> &sink,
                                   QString *error) const
{
    const auto rec = info(m_db, recordingId, error);
    if (!rec)
        return false;
    Statement q(m_db, QStringLiteral("SELECT seq, n, data, sha256, t0, t1 FROM chunks WHERE recording_id = ? ORDER BY seq"));
    if (!q.exec({recordingId}))
        return fail(error, q.error());
    SampleBlock block;
    const ChannelMask want = present(kEverything, rec->stored);
    ChunkCheck check(recordingId, error);
    check.expectFirst(0);
    while (q.next()) {
        block.clear();
        const auto n = static_cast<std::size_t>(q.value(1).toLongLong());
        const QByteArray data = q.value(2).toByteArray();
        const qint64 seq = q.value(0).toLongLong();
        if (!check.follows(seq, q.value(4).toDouble()) ||
            !check.take(seq, q.value(4).toDouble(), q.value(5).toDouble(), data, q.value(3).toByteArray()))
            return false;
        if (!chunk::appendRange(data, n, rec->stored, want, 0, n, block))
            return fail(error, tr("recording %1: chunk %2 is damaged (its size does not match its sample count)")
                                   .arg(recordingId)
                                   .arg(q.value(0).toLongLong()));
        if (!sink(block))
            return false;
    }
    return check.end(q.query(), true, rec->chunks, rec->tLast);
}

std::optional<Overview> RecordingReader::overview(qint64 recordingId, double t0, double t1, int buckets, QString *error) const
{
    if (buckets < 1 || !(t1 > t0)) {
        fail(error, tr("an overview needs at least one bucket and t1 > t0"));
        return std::nullopt;
    }
    const auto rec = info(m_db, recordingId, error);
    if (!rec)
        return std::nullopt;
    Overview o;
    o.t0 = t0;
    o.t1 = t1;
    o.buckets = buckets;
    // Value-channel slots acc x…z, gyro x…z (and temp): a channel the recording lacks stays NaN.
    o.channels = rec->withTemp ? kValueChannels : 6;
    o.present = rec->stored;
    std::vector<int> slot; // overview slot of each stored channel, in the layout's order
    for (int c = 0; c < kValueChannels; ++c)
        if (rec->stored & valueChannelBit(c))
            slot.push_back(c);
    o.min.assign(static_cast<std::size_t>(o.channels * buckets), std::nan(""));
    o.max = o.min;
    o.count.assign(static_cast<std::size_t>(buckets), 0);
    if (rec->chunks == 0)
        return o;
    Buckets into(o);
    const double width = (t1 - t0) / buckets;
    const double chunkSpan = rec->chunks > 1 ? (rec->tLast - rec->tFirst) / static_cast<double>(rec->chunks - 1) : 0.0;

    // The coarsest level whose spans are at most 1/8 of a bucket.
    int level = -1;
    for (int l = 0; l <= kPyramidLevels; ++l)
        if (chunkSpan > 0 && chunkSpan * std::pow(kPyramidFactor, l) <= width / 8)
            level = l;
    o.level = level;

    if (level < 0) {
        const auto samples = read(recordingId, t0, t1, error);
        if (!samples)
            return std::nullopt;
        for (std::size_t i = 0; i < samples->size(); ++i) {
            const int b = into.at(samples->t[i]);
            ++o.count[static_cast<std::size_t>(b)];
            for (int c : slot)
                into.add(b, c, samples->values(c)[i], samples->values(c)[i]);
        }
        return o;
    }

    qint64 coveredFirst = -1, coveredLast = -1;
    chunk::MinMax mm;
    auto take = [&](Statement &q, bool track) -> bool {
        while (q.next()) {
            const double s0 = q.value(2).toDouble(), s1 = q.value(3).toDouble();
            if (s1 < t0 || s0 > t1)
                continue;
            if (!chunk::decodeMinMax(q.value(5).toByteArray(), int(slot.size()), mm))
                return fail(error, tr("recording %1: a damaged overview row").arg(recordingId));
            if (track) {
                if (coveredFirst < 0)
                    coveredFirst = q.value(0).toLongLong();
                coveredLast = q.value(1).toLongLong();
            }
            const int b = into.at(0.5 * (s0 + s1));
            o.count[static_cast<std::size_t>(b)] += q.value(4).toLongLong();
            for (std::size_t k = 0; k < slot.size(); ++k)
                into.add(b, slot[k], mm.min[k], mm.max[k]);
        }
        return true;
    };
    const QString select = QStringLiteral("SELECT first_seq, last_seq, t0, t1, n, minmax FROM overview WHERE recording_id = ? "
                                          "AND level = ? AND first_seq %1 ? ORDER BY first_seq");
    Statement upper(m_db, select.arg(QStringLiteral(">=")));
    if (!upper.exec({recordingId, level, 0})) {
        fail(error, upper.error());
        return std::nullopt;
    }
    if (!take(upper, true))
        return std::nullopt;
    if (level > 0) {
        // Chunks the level does not cover yet: the tail of a recording still being written (or cut
        // short), and the head when the range starts inside the recording.
        Statement tail(m_db, select.arg(QStringLiteral(">")));
        if (!tail.exec({recordingId, 0, coveredLast})) {
            fail(error, tail.error());
            return std::nullopt;
        }
        if (!take(tail, false))
            return std::nullopt;
        if (coveredFirst > 0) {
            Statement head(m_db, select.arg(QStringLiteral("<")));
            if (!head.exec({recordingId, 0, coveredFirst})) {
                fail(error, head.error());
                return std::nullopt;
            }
            if (!take(head, false))
                return std::nullopt;
        }
    }
    return o;
}

bool RecordingReader::verify(qint64 recordingId, QString *error) const
{
    Statement stored(m_db, QStringLiteral("SELECT content_hash, status FROM recordings WHERE id = ?"));
    if (!stored.exec({recordingId}) || !stored.next())
        return fail(error, stored.error().isEmpty() ? tr("no recording with id %1").arg(recordingId) : stored.error());
    const QString expected = stored.value(0).toString();
    const bool open = stored.value(1).toString() == keyword(RecordingStatus::Recording);
    const auto rec = info(m_db, recordingId, error);
    if (!rec)
        return false;
    Statement q(m_db, QStringLiteral("SELECT seq, sha256, data, t0, t1, n, column_sha256 FROM chunks WHERE recording_id = ? "
                                     "ORDER BY seq"));
    if (!q.exec({recordingId}))
        return fail(error, q.error());
    QCryptographicHash content(QCryptographicHash::Sha256);
    ChunkCheck check(recordingId, error, false);
    while (q.next()) {
        const QByteArray digest = q.value(1).toByteArray(), data = q.value(2).toByteArray();
        const qint64 seq = q.value(0).toLongLong();
        if (!check.take(seq, q.value(3).toDouble(), q.value(4).toDouble(), data, digest))
            return false;
        // The per-column digests a read of a few channels relies on agree with the chunk.
        const QByteArray columns = q.value(6).toByteArray();
        if (!q.value(6).isNull() && chunk::columnDigests(data, std::size_t(q.value(5).toLongLong()), rec->stored) != columns)
            return fail(error, tr("recording %1 is damaged: the column digests of chunk %2 (%3 s to %4 s) do not match its "
                                  "samples")
                                   .arg(recordingId).arg(seq).arg(q.value(3).toDouble(), 0, 'f', 3).arg(q.value(4).toDouble(), 0, 'f', 3));
        content.addData(digest);
    }
    if (q.query().lastError().isValid())
        return fail(error, tr("recording %1: the database cannot be read: %2").arg(recordingId).arg(sqlMessage(q.query().lastError())));
    if (!open && QString::fromLatin1(content.result().toHex()) != expected)
        return fail(error, tr("recording %1: the chunks do not match the content hash").arg(recordingId));
    return true;
}

std::unique_ptr<Connection> openForReading(const QString &databasePath, QString *error)
{
    OpenOptions o;
    o.create = false;
    o.migrate = false;
    // A file this user cannot write (a colleague's, an archive) is still read; one it can write
    // has a dead writer's recording recovered first, as every open does.
    o.readOnly = !QFileInfo(databasePath).isWritable();
    return Connection::open(databasePath, o, error);
}

std::optional<SampleBlock> readRecording(const QString &databasePath, qint64 recordingId, QString *error, double *sampleRate,
                                         ChannelMask want, std::vector<ReadSpan> *spans, double t0, double t1)
{
    const auto c = openForReading(databasePath, error);
    if (!c)
        return std::nullopt;
    return readRecording(*c, recordingId, error, sampleRate, want, spans, t0, t1);
}

std::optional<SampleBlock> readRecording(const Connection &c, qint64 recordingId, QString *error, double *sampleRate,
                                         ChannelMask want, std::vector<ReadSpan> *spans, double t0, double t1)
{
    QString e;
    const auto r = RecordingRepository(c.db(), defaultActor()).byId(recordingId, &e);
    if (!r) {
        fail(error, e.isEmpty() ? tr("%1: no recording with id %2").arg(c.path()).arg(recordingId) : e);
        return std::nullopt;
    }
    if (r->status == RecordingStatus::Recording) {
        fail(error, tr("%1: recording %2 is still being written").arg(c.path()).arg(recordingId));
        return std::nullopt;
    }
    if (sampleRate)
        *sampleRate = r->sampleRate;
    if (spans)
        spans->reserve(std::size_t(std::max<qint64>(0, r->chunkCount)));
    return RecordingReader(c.db()).read(recordingId, t0, t1, error, want, spans);
}

} // namespace imulab::store
