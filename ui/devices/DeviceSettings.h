#pragma once

#include "io/protocol/FrameDecoder.h"

#include <QJsonObject>
#include <QString>

#include <memory>

class QSettings;

namespace imulab::ui {

/// What the device panel connects to, as remembered between runs (QSettings group "device").
struct DeviceSettings
{
    enum class Kind { Virtual, Serial, Replay, Capture };
    Kind kind = Kind::Virtual;
    // virtual IMU
    QString preset = QStringLiteral("paper");
    bool damaged = false;     ///< the preset after DamageModel::paperVibration()
    quint64 seed = 1;
    // serial port
    QString port;             ///< enumerated or typed path (/dev/ttyUSB0, /dev/pts/3)
    QString protocol = QStringLiteral("mavlink");
    int baud = 115200;        ///< bit/s
    // replay of a stored recording
    qint64 recordingId = 0;
    double speed = 1.0;       ///< × real time (stored recordings and raw captures)
    // replay of a raw capture file (the bytes a serial session received, e.g. record --raw)
    QString capturePath;
    QString captureProtocol = QStringLiteral("mavlink");
    // protocol settings, for the serial port and the capture alike
    QString textColumns;                       ///< "t,ax,ay,az,gx,gy,gz"; empty = a header line or ax..gz
    QString textAccUnit = QStringLiteral("g"); ///< g or m/s2 (what the unit prints)
    QString textGyroUnit = QStringLiteral("dps"); ///< dps or rad/s
    QString textTimeUnit = QStringLiteral("s");   ///< s, ms or us (of the t column)
    QString textPrefix;                        ///< accept only "PREFIX:" records; empty = any
    int mavSystemId = -1;                      ///< accept only this system id; -1 = any
    int mavComponentId = -1;

    /// The decoder for protocol `name` with these settings; null with a message when they are wrong.
    std::unique_ptr<io::protocol::FrameDecoder> decoder(const QString &name, QString *error) const;
    /// The settings that shape what `name` decodes, as a recording stores them (empty: none).
    QJsonObject decoderDescription(const QString &name) const;

    void save(QSettings &s) const;
    static DeviceSettings load(QSettings &s);
    static QString kindKey(Kind k);
    bool operator==(const DeviceSettings &o) const;
};

} // namespace imulab::ui
