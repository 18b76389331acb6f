#include "model/SampleBlock.h"

#include <cstring>
#include <stdexcept>

namespace imulab {

namespace {
constexpr const char *kNames[kValueChannels] = {"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z", "temp"};
}

const char *valueChannelName(int channel) { return channel >= 0 && channel < kValueChannels ? kNames[channel] : ""; }

int valueChannelIndex(const char *name)
{
    for (int c = 0; c < kValueChannels; ++c)
        if (std::strcmp(name, kNames[c]) == 0)
            return c;
    return -1;
}

void SampleBlock::reserve(std::size_t n, bool withTemperature)
{
    t.reserve(n);
    counter.reserve(n);
    for (auto &c : acc)
        c.reserve(n);
    for (auto &c : gyro)
        c.reserve(n);
    if (withTemperature)
        temp.reserve(n);
}

void SampleBlock::clear()
{
    t.clear();
    counter.clear();
    temp.clear();
    for (auto &c : acc)
        c.clear();
    for (auto &c : gyro)
        c.clear();
}

void SampleBlock::append(const SampleBlock &other)
{
    if (!empty() && !other.empty() && hasTemperature() != other.hasTemperature())
        throw std::invalid_argument("SampleBlock::append: temperature channel mismatch");
    t.insert(t.end(), other.t.begin(), other.t.end());
    counter.insert(counter.end(), other.counter.begin(), other.counter.end());
    temp.insert(temp.end(), other.temp.begin(), other.temp.end());
    for (int i = 0; i < 3; ++i) {
        acc[i].insert(acc[i].end(), other.acc[i].begin(), other.acc[i].end());
        gyro[i].insert(gyro[i].end(), other.gyro[i].begin(), other.gyro[i].end());
    }
}

} // namespace imulab
