#pragma once

#include "model/TimeSeries.h"
#include "sim/VirtualImu.h"

#include <cstdint>
#include <vector>

namespace imulab::sim {

/// The reference accelerometer mounted beside the unit on the shaker (paper §5.3): a piezoelectric
/// one, so no gravity and no front end in the band of the tests, on its own clock (1 kHz, as a
/// DAQ), with 0.5 mg rms of white noise. It reads the motions along `axis`, in m/s²: `seconds` of
/// it from `t0` (s, the unit's clock) at `rateHz`, deterministic per seed.
TimeSeries readReference(const std::vector<SineMotion> &motion, int axis, double t0, double seconds, std::uint64_t seed,
                         double rateHz = 1000, double noiseG = 0.5e-3);

} // namespace imulab::sim
