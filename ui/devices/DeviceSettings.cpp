#include "devices/DeviceSettings.h"

#include "io/protocol/MavLinkDecoder.h"
#include "io/protocol/TextLineDecoder.h"

#include <QCoreApplication>
#include <QSettings>

namespace imulab::ui {

QString DeviceSettings::kindKey(Kind k)
{
    switch (k) {
    case Kind::Virtual: return QStringLiteral("virtual");
    case Kind::Serial: return QStringLiteral("serial");
    case Kind::Replay: return QStringLiteral("replay");
    case Kind::Capture: return QStringLiteral("capture");
    }
    return {};
}

void DeviceSettings::save(QSettings &s) const
{
    s.beginGroup(QStringLiteral("device"));
    s.setValue(QStringLiteral("kind"), kindKey(kind));
    s.setValue(QStringLiteral("virtual/preset"), preset);
    s.setValue(QStringLiteral("virtual/damaged"), damaged);
    s.setValue(QStringLiteral("virtual/seed"), seed);
    s.setValue(QStringLiteral("serial/port"), port);
    s.setValue(QStringLiteral("serial/protocol"), protocol);
    s.setValue(QStringLiteral("serial/baud"), baud);
    s.setValue(QStringLiteral("replay/recording"), recordingId);
    s.setValue(QStringLiteral("replay/speed"), speed);
    s.setValue(QStringLiteral("capture/path"), capturePath);
    s.setValue(QStringLiteral("capture/protocol"), captureProtocol);
    s.setValue(QStringLiteral("text/columns"), textColumns);
    s.setValue(QStringLiteral("text/accUnit"), textAccUnit);
    s.setValue(QStringLiteral("text/gyroUnit"), textGyroUnit);
    s.setValue(QStringLiteral("text/timeUnit"), textTimeUnit);
    s.setValue(QStringLiteral("text/prefix"), textPrefix);
    s.setValue(QStringLiteral("mavlink/systemId"), mavSystemId);
    s.setValue(QStringLiteral("mavlink/componentId"), mavComponentId);
    s.endGroup();
}

DeviceSettings DeviceSettings::load(QSettings &s)
{
    DeviceSettings d;
    s.beginGroup(QStringLiteral("device"));
    const QString k = s.value(QStringLiteral("kind"), kindKey(d.kind)).toString();
    for (const auto kind : {Kind::Virtual, Kind::Serial, Kind::Replay, Kind::Capture})
        if (k == kindKey(kind))
            d.kind = kind;
    d.preset = s.value(QStringLiteral("virtual/preset"), d.preset).toString();
    d.damaged = s.value(QStringLiteral("virtual/damaged"), d.damaged).toBool();
    d.seed = s.value(QStringLiteral("virtual/seed"), d.seed).toULongLong();
    d.port = s.value(QStringLiteral("serial/port"), d.port).toString();
    d.protocol = s.value(QStringLiteral("serial/protocol"), d.protocol).toString();
    d.baud = s.value(QStringLiteral("serial/baud"), d.baud).toInt();
    d.recordingId = s.value(QStringLiteral("replay/recording"), d.recordingId).toLongLong();
    d.speed = s.value(QStringLiteral("replay/speed"), d.speed).toDouble();
    d.capturePath = s.value(QStringLiteral("capture/path"), d.capturePath).toString();
    d.captureProtocol = s.value(QStringLiteral("capture/protocol"), d.captureProtocol).toString();
    d.textColumns = s.value(QStringLiteral("text/columns"), d.textColumns).toString();
    d.textAccUnit = s.value(QStringLiteral("text/accUnit"), d.textAccUnit).toString();
    d.textGyroUnit = s.value(QStringLiteral("text/gyroUnit"), d.textGyroUnit).toString();
    d.textTimeUnit = s.value(QStringLiteral("text/timeUnit"), d.textTimeUnit).toString();
    d.textPrefix = s.value(QStringLiteral("text/prefix"), d.textPrefix).toString();
    d.mavSystemId = s.value(QStringLiteral("mavlink/systemId"), d.mavSystemId).toInt();
    d.mavComponentId = s.value(QStringLiteral("mavlink/componentId"), d.mavComponentId).toInt();
    s.endGroup();
    return d;
}

bool DeviceSettings::operator==(const DeviceSettings &o) const
{
    return kind == o.kind && preset == o.preset && damaged == o.damaged && seed == o.seed && port == o.port &&
           protocol == o.protocol && baud == o.baud && recordingId == o.recordingId && speed == o.speed &&
           capturePath == o.capturePath && captureProtocol == o.captureProtocol && textColumns == o.textColumns &&
           textAccUnit == o.textAccUnit && textGyroUnit == o.textGyroUnit && textTimeUnit == o.textTimeUnit &&
           textPrefix == o.textPrefix && mavSystemId == o.mavSystemId && mavComponentId == o.mavComponentId;
}

std::unique_ptr<io::protocol::FrameDecoder> DeviceSettings::decoder(const QString &name, QString *error) const
{
    using namespace io::protocol;
    const auto tr = [](const char *t) { return QCoreApplication::translate("imulab::ui::DeviceSettings", t); };
    Protocol p;
    if (!parseProtocol(name, &p)) {
        *error = tr("Unknown protocol %1").arg(name);
        return nullptr;
    }
    if (p == Protocol::MavLink) {
        MavLinkDecoder::Options o;
        o.systemId = mavSystemId;
        o.componentId = mavComponentId;
        return std::make_unique<MavLinkDecoder>(o);
    }
    if (p == Protocol::Text) {
        TextLineDecoder::Options o;
        if (!textColumns.trimmed().isEmpty()) {
            for (const QString &c : textColumns.split(QLatin1Char(','))) {
                bool known = false;
                TextLineDecoder::roleFromName(c.trimmed(), &known);
                if (!known) {
                    *error = tr("Unknown text column '%1' (use t n ax ay az gx gy gz temp -)").arg(c.trimmed());
                    return nullptr;
                }
                o.columns << c.trimmed();
            }
        }
        if (!TextLineDecoder::parseAccUnit(textAccUnit, &o.accUnit) || !TextLineDecoder::parseGyroUnit(textGyroUnit, &o.gyroUnit) ||
            !TextLineDecoder::parseTimeUnit(textTimeUnit, &o.timeUnit)) {
            *error = tr("Unknown unit among %1, %2, %3").arg(textAccUnit, textGyroUnit, textTimeUnit);
            return nullptr;
        }
        o.prefix = textPrefix.trimmed();
        return std::make_unique<TextLineDecoder>(o);
    }
    return makeDecoder(p);
}

QJsonObject DeviceSettings::decoderDescription(const QString &name) const
{
    if (name == QLatin1String("text"))
        return {{QStringLiteral("columns"), textColumns}, {QStringLiteral("acc_unit"), textAccUnit},
                {QStringLiteral("gyro_unit"), textGyroUnit}, {QStringLiteral("time_unit"), textTimeUnit},
                {QStringLiteral("prefix"), textPrefix}};
    if (name == QLatin1String("mavlink"))
        return {{QStringLiteral("system_id"), mavSystemId}, {QStringLiteral("component_id"), mavComponentId}};
    return {};
}

} // namespace imulab::ui
