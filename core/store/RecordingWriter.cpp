#include "store/RecordingWriter.h"

#include "store/Keywords.h"
#include "store/ChunkCodec.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/Sql.h"
#include "platform/Sha256.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLockFile>
#include <QThread>

#include <cmath>
#include <optional>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::RecordingWriter", s); }

/// Why a block does not fit a recording of these channels: it lacks one the recording stores. The
/// recording's channels are fixed when it is created, from what the device is set up to send, so a
/// channel the block carries beyond them (a decoder fills every channel, NaN where a frame has none)
/// is not stored.
QString channelMismatch(const SampleBlock &b, ChannelMask stored)
{
    for (int c = 0; c < kValueChannels; ++c)
        if (!b.empty() && (stored & valueChannelBit(c)) && b.values(c).size() != b.size())
            return tr("a block without the %1 channel").arg(QLatin1String(valueChannelName(c)));
    return {};
}

constexpr int kPyramidFactor = 16; ///< chunks per overview row, one level up
constexpr int kPyramidLevels = 3;  ///< levels above the per-chunk one: 16, 256, 4096 chunks

/// One level of the overview pyramid being filled.
struct Group
{
    qint64 firstSeq = -1, lastSeq = -1;
    double t0 = 0, t1 = 0;
    qint64 n = 0;
    int children = 0;
    chunk::MinMax mm;
};

} // namespace

/// The part of the writer that lives in its thread: the connection, the pending samples, the pyramid.
class RecordingWriter::Worker
{
public:
    Worker(QSqlDatabase db, qint64 id, ChannelMask stored) : m_db(std::move(db)), m_id(id), m_stored(stored) {}

    /// Samples [from, from + n) of `b` as the next chunk.
    bool writeChunk(const SampleBlock &b, std::size_t n, const AcquisitionCounters &counters, QString *error,
                    std::size_t from = 0)
    {
        Transaction tx(m_db);
        if (!begun(tx, error))
            return false;
        const QByteArray data = chunk::encode(b, from, n, m_stored);
        const QByteArray digest = platform::sha256(data);
        const double t0 = b.t[from], t1 = b.t[from + n - 1];
        if (!m_insertChunk.exec({m_id, m_seq, t0, t1, static_cast<qint64>(n), digest, chunk::columnDigests(data, n, m_stored),
                                 data}))
            return fail(error, m_insertChunk.error());
        Group leaf;
        leaf.firstSeq = leaf.lastSeq = m_seq;
        leaf.t0 = t0;
        leaf.t1 = t1;
        leaf.n = static_cast<qint64>(n);
        leaf.mm = chunk::minMax(b, from, n, m_stored);
        if (!insertOverview(0, leaf, error) || !climb(1, leaf, false, error))
            return false;
        if (!m_updateRecording.exec({static_cast<qint64>(n), m_seq + 1, t0, t1, qint64(counters.frames),
                                     qint64(counters.checksumErrors), qint64(counters.missingSamples), qint64(counters.gaps),
                                     qint64(counters.reconnections), m_id}))
            return fail(error, m_updateRecording.error());
        if (!tx.commit(error))
            return false;
        ++m_seq;
        return true;
    }

    /// Writes the partly filled upper groups, so a finished recording's pyramid covers all of it.
    bool flushPyramid(QString *error)
    {
        Transaction tx(m_db);
        if (!begun(tx, error))
            return false;
        for (int level = 1; level <= kPyramidLevels; ++level) {
            Group &g = m_groups[level - 1];
            if (g.children == 0)
                continue;
            if (!insertOverview(level, g, error))
                return false;
            if (level < kPyramidLevels && !climb(level + 1, g, true, error))
                return false;
            g = Group{};
        }
        return tx.commit(error);
    }

    /// The last write failed because other writers kept the database locked past the patience.
    [[nodiscard]] bool lockedOut() const { return m_lockedOut; }

private:
    bool begun(const Transaction &tx, QString *error)
    {
        m_lockedOut = tx.locked();
        return tx.active() || fail(error, tx.error());
    }

    bool insertOverview(int level, const Group &g, QString *error)
    {
        if (!m_insertOverview.exec({m_id, level, g.firstSeq, g.lastSeq, g.t0, g.t1, g.n, chunk::encodeMinMax(g.mm)}))
            return fail(error, m_insertOverview.error());
        return true;
    }

    /// Adds `child` to the group of `level`; a full group is written and climbs on. `flushing`: the
    /// caller writes partial groups itself, so only merge.
    bool climb(int level, const Group &child, bool flushing, QString *error)
    {
        if (level > kPyramidLevels)
            return true;
        Group &g = m_groups[level - 1];
        if (g.children == 0) {
            g.firstSeq = child.firstSeq;
            g.t0 = child.t0;
        }
        g.lastSeq = child.lastSeq;
        g.t1 = child.t1;
        g.n += child.n;
        g.mm.merge(child.mm);
        ++g.children;
        if (flushing || g.children < kPyramidFactor)
            return true;
        const Group full = g;
        g = Group{};
        return insertOverview(level, full, error) && climb(level + 1, full, false, error);
    }

