#include "cli/DecoderOptions.h"

#include "cli/Command.h"
#include "io/protocol/MavLinkDecoder.h"
#include "io/protocol/TextLineDecoder.h"

#include <QCoreApplication>

#include <cmath>
#include <utility>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::DecoderOptions", s); }
} // namespace

void addDecoderOptions(QCommandLineParser &p)
{
    p.addOptions({
        {QStringLiteral("protocol"), tr("Device protocol: mavlink, vectornav, xsens or text."), tr("P")},
        {QStringLiteral("sysid"), tr("MAVLink: accept only this system id."), tr("N")},
        {QStringLiteral("compid"), tr("MAVLink: accept only this component id."), tr("N")},
        {QStringLiteral("columns"), tr("Text: column roles, e.g. t,ax,ay,az,gx,gy,gz,temp (n = counter, - = skip)."), tr("LIST")},
        {QStringLiteral("acc-unit"), tr("Text: accelerometer unit, g (default) or m/s2."), tr("UNIT")},
        {QStringLiteral("gyro-unit"), tr("Text: gyroscope unit, dps (default) or rad/s."), tr("UNIT")},
        {QStringLiteral("time-unit"), tr("Text: unit of the t column, s (default), ms or us."), tr("UNIT")},
        {QStringLiteral("prefix"), tr("Text: accept only records starting PREFIX: (e.g. Uni)."), tr("PREFIX")},
        {QStringLiteral("acc-scale"), tr("Text: m/s² per count for integer outputs (replaces --acc-unit)."), tr("X")},
        {QStringLiteral("gyro-scale"), tr("Text: rad/s per count for integer outputs (replaces --gyro-unit)."), tr("X")},
    });
}

QString decoderOptionsDetails()
{
    return tr("Protocols:\n"
              "  mavlink    MAVLink v1/v2 HIGHRES_IMU, SCALED_IMU/2/3, RAW_IMU (the first IMU message seen)\n"
              "  vectornav  VectorNav $VNIMU/$VNYMR/$VNQMR/$VNMAR/$VNACC/$VNGYR and binary 0xFA packets\n"
              "  xsens      Xsens Xbus MTData2 (acceleration, rate of turn, temperature, counter, time)\n"
              "  text       CSV/whitespace lines or label:value lines; a header line (ax_g, gx_dps, t_us, ...)\n"
              "             sets the columns and units, otherwise --columns and the unit options do");
}

io::protocol::Protocol protocolOption(const QCommandLineParser &p)
{
    using namespace io::protocol;
    if (!p.isSet(QStringLiteral("protocol")))
        throw Failure::usage(tr("--protocol is required (%1)").arg(protocolNames().join(QStringLiteral(", "))));
    Protocol protocol;
    if (!parseProtocol(p.value(QStringLiteral("protocol")), &protocol))
        throw Failure::usage(tr("--protocol: unknown protocol '%1' (%2)")
                                 .arg(p.value(QStringLiteral("protocol")), protocolNames().join(QStringLiteral(", "))));
    return protocol;
}

std::unique_ptr<io::protocol::FrameDecoder> decoderFromOptions(const QCommandLineParser &p)
{
    using namespace io::protocol;
    const Protocol protocol = protocolOption(p);
    const auto id = [&](const char *name) {
        bool ok = false;
        const int v = p.value(QLatin1String(name)).toInt(&ok);
        if (!ok || v < 0 || v > 255)
            throw Failure::usage(tr("--%1: '%2' is not an id from 0 to 255").arg(QLatin1String(name), p.value(QLatin1String(name))));
        return v;
    };
    if (protocol == Protocol::MavLink) {
        MavLinkDecoder::Options o;
        if (p.isSet(QStringLiteral("sysid")))
            o.systemId = id("sysid");
        if (p.isSet(QStringLiteral("compid")))
            o.componentId = id("compid");
        return std::make_unique<MavLinkDecoder>(o);
    }
    if (protocol == Protocol::Text) {
        TextLineDecoder::Options o;
        if (p.isSet(QStringLiteral("columns"))) {
            o.columns = p.value(QStringLiteral("columns")).split(QLatin1Char(','));
            for (const auto &c : o.columns) {
                bool known = false;
                TextLineDecoder::roleFromName(c, &known);
                if (!known)
                    throw Failure::usage(tr("--columns: unknown column '%1' (t n ax ay az gx gy gz temp -)").arg(c));
            }
        }
        if (p.isSet(QStringLiteral("acc-unit")) && !TextLineDecoder::parseAccUnit(p.value(QStringLiteral("acc-unit")), &o.accUnit))
            throw Failure::usage(tr("--acc-unit: '%1' is not g or m/s2").arg(p.value(QStringLiteral("acc-unit"))));
        if (p.isSet(QStringLiteral("gyro-unit")) && !TextLineDecoder::parseGyroUnit(p.value(QStringLiteral("gyro-unit")), &o.gyroUnit))
            throw Failure::usage(tr("--gyro-unit: '%1' is not dps or rad/s").arg(p.value(QStringLiteral("gyro-unit"))));
        o.accUnitGiven = p.isSet(QStringLiteral("acc-unit"));
        o.gyroUnitGiven = p.isSet(QStringLiteral("gyro-unit"));
        if (p.isSet(QStringLiteral("time-unit")) && !TextLineDecoder::parseTimeUnit(p.value(QStringLiteral("time-unit")), &o.timeUnit))
            throw Failure::usage(tr("--time-unit: '%1' is not s, ms or us").arg(p.value(QStringLiteral("time-unit"))));
        o.prefix = p.value(QStringLiteral("prefix"));
        for (const auto &[name, target] : {std::pair{"acc-scale", &o.accScale}, std::pair{"gyro-scale", &o.gyroScale}}) {
            if (!p.isSet(QLatin1String(name)))
                continue;
            bool ok = false;
            *target = p.value(QLatin1String(name)).toDouble(&ok);
            if (!ok || !(*target > 0) || !std::isfinite(*target))
                throw Failure::usage(tr("--%1: '%2' is not a positive number").arg(QLatin1String(name), p.value(QLatin1String(name))));
        }
        return std::make_unique<TextLineDecoder>(o);
    }
    return makeDecoder(protocol);
}

} // namespace imulab::cli
