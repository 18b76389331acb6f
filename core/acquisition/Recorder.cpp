#include "acquisition/Recorder.h"

#include "io/ImuSource.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"

#include <QThread>

namespace imulab::acquisition {

Recorder::Recorder(QObject *parent) : QObject(parent), m_thread(new QThread(this)), m_home(new QObject)
{
    m_thread->setObjectName(QStringLiteral("imulab-record"));
    m_home->moveToThread(m_thread);
    m_thread->start();
}

Recorder::~Recorder()
{
    // Closing the application: seal what was recorded, on the thread the sink belongs to. A stop in
    // progress has its close queued ahead of this call, so it has run when this returns.
    auto sink = m_stopping ? nullptr : m_sink;
    QObject *link = m_link;
    QMetaObject::invokeMethod(
        m_home,
        [sink, link] {
            if (sink && !sink->finished()) {
                delete link;
                sink->close(nullptr);
            }
        },
        Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_home;
}

bool Recorder::start(store::Connection &connection, store::Recording r, io::ImuSource *source, QString *error,
                     RecordingSink::Rate rate)
{
    if (isRecording() || m_stopping) {
        *error = tr("A recording is already running");
        return false;
    }
    if (!source) {
        *error = tr("No device is connected");
        return false;
    }
    if (r.sampleRate <= 0) {
        *error = tr("The sample rate is not known yet; wait for the first samples");
        return false;
    }
    if (r.channels.empty())
        r.channels = store::Recording::standardChannels(r.hasTemperature);
    store::RecordingRepository repo(connection, store::defaultActor());
    if (!repo.create(r, error))
        return false;

    // Durable writes: a live acquisition cannot be re-created. The sink opens its connection on the
    // recording thread (a connection serves one thread); that takes milliseconds, so start waits for it.
    auto sink = std::make_shared<RecordingSink>(connection.path(), r.id, store::WriterOptions{}, rate);
    {
        QMutexLocker lock(&m_progressLock);
        m_progress = {};
    }
    QString why;
    QObject *link = nullptr;
    QMetaObject::invokeMethod(
        m_home,
        [&] {
            if (!sink->start(&why))
                return;
            link = io::connectSink(source, sink.get(), m_home);
            // After the sink's own connections, so each runs once the sink has taken its call.
            auto progress = [this, sink] {
                updateProgress(*sink);
                if (sink->failed() && !m_stopping)
                    QMetaObject::invokeMethod(this, [this] { stop(); }, Qt::QueuedConnection);
            };
            connect(source, &io::ImuSource::samplesReady, link, progress);
            connect(source, &io::ImuSource::countersChanged, link, progress);
            connect(source, &io::ImuSource::gapDetected, link, progress);
            connect(source, &io::ImuSource::stateChanged, link, [this, sink, link] {
                if (sink->finished()) // the source ended: nothing more will come
                    closeOnRecordingThread(sink, link);
            });
        },
        Qt::BlockingQueuedConnection);
    if (!link) {
        *error = why;
        QString ignored;
        repo.seal(r.id, store::RecordingStatus::Interrupted, why, QStringLiteral("interrupt"), &ignored);
        return false;
    }
    m_sink = sink;
    m_link = link;
    m_id = r.id;
    m_stopping = false;
    m_channels = static_cast<int>(r.channels.size()) - 1;
    m_committedAtStop = 0;
    m_clock.start();
    Q_EMIT started(m_id);
    return true;
}

void Recorder::stop(const QString &interruption)
{
    if (!m_sink || m_stopping)
        return;
    m_stopping = true;
    m_elapsedAtStop = m_clock.elapsed() / 1000.0;
    auto sink = m_sink;
    QObject *link = m_link;
    // Queued behind the batches already on their way, so they are written; later ones are dropped
    // with the connections.
    QMetaObject::invokeMethod(
        m_home,
        [this, sink, link, interruption] {
            if (!interruption.isEmpty())
                sink->interrupt(interruption);
            closeOnRecordingThread(sink, link);
        },
        Qt::QueuedConnection);
}

void Recorder::closeOnRecordingThread(const std::shared_ptr<RecordingSink> &sink, QObject *link)
{
    if (sink->closed())
        return; // the source ended and stop() was called too: the first close counts
    link->deleteLater(); // this may run inside one of its own connections
    QString message;
    const bool ok = sink->close(&message);
    updateProgress(*sink);
    QMetaObject::invokeMethod(this, [this, ok, message] { finishStop(ok, message); }, Qt::QueuedConnection);
}

void Recorder::finishStop(bool ok, const QString &message)
{
    if (!m_stopping)
        m_elapsedAtStop = m_clock.elapsed() / 1000.0;
    m_committedAtStop = m_sink ? m_sink->samplesCommitted() : 0;
    m_sink.reset();
    m_link = nullptr;
    m_stopping = false;
    Q_EMIT stopped(ok, message, m_id);
}

void Recorder::updateProgress(const RecordingSink &sink)
{
    QMutexLocker lock(&m_progressLock);
    m_progress.received = sink.samplesReceived();
    m_progress.counters = sink.lastCounters();
    m_progress.gaps = qint64(sink.gaps().size());
}

Recorder::Progress Recorder::progress() const
{
    QMutexLocker lock(&m_progressLock);
    Progress p = m_progress;
    p.committed = samplesCommitted();
    return p;
}

qint64 Recorder::samplesCommitted() const { return m_sink ? m_sink->samplesCommitted() : m_committedAtStop; }

double Recorder::elapsedSeconds() const
{
    if (m_stopping || !m_sink)
        return m_elapsedAtStop;
    return m_clock.elapsed() / 1000.0;
}

qint64 Recorder::approximateBytes() const { return samplesCommitted() * (m_channels + 1) * 8; }

} // namespace imulab::acquisition
