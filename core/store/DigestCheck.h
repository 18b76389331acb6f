#pragma once

#include <QByteArray>
#include <QByteArrayView>
#include <QtGlobal>

#include <array>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace imulab::store {

/// The SHA-256 check of the bytes one read takes. Shared with a helper thread when asked to: the
/// reader queues the checks in batches and goes on decoding while the helper hashes; when the queue
/// is full the reader checks a batch itself, and at the end it helps empty the queue. Batches, since
/// a 12 h recording is 43,000 chunks and a hand-over per chunk would cost what hashing it does.
/// Nothing a caller sees comes from a chunk before finish() has passed it.
class DigestCheck
{
public:
    struct Mismatch
    {
        qint64 seq = 0;
        double t0 = 0, t1 = 0;
    };

    explicit DigestCheck(bool parallel);
    ~DigestCheck();
    DigestCheck(const DigestCheck &) = delete;
    DigestCheck &operator=(const DigestCheck &) = delete;

    /// Checks `bytes` of chunk `seq` against `digest` (32 bytes, copied), now or on the helper:
    /// `bytes` must then stay where they are until finish() (the read's own arrays, or `owner`'s).
    void add(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest, QByteArray owner = {});
    /// Checks now, on this thread: for bytes that will not stay.
    void checkNow(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest);
    /// A mismatch found so far: a reader stops early on it.
    [[nodiscard]] bool failed() const;
    /// Every check added is done (later ones are done at once): the first chunk (by sequence) that
    /// does not match, if any.
    std::optional<Mismatch> finish();

private:
    struct Item
    {
        Mismatch where;
        QByteArrayView bytes;
        std::array<char, 32> digest{};
        bool digestWhole = false; ///< the stored digest had its 32 bytes
        QByteArray owner;         ///< keeps `bytes` alive when they are not the read's arrays
    };
    using Batch = std::vector<Item>;
    static Item item(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest, QByteArray owner);
    void check(const Batch &batch);
    void handOver(); ///< queues the batch being filled, or checks it here when the queue is full
    bool popAndCheck(); ///< false: the queue was empty
    void help();        ///< the helper thread's loop

    static constexpr std::size_t kBatch = 64;  ///< checks per hand-over (about 50 KB per column at 100 Hz)
    static constexpr std::size_t kQueued = 8;  ///< batches waiting at most

    Batch m_filling; ///< the reader's, not shared
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Batch> m_queue;
    bool m_idle = false; ///< the helper waits for work
    bool m_done = false;
    std::optional<Mismatch> m_first;
    std::thread m_helper;
};

} // namespace imulab::store
