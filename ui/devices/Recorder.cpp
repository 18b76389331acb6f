#include "devices/Recorder.h"

#include "io/ImuSource.h"
#include "io/RecordingSink.h"
#include "lab/LabDatabase.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"

#include <QThread>

namespace imulab::ui {

Recorder::Recorder(LabDatabase *database, QObject *parent)
    : QObject(parent), m_database(database), m_thread(new QThread(this)), m_home(new QObject)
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
            if (sink) {
                delete link;
                sink->close(nullptr);
            }
        },
        Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_home;
}

bool Recorder::start(store::Recording r, io::ImuSource *source, QString *error)
{
    if (isRecording() || m_stopping) {
        *error = tr("A recording is already running");
        return false;
    }
    if (!m_database || !m_database->isOpen()) {
        *error = tr("No lab database is open");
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
    store::RecordingRepository repo(*m_database->connection(), store::defaultActor());
    if (!repo.create(r, error))
        return false;

    // Durable writes: a live acquisition cannot be re-created. The sink opens its connection on the
    // recording thread (a connection serves one thread); that takes milliseconds, so start waits for it.
    auto sink = std::make_shared<io::RecordingSink>(m_database->path(), r.id);
    QString why;
    QObject *link = nullptr;
    QMetaObject::invokeMethod(
        m_home,
        [&] {
            if (sink->start(&why))
                link = io::connectSink(source, sink.get(), m_home);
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
    m_channels = static_cast<int>(r.channels.size()) - 1;
    m_committedAtStop = 0;
    m_clock.start();
    Q_EMIT started(m_id);
    m_database->notifyChanged();
    return true;
}

void Recorder::stop()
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
        [this, sink, link] {
            delete link;
            QString message;
            const bool ok = sink->close(&message);
            QMetaObject::invokeMethod(this, [this, ok, message] { finishStop(ok, message); }, Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void Recorder::finishStop(bool ok, const QString &message)
{
    m_committedAtStop = m_sink ? m_sink->samplesCommitted() : 0;
    m_sink.reset();
    m_link = nullptr;
    m_stopping = false;
    if (m_database)
        m_database->notifyChanged();
    Q_EMIT stopped(ok, message, m_id);
}

qint64 Recorder::samplesCommitted() const { return m_sink ? m_sink->samplesCommitted() : m_committedAtStop; }

double Recorder::elapsedSeconds() const
{
    if (m_stopping || !m_sink)
        return m_elapsedAtStop;
    return m_clock.elapsed() / 1000.0;
}

qint64 Recorder::approximateBytes() const { return samplesCommitted() * (m_channels + 1) * 8; }

} // namespace imulab::ui
