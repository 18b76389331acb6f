#include "store/DigestCheck.h"

#include "platform/Sha256.h"

#include <cstring>

namespace imulab::store {

DigestCheck::DigestCheck(bool parallel)
{
    if (parallel && std::thread::hardware_concurrency() > 1) {
        m_filling.reserve(kBatch);
        m_helper = std::thread([this] { help(); });
    }
}

DigestCheck::~DigestCheck() { finish(); }

DigestCheck::Item DigestCheck::item(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest,
                                    QByteArray owner)
{
    Item i{{seq, t0, t1}, bytes, {}, digest.size() == 32, std::move(owner)};
    if (i.digestWhole)
        std::memcpy(i.digest.data(), digest.data(), 32);
    return i;
}

void DigestCheck::add(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest, QByteArray owner)
{
    m_filling.push_back(item(seq, t0, t1, bytes, digest, std::move(owner)));
    if (!m_helper.joinable() || m_filling.size() >= kBatch)
        handOver();
}

void DigestCheck::checkNow(qint64 seq, double t0, double t1, QByteArrayView bytes, QByteArrayView digest)
{
    check({item(seq, t0, t1, bytes, digest, {})});
}

void DigestCheck::handOver()
{
    if (m_filling.empty())
        return;
    if (m_helper.joinable()) {
        std::unique_lock<std::mutex> lock(m_mutex);
        if (m_queue.size() < kQueued) {
            m_queue.push_back(std::move(m_filling));
            const bool wake = m_idle;
            lock.unlock();
            if (wake)
                m_wake.notify_one();
            m_filling = Batch();
            m_filling.reserve(kBatch);
            return;
        }
    }
    check(m_filling);
    m_filling.clear();
}

bool DigestCheck::failed() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_first.has_value();
}

std::optional<DigestCheck::Mismatch> DigestCheck::finish()
{
    if (m_helper.joinable()) {
        check(m_filling);
        m_filling.clear();
        while (popAndCheck()) {
        }
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_done = true;
        }
        m_wake.notify_one();
        m_helper.join();
    }
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_first;
}

void DigestCheck::check(const Batch &batch)
{
    for (const Item &i : batch) {
        if (i.digestWhole &&
            std::memcmp(platform::sha256(i.bytes.data(), std::size_t(i.bytes.size())).constData(), i.digest.data(), 32) == 0)
            continue;
        std::lock_guard<std::mutex> lock(m_mutex);
        if (!m_first || i.where.seq < m_first->seq)
            m_first = i.where;
    }
}

bool DigestCheck::popAndCheck()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    if (m_queue.empty())
        return false;
    const Batch batch = std::move(m_queue.front());
    m_queue.pop_front();
    lock.unlock();
    check(batch);
    return true;
}

void DigestCheck::help()
{
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_idle = true;
            m_wake.wait(lock, [this] { return m_done || !m_queue.empty(); });
            m_idle = false;
            if (m_queue.empty())
                return; // done, and nothing left
        }
        popAndCheck();
    }
}

} // namespace imulab::store
