#pragma once

#include "store/Entities.h"

#include <QJsonObject>
#include <QObject>
#include <QString>

namespace imulab::ui {

class DevicePanel;
class RecordPanel;

/// The bench recording that follows a run of a campaign step: started with the run, stopped with it,
/// linked to it in the recording's source (`vibration_run`: axis, section, run, start_event; or a
/// signal test's `signal_test` run). A run that starts while the last run's recording is still
/// stopping is recorded once that one has stopped.
class RunRecorder : public QObject
{
    Q_OBJECT
public:
    explicit RunRecorder(QObject *parent = nullptr) : QObject(parent) {}

    void setBench(RecordPanel *record, DevicePanel *device);
    [[nodiscard]] bool hasBench() const { return m_record && m_device; }
    [[nodiscard]] bool deviceConnected() const;
    /// Records the vibration run `link` names for the unit and campaign given.
    void startRun(const QJsonObject &link, const QString &unitSerial, qint64 sessionId);
    /// The run of this axis and section ended: its recording stops.
    void endRun(const QString &axis, const QString &section);
    /// Records a run of step `kind`, linked under `linkKey`, described by `notes`.
    void startStepRun(store::StepKind kind, const QString &linkKey, const QJsonObject &link, const QString &notes,
                      const QString &unitSerial, qint64 sessionId);
    /// The run being recorded ended: its recording stops.
    void endStepRun();
    /// Forgets the run being recorded (another campaign): its recording stops, unreported.
    void drop();
    [[nodiscard]] qint64 recordingInProgress() const { return m_recordingId; }

Q_SIGNALS:
    /// A run's recording stopped; `ok` false with the recorder's `message`.
    void stored(qint64 recordingId, const QJsonObject &link, bool ok, const QString &message);
    void problem(const QString &message);

private:
    void startPending();
    void stopped(bool ok, const QString &message, qint64 recordingId);

    RecordPanel *m_record = nullptr;
    DevicePanel *m_device = nullptr;
    store::StepKind m_kind = store::StepKind::Vibration;
    QString m_linkKey, m_notes;
    QJsonObject m_active;  ///< the run being recorded (or about to be); empty when none
    bool m_pending = false; ///< m_active waits for the last recording to stop
    QString m_serial;
    qint64 m_session = 0;
    qint64 m_recordingId = 0;
    QJsonObject m_recordingLink; ///< the run the recording in progress is for
};

} // namespace imulab::ui
