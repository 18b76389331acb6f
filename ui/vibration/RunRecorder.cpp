#include "vibration/RunRecorder.h"

#include "acquisition/Recorder.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"

namespace imulab::ui {

void RunRecorder::setBench(RecordPanel *record, DevicePanel *device)
{
    m_record = record;
    m_device = device;
    if (record)
        connect(record->recorder(), &acquisition::Recorder::stopped, this, &RunRecorder::stopped);
}

bool RunRecorder::deviceConnected() const { return m_device && m_device->isConnected(); }

void RunRecorder::startRun(const QJsonObject &link, const QString &unitSerial, qint64 sessionId)
{
    startStepRun(store::StepKind::Vibration, QStringLiteral("vibration_run"), link,
                 tr("vibration %1 %2, run %3")
                     .arg(link.value(QStringLiteral("axis")).toString(), link.value(QStringLiteral("section")).toString())
                     .arg(link.value(QStringLiteral("run")).toInt()),
                 unitSerial, sessionId);
}

void RunRecorder::startStepRun(store::StepKind kind, const QString &linkKey, const QJsonObject &link, const QString &notes,
                               const QString &unitSerial, qint64 sessionId)
{
    if (!hasBench())
        return;
    m_kind = kind;
    m_linkKey = linkKey;
    m_notes = notes;
    m_active = link;
    m_serial = unitSerial;
    m_session = sessionId;
    m_pending = true;
    if (!m_record->recorder()->isRecording() && !m_record->recorder()->isStopping())
        startPending(); // else once the last run's recording has stopped
}

void RunRecorder::endRun(const QString &axis, const QString &section)
{
    if (m_active.isEmpty() || m_active.value(QStringLiteral("axis")).toString() != axis ||
        m_active.value(QStringLiteral("section")).toString() != section)
        return;
    endStepRun();
}

void RunRecorder::endStepRun()
{
    if (m_active.isEmpty())
        return;
    m_active = {};
    m_pending = false; // a run too short to have started recording
    if (m_record->recorder()->isRecording())
        m_record->stopRecording();
}

void RunRecorder::drop()
{
    if (hasBench() && !m_active.isEmpty() && m_record->recorder()->isRecording())
        m_record->stopRecording();
    m_active = {};
    m_pending = false;
    m_recordingId = 0;
}

void RunRecorder::startPending()
{
    m_pending = false;
    m_record->setUnitSerial(m_serial);
    m_record->setSession(m_session, m_kind);
    m_record->setNextRecordingLink(m_linkKey, m_active, m_notes);
    if (!m_record->startRecording()) {
        Q_EMIT problem(tr("The IMU recording of this run could not start (see the Live tab)."));
        m_active = {};
        return;
    }
    m_recordingId = m_record->recorder()->recordingId();
    m_recordingLink = m_active;
}

void RunRecorder::stopped(bool ok, const QString &message, qint64 recordingId)
{
    if (recordingId != m_recordingId || recordingId == 0)
        return;
    m_recordingId = 0;
    Q_EMIT stored(recordingId, m_recordingLink, ok, message);
    if (m_pending)
        startPending();
}

} // namespace imulab::ui
