#pragma once

#include "devices/DeviceSettings.h"
#include "io/ImuSource.h"

#include <QJsonObject>
#include <QLoggingCategory>
#include <QPointer>
#include <QWidget>

#include <memory>

Q_DECLARE_LOGGING_CATEGORY(lcDevice)

class QCheckBox;
class QComboBox;
class QLineEdit;
class QDoubleSpinBox;
class QGroupBox;
class QSpinBox;
class QLabel;
class QPushButton;
class QStackedWidget;

namespace imulab::live {
class LiveBuffer;
}

namespace imulab::acquisition {
class SourceHost;
}

namespace imulab::ui {

class LabDatabase;

/// Where the samples come from: a virtual IMU preset, a serial port (enumerated or typed path, protocol,
/// baud) or the replay of a stored recording. Remembered between runs; Connect / Disconnect; the state
/// always visible. The source runs on a thread of its own (acquisition::SourceHost) and fills a
/// LiveBuffer there; the GUI only gets counters and state changes, queued.
class DevicePanel : public QWidget
{
    Q_OBJECT
public:
    explicit DevicePanel(LabDatabase *database, QWidget *parent = nullptr);
    ~DevicePanel() override;

    [[nodiscard]] DeviceSettings settings() const;
    void setSettings(const DeviceSettings &s);
    void saveSettings() const;
    void restoreSettings();

    [[nodiscard]] std::shared_ptr<live::LiveBuffer> buffer() const { return m_buffer; }
    [[nodiscard]] bool isConnected() const { return m_source != nullptr; }
    /// The connected source (it lives on the acquisition thread: connect to its signals, queued or
    /// direct, never call it), null when disconnected.
    [[nodiscard]] io::ImuSource *source() const { return m_source; }
    /// What the connected source is (kind, port, protocol, preset, rate…), as recordings store it.
    [[nodiscard]] const QJsonObject &description() const { return m_description; }
    [[nodiscard]] io::ImuSource::State state() const { return m_state; }
    [[nodiscard]] const AcquisitionCounters &counters() const { return m_counters; }
    /// Nominal sample rate of the connected source, Hz (the preset's, the recording's), 0 when unknown.
    [[nodiscard]] double nominalRate() const { return m_nominalRate; }
    [[nodiscard]] QString stateText() const;

public Q_SLOTS:
    bool connectDevice();
    void disconnectDevice();
    void refreshPorts();
    void refreshRecordings();

Q_SIGNALS:
    /// A source was created (before it starts): consumers hook onto samplesReady with a direct connection.
    void sourceStarted(imulab::io::ImuSource *source, const QJsonObject &description);
    void sourceStopped();
    void stateChanged(imulab::io::ImuSource::State state);
    void countersChanged(const imulab::AcquisitionCounters &counters);
    /// A problem on the link, once per incident (errors of the source, gaps).
    void problem(const QString &message);

private:
    io::ImuSource *createSource(const DeviceSettings &s, QString *error, QJsonObject *description);
    void buildProtocolOptions(QWidget *parent);
    void showProtocolOptions();
    void updateControls();
    void setStateInternal(io::ImuSource::State s);

    LabDatabase *m_database;
    std::shared_ptr<live::LiveBuffer> m_buffer;
    acquisition::SourceHost *m_host;       ///< runs m_source on its thread
    io::ImuSource *m_source = nullptr;     ///< while connected; deleted by m_host on its thread
    io::ImuSource::State m_state = io::ImuSource::State::Stopped;
    AcquisitionCounters m_counters;
    double m_nominalRate = 0;
    QJsonObject m_description;

    QComboBox *m_kind;
    QStackedWidget *m_pages;
    QComboBox *m_preset;
    QCheckBox *m_damaged;
    QComboBox *m_port, *m_protocol, *m_baud;
    QComboBox *m_recording;
    QGroupBox *m_protocolOptions = nullptr;
    QLineEdit *m_textColumns = nullptr, *m_textPrefix = nullptr;
    QComboBox *m_textAccUnit = nullptr, *m_textGyroUnit = nullptr, *m_textTimeUnit = nullptr;
    QSpinBox *m_mavSystem = nullptr, *m_mavComponent = nullptr;
    QDoubleSpinBox *m_speed;
    QLineEdit *m_capturePath = nullptr;
    QComboBox *m_captureProtocol = nullptr;
    QPushButton *m_connect;
    QLabel *m_stateLabel;
};

} // namespace imulab::ui