    QSqlDatabase m_db;
    qint64 m_id;
    ChannelMask m_stored;
    qint64 m_seq = 0;
    bool m_lockedOut = false;
    Group m_groups[kPyramidLevels];
    Statement m_insertChunk{m_db, QStringLiteral("INSERT INTO chunks(recording_id, seq, t0, t1, n, sha256, column_sha256, "
                                                 "data) VALUES(?, ?, ?, ?, ?, ?, ?, ?)")};
    Statement m_insertOverview{m_db, QStringLiteral("INSERT INTO overview(recording_id, level, first_seq, last_seq, t0, t1, "
                                                    "n, minmax) VALUES(?, ?, ?, ?, ?, ?, ?, ?)")};
    Statement m_updateRecording{m_db, QStringLiteral("UPDATE recordings SET sample_count = sample_count + ?, chunk_count = ?, "
                                                     "t_first = coalesce(t_first, ?), t_last = ?, frames = ?, "
                                                     "checksum_errors = ?, missing_samples = ?, gaps = ?, reconnects = ? "
                                                     "WHERE id = ?")};
};

std::optional<qint64> RecordingWriter::storeWhole(const Connection &db, Recording &recording, const SampleBlock &samples, QString *error)
{
    Transaction tx(db);
    if (!tx.active()) {
        if (error)
            *error = tx.error();
        return std::nullopt;
    }
    if (!RecordingRepository(db, defaultActor()).create(recording, error))
        return std::nullopt;
    const bool stored = writeWhole(db.db(), recording.id, samples, error);
    takeRecordingLock(db.path(), recording.id); // create() took it for a live writer; none comes
    if (!stored || !tx.commit(error))
        return std::nullopt;
    return recording.id;
}

bool RecordingWriter::writeWhole(const QSqlDatabase &db, qint64 recordingId, const SampleBlock &samples, QString *error,
                                 double chunkSeconds)
{
    RecordingRepository recordings(db, defaultActor());
    const auto recording = recordings.byId(recordingId, error);
    if (!recording)
        return false;
    const ChannelMask stored = recording->valueChannels();
    if (const QString why = channelMismatch(samples, stored); !why.isEmpty())
        return fail(error, why);
    const auto chunkSamples = static_cast<std::size_t>(std::max(1.0, std::round(recording->sampleRate * chunkSeconds)));
    Transaction tx(db);
    if (!tx.active())
        return fail(error, tx.error());
    Worker worker(db, recordingId, stored);
    AcquisitionCounters counters;
    counters.frames = samples.size();
    for (std::size_t from = 0; from < samples.size(); from += chunkSamples) {
        const std::size_t n = std::min(chunkSamples, samples.size() - from);
        for (std::size_t i = std::max<std::size_t>(from, 1); i < from + n; ++i)
            if (samples.counter[i] > samples.counter[i - 1] + 1) {
                counters.missingSamples += samples.counter[i] - samples.counter[i - 1] - 1;
                ++counters.gaps;
            }
        if (!worker.writeChunk(samples, n, counters, error, from))
            return false;
    }
    return worker.flushPyramid(error) &&
           recordings.seal(recordingId, RecordingStatus::Complete, QString(), QStringLiteral("complete"), error) &&
           tx.commit(error);
}

RecordingWriter::RecordingWriter(QString databasePath, qint64 recordingId, WriterOptions options)
    : m_path(std::move(databasePath)), m_recordingId(recordingId), m_options(options)
{
}

RecordingWriter::~RecordingWriter()
{
    if (m_thread)
        finish(nullptr);
}

bool RecordingWriter::start(QString *error)
{
    if (m_thread)
        return fail(error, tr("the writer is already started"));
    m_thread.reset(QThread::create([this] { run(); }));
    m_thread->setObjectName(QStringLiteral("recording-writer-%1").arg(m_recordingId));
    m_thread->start();
    std::unique_lock lock(m_mutex);
    m_started.wait(lock, [this] { return m_startDone; });
    if (m_failed.load()) {
        const QString e = m_error;
        lock.unlock();
        m_thread->wait();
        m_thread.reset();
        return fail(error, e);
    }
    return true;
}

bool RecordingWriter::append(const SampleBlock &block) { return append(SampleBlock(block)); }

