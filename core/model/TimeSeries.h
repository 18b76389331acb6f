#pragma once

#include <vector>

namespace imulab {

/// One channel on its own clock: sample times (s, increasing) and values (SI). A reference
/// accelerometer's record beside a unit's recording.
struct TimeSeries
{
    std::vector<double> t, y;
    [[nodiscard]] std::size_t size() const { return t.size(); }
    [[nodiscard]] bool empty() const { return t.empty(); }
};

} // namespace imulab
