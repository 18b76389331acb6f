#pragma once

#include "io/ImuSource.h"
#include "io/protocol/FrameDecoder.h"

#include <QSerialPort>
#include <QString>
#include <QThread>

#include <memory>

namespace imulab::io {

/// How to open the serial device. Pseudo-terminals are not enumerated by QSerialPortInfo, so the path
/// is typed (or browsed) as well as picked from the list.
struct SerialSettings
{
    QString portPath;                 ///< "/dev/ttyUSB0", "/dev/pts/3", a symlink made by socat, ...
    qint32 baudRate = 115200;         ///< any integer the driver accepts
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
    int reconnectIntervalMs = 250;    ///< how often to look for a device that went away
    int batchMs = 25;                 ///< samples leave in batches of about this much time (20–50 ms)
    QString rawCapturePath;           ///< when set, every byte received is appended here (forensic replay)
};

/// Parses the command-line/dialog spellings: data bits 5..8, parity none|even|odd|space|mark,
/// stop bits 1|1.5|2, flow none|hardware|software. Returns an error message, empty when fine.
QString parseSerialOption(const QString &key, const QString &value, SerialSettings *s);

class SerialWorker;

/// A serial IMU. The QSerialPort lives in a worker on a port thread of its own (created there, in a
/// slot run by QThread::started), so a stalled owner never overflows the port, whether the source
/// runs standalone (tests) or on an acquisition::SourceHost thread like every other source. A hang-up or unplug closes the port once,
/// reports once, and reopens it when the device is back; the gap is reported with its duration and the
/// samples lost, counted from the device's sequence counter/clock when the protocol has one.
class SerialSource : public ImuSource
{
    Q_OBJECT
public:
    SerialSource(SerialSettings settings, std::unique_ptr<protocol::FrameDecoder> decoder, QObject *parent = nullptr);
    ~SerialSource() override;

    [[nodiscard]] const SerialSettings &settings() const { return m_settings; }
    /// The system paths of the ports QSerialPortInfo enumerates (USB adapters, UARTs). Ptys and
    /// socat links are not among them, so a UI offers these and also accepts a typed path.
    static QStringList enumeratedPorts();
    /// Empty when `path` is a terminal-class character device (a UART, a USB adapter, a pty: the
    /// kernel's tty drivers in /proc/tty/drivers), else why it cannot be a serial port: a regular
    /// file, a folder, /dev/null. Checked without opening it, so no device resets on the check.
    static QString whyNotASerialPort(const QString &path);

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    SerialSettings m_settings;
    std::unique_ptr<protocol::FrameDecoder> m_decoder; ///< handed to the worker on start()
    QThread m_thread;
    SerialWorker *m_worker = nullptr;
};

} // namespace imulab::io