bool RecordingWriter::append(SampleBlock &&block)
{
    if (block.empty())
        return !m_failed.load();
    const auto n = static_cast<qint64>(block.size());
    {
        std::unique_lock lock(m_mutex);
        // A producer faster than the disk (a simulation, an import) waits here instead of queueing
        // the whole recording in memory; a live source at its real rate never does.
        m_space.wait(lock, [this] { return m_failed.load() || m_stop || m_maxQueued == 0 || m_queuedSamples < m_maxQueued; });
        if (m_failed.load() || m_stop)
            return false;
        m_queuedSamples += n;
        m_queue.push_back(std::move(block));
    }
    m_appended += n;
    m_wake.notify_one();
    return true;
}

void RecordingWriter::endInGap(qint64 missing, const QString &reason)
{
    std::lock_guard lock(m_mutex);
    m_trailingMissing = missing;
    m_trailingReason = reason;
    m_trailingGap = true;
}

void RecordingWriter::endInterrupted(const QString &reason)
{
    std::lock_guard lock(m_mutex);
    m_trailingMissing = 0;
    m_trailingReason = reason;
    m_trailingGap = false;
}

void RecordingWriter::setSourceCounters(const AcquisitionCounters &source)
{
    std::lock_guard lock(m_mutex);
    m_source = source;
}

bool RecordingWriter::finish(QString *error)
{
    if (!m_thread)
        return m_error.isEmpty() || fail(error, m_error);
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_one();
    m_space.notify_all();
    m_thread->wait();
    m_thread.reset();
    std::lock_guard lock(m_mutex);
    return m_error.isEmpty() || fail(error, m_error);
}

QString RecordingWriter::errorString() const
{
    std::lock_guard lock(m_mutex);
    return m_error;
}

