#include "store/Entities.h"

#include <QStringList>

namespace imulab::store {

std::vector<Step> Session::paperSteps()
{
    const StepKind kinds[] = {StepKind::SixPosition,      StepKind::StaticAllan,      StepKind::SignalTests,
                              StepKind::Vibration,        StepKind::SixPositionAfter, StepKind::StaticAllanAfter,
                              StepKind::SignalTestsAfter, StepKind::Comparison};
    std::vector<Step> steps;
    int position = 1;
    for (const StepKind k : kinds) {
        Step s;
        s.position = position++;
        s.kind = k;
        steps.push_back(s);
    }
    return steps;
}

std::vector<Channel> Recording::standardChannels(bool withTemperature)
{
    return channelsFor(kMotionChannels | (withTemperature ? kTemperatureChannel : 0u));
}

std::vector<Channel> Recording::channelsFor(ChannelMask mask)
{
    std::vector<Channel> c = {{QStringLiteral("t"), QStringLiteral("s")}};
    for (int k = 0; k < kValueChannels; ++k)
        if (mask & valueChannelBit(k))
            c.push_back({QLatin1String(valueChannelName(k)),
                         k < 3 ? QStringLiteral("m/s^2") : k < 6 ? QStringLiteral("rad/s") : QStringLiteral("degC")});
    return c;
}

SourceKind Recording::sourceKindOf(QStringView deviceKind)
{
    if (deviceKind == QLatin1String("serial"))
        return SourceKind::Serial;
    if (deviceKind == QLatin1String("replay") || deviceKind == QLatin1String("capture"))
        return SourceKind::Import;
    return SourceKind::Virtual;
}

ChannelMask Recording::valueChannels() const
{
    if (channels.empty())
        return kMotionChannels | (hasTemperature ? kTemperatureChannel : 0u);
    ChannelMask m = 0;
    for (const auto &c : channels) {
        const int k = valueChannelIndex(c.name.toLatin1().constData());
        if (k >= 0)
            m |= valueChannelBit(k);
    }
    return m;
}

QString Recording::channelList() const
{
    QStringList names;
    const ChannelMask m = valueChannels();
    for (int k = 0; k < kValueChannels; ++k)
        if (m & valueChannelBit(k))
            names << QLatin1String(valueChannelName(k));
    return names.join(QStringLiteral(", "));
}

} // namespace imulab::store
