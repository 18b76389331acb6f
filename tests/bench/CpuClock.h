#pragma once
// CPU time for the benchmarks' shares: of this process (CLOCK_PROCESS_CPUTIME_ID) or this thread.

#include <ctime>

namespace imulab::bench {

inline double cpuSeconds(clockid_t id = CLOCK_PROCESS_CPUTIME_ID)
{
    timespec ts{};
    clock_gettime(id, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

} // namespace imulab::bench