void RecordingWriter::run()
{
    auto started = [this](const QString &e) {
        std::lock_guard lock(m_mutex);
        if (!e.isEmpty()) {
            m_error = e;
            m_failed = true;
        }
        m_startDone = true;
        m_space.notify_all();
        m_started.notify_all();
    };

    OpenOptions open;
    open.migrate = false; // the writer never changes the schema: whoever opened the lab did
    open.recover = false; // and never judges other recordings
    open.create = false;
    open.durable = m_options.durable;
    open.lockPatienceSeconds = m_options.lockPatienceSeconds;
    QString e;
    auto connection = Connection::open(m_path, open, &e);
    if (!connection)
        return started(e);
    // The lock this process took when it created the recording, or else our own.
    std::unique_ptr<QLockFile> lock = takeRecordingLock(m_path, m_recordingId);
    if (!lock) {
        lock = std::make_unique<QLockFile>(recordingLockPath(m_path, m_recordingId));
        lock->setStaleLockTime(0);
        if (!lock->tryLock(0))
            return started(tr("recording %1 is already being written by another writer").arg(m_recordingId));
    }
    RecordingRepository recordings(connection->db(), defaultActor());
    const auto recording = recordings.byId(m_recordingId, &e);
    if (!recording)
        return started(e.isEmpty() ? tr("no recording with id %1").arg(m_recordingId) : e);
    if (recording->status != RecordingStatus::Recording || recording->chunkCount > 0)
        return started(tr("recording %1 is %2 and cannot take more samples").arg(m_recordingId).arg(keyword(recording->status)));
    const ChannelMask stored = recording->valueChannels();
    const auto chunkSamples = static_cast<std::size_t>(std::max(1.0, std::round(recording->sampleRate * m_options.chunkSeconds)));
    {
        std::lock_guard lk(m_mutex);
        m_maxQueued = static_cast<qint64>(std::ceil(recording->sampleRate * m_options.maxQueuedSeconds));
    }
    started({});
    Worker worker(connection->db(), m_recordingId, stored);
    SampleBlock pending;
    pending.reserve(chunkSamples * 2, stored & kTemperatureChannel);
    QElapsedTimer pendingAge; // wall-clock age of the oldest sample not yet committed
    AcquisitionCounters counters;
    std::uint64_t lastCounter = 0;
    bool haveCounter = false;
    std::uint64_t received = 0;
    QString writeError;

    auto failWith = [&](const QString &message) {
        std::lock_guard lk(m_mutex);
        m_error = tr("recording %1 stopped: %2 (%3 samples already stored are kept)")
                      .arg(m_recordingId)
                      .arg(message)
                      .arg(m_committed.load());
        m_failed = true;
        m_queue.clear();
        m_space.notify_all();
    };
    // Behind (a replay faster than real time, a slow disk), the chunks of one wake-up share one
    // transaction: each page is then written and synced once, not once per chunk. Their samples
    // count as stored when it commits.
    std::optional<Transaction> group;
    qint64 grouped = 0;
    auto commit = [&](std::size_t n) {
        {
            std::lock_guard lk(m_mutex);
            counters.frames = m_source ? m_source->frames : received;
            counters.checksumErrors = m_source ? m_source->checksumErrors : 0;
            counters.reconnections = m_source ? m_source->reconnections : 0;
        }
        if (!worker.writeChunk(pending, n, counters, &writeError))
            return false;
        if (group)
            grouped += static_cast<qint64>(n);
        else
            m_committed += static_cast<qint64>(n);
        // Drop the committed head; the rest (less than a chunk) stays pending.
        auto dropHead = [n](auto &v) { v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)); };
        dropHead(pending.t);
        dropHead(pending.counter);
        for (int c = 0; c < kValueChannels; ++c)
            if (stored & valueChannelBit(c))
                dropHead(pending.values(c));
        pendingAge.restart();
        return true;
    };

    bool stopping = false;
    bool ok = true;
    while (ok && !m_failed.load()) {
        std::deque<SampleBlock> batch;
        {
            std::unique_lock lk(m_mutex);
            m_wake.wait_for(lk, std::chrono::milliseconds(50), [this] { return m_stop || !m_queue.empty(); });
            batch.swap(m_queue);
            m_queuedSamples = 0;
            stopping = m_stop;
        }
        m_space.notify_all();
        std::size_t arrived = pending.size();
        for (const auto &b : batch)
            arrived += b.size();
        if (arrived >= 2 * chunkSamples) {
            group.emplace(connection->db());
            if (!group->active()) // the lock is not to be had now: chunk by chunk, each waiting its turn
                group.reset();
        }
        // Block by block, so `pending` stays under a chunk plus a block however far behind we are.
        for (auto &b : batch) {
            if (const QString why = channelMismatch(b, stored); !why.isEmpty()) {
                failWith(why);
                break;
            }
            for (std::uint64_t c : b.counter) {
                if (haveCounter && c > lastCounter + 1) {
                    counters.missingSamples += c - lastCounter - 1;
                    ++counters.gaps;
                }
                lastCounter = c;
                haveCounter = true;
            }
            received += b.size();
            if (pending.empty())
                pendingAge.restart();
            pending.append(b);
            while (ok && pending.size() >= chunkSamples)
                ok = commit(chunkSamples);
            if (!ok)
                break;
        }
        if (group) {
            if (ok && !m_failed.load()) {
                ok = group->commit(&writeError);
                if (ok)
                    m_committed += grouped;
            }
            group.reset(); // a failed group rolls back; the recording stops below
            grouped = 0;
        }
        if (m_failed.load())
            break;
        if (ok && !pending.empty() && (stopping || pendingAge.elapsed() >= m_options.maxLatencySeconds * 1000.0))
            ok = commit(pending.size());
        if (!ok) {
            failWith(worker.lockedOut() ? writeError
                                        : tr("cannot write to %1 (is the disk full or failing?): %2").arg(m_path, writeError));
            break;
        }
        if (stopping)
            break;
    }

    // Close the recording. After a write error this may fail too (the disk is still full); then
    // the next open recovers it as `interrupted`, since this lock is released.
    QString sealError;
    qint64 trailingMissing;
    QString trailingReason;
    bool trailingGap;
    {
        std::lock_guard lk(m_mutex);
        trailingMissing = m_trailingMissing;
        trailingReason = m_trailingReason;
        trailingGap = m_trailingGap;
    }
    if (!m_failed.load() && trailingMissing >= 0) {
        Statement gap(connection->db(), QStringLiteral("UPDATE recordings SET gaps = gaps + 1, missing_samples = missing_samples + ? "
                                                       "WHERE id = ?"));
        if (!worker.flushPyramid(&sealError) || (trailingGap && !gap.exec({trailingMissing, m_recordingId})) ||
            !recordings.seal(m_recordingId, RecordingStatus::Interrupted, trailingReason, QStringLiteral("interrupt"),
                             &sealError))
            failWith(sealError.isEmpty() ? gap.error() : sealError);
    } else if (!m_failed.load()) {
        if (!worker.flushPyramid(&sealError) ||
            !recordings.seal(m_recordingId, RecordingStatus::Complete, QString(), QStringLiteral("complete"), &sealError))
            failWith(sealError);
    } else {
        if (worker.lockedOut())
            setLockPatience(connection->db(), 0); // one more try, not another long wait
        if (!recordings.seal(m_recordingId, RecordingStatus::Interrupted, errorString(), QStringLiteral("interrupt"), &sealError))
            qCWarning(lcStore) << "recording" << m_recordingId << "could not be closed now:" << sealError;
    }
    if (m_failed.load())
        qCWarning(lcStore).noquote() << errorString();
    std::lock_guard lk(m_mutex);
    m_finished = true;
}

} // namespace imulab::store
