#include "store/Entities.h"

#include <QStringList>

namespace imulab::store {

std::vector<Step> Session::paperSteps()
{
    const char *kinds[] = {"six_position",       "static_allan",       "signal_tests",       "vibration",
                           "six_position_after", "static_allan_after", "signal_tests_after", "comparison"};
    std::vector<Step> steps;
    int position = 1;
    for (const char *k : kinds) {
        Step s;
        s.position = position++;
        s.kind = QLatin1String(k);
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
