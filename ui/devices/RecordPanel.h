#pragma once

#include "store/Entities.h"

#include <QJsonObject>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace imulab::acquisition {
class Recorder;
} // namespace imulab::acquisition

namespace imulab::ui {

class DevicePanel;
class LabDatabase;

/// Record what the connected device delivers: the unit (by serial number, created when new), the test
/// session (an existing one or a new one with the paper's steps) and step; Start / Stop (Ctrl+R);
/// elapsed time, samples and size while it runs. Writing happens off the GUI thread (Recorder).
class RecordPanel : public QWidget
{
    Q_OBJECT
public:
    RecordPanel(LabDatabase *database, DevicePanel *device, QWidget *parent = nullptr);

    [[nodiscard]] acquisition::Recorder *recorder() const { return m_recorder; }
    void setUnitSerial(const QString &serial);
    [[nodiscard]] QString unitSerial() const;
    /// Chooses a session by id (0: a new one) and a step by kind (none: no step).
    void setSession(qint64 sessionId, std::optional<store::StepKind> stepKind = std::nullopt);
    /// What the next recording belongs to beyond its step (a vibration run: `vibration_run` in its
    /// source description) and its notes; used by the next startRecording() only.
    void setNextRecordingLink(const QString &key, const QJsonObject &link, const QString &notes);
    [[nodiscard]] QString elapsedText() const;
    [[nodiscard]] QString sizeText() const;

public Q_SLOTS:
    bool startRecording();
    void stopRecording();
    void reload();

Q_SIGNALS:
    void recordingStateChanged(bool recording, qint64 recordingId);
    void problem(const QString &message);

private:
    void reloadSessions();
    void reloadSteps();
    void updateControls();
    void tick();

    LabDatabase *m_database;
    DevicePanel *m_device;
    acquisition::Recorder *m_recorder;
    QJsonObject m_source;
    QString m_linkKey;
    QJsonObject m_link;
    QString m_linkNotes;
    QComboBox *m_unit, *m_session, *m_step;
    QLineEdit *m_notes;
    QPushButton *m_record;
    QLabel *m_elapsed, *m_size;
    QTimer *m_timer;
};

} // namespace imulab::ui
