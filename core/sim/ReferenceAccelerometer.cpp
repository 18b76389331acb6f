#include "sim/ReferenceAccelerometer.h"

#include "units/Units.h"

#include <cmath>
#include <random>

namespace imulab::sim {

TimeSeries readReference(const std::vector<SineMotion> &motion, int axis, double t0, double seconds, std::uint64_t seed,
                         double rateHz, double noiseG)
{
    std::mt19937_64 gen(seed ^ 0x5eedULL);
    std::normal_distribution<double> noise(0, noiseG * units::kStandardGravity);
    TimeSeries r;
    const auto n = static_cast<std::size_t>(std::llround(seconds * rateHz));
    r.t.reserve(n);
    r.y.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = t0 + double(i) / rateHz;
        double a = 0;
        for (const auto &m : motion)
            if (m.axis == axis)
                a += m.amplitude * std::sin(m.phaseAt(t));
        r.t.push_back(t);
        r.y.push_back(a + noise(gen));
    }
    return r;
}

} // namespace imulab::sim
