#include "acquisition/SourceHost.h"

#include "io/ImuSource.h"
#include "live/LiveBuffer.h"

#include <QThread>

namespace imulab::acquisition {

SourceHost::SourceHost(QObject *parent) : QObject(parent) {}

SourceHost::~SourceHost() { stopAndWait(); }

io::ImuSource *SourceHost::start(std::unique_ptr<io::ImuSource> source, std::shared_ptr<live::LiveBuffer> buffer)
{
    if (m_source || !source)
        return nullptr;
    auto *thread = new QThread; // ends itself: deleted when it has finished, after the source
    thread->setObjectName(QStringLiteral("imulab-source"));
    io::ImuSource *s = source.release();
    s->setParent(nullptr);
    s->moveToThread(thread);
    if (buffer) // on the source's thread, as each batch is emitted: the GUI never copies samples
        connect(s, &io::ImuSource::samplesReady, s, [buffer](const SampleBlock &b) { buffer->append(b); },
                Qt::DirectConnection);
    connect(thread, &QThread::finished, s, &QObject::deleteLater);
    connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    m_source = s;
    m_thread = thread;
    thread->start();
    QMetaObject::invokeMethod(s, &io::ImuSource::start, Qt::QueuedConnection);
    return s;
}

void SourceHost::stop()
{
    if (!m_source || !m_thread)
        return;
    io::ImuSource *s = m_source;
    QThread *t = m_thread;
    // The thread ends only after what stop() queued to it (a serial port's last batch and its
    // Stopped state come from the port thread), so the quit is queued behind them.
    QMetaObject::invokeMethod(
        s,
        [s, t] {
            s->stop();
            QMetaObject::invokeMethod(s, [t] { t->quit(); }, Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
    m_source = nullptr;
}

bool SourceHost::stopAndWait(int ms)
{
    stop();
    if (!m_thread)
        return true;
    return m_thread->wait(ms);
}

} // namespace imulab::acquisition
