// libFuzzer target for every protocol decoder (clang: configure with -DIMULAB_FUZZ=ON and a clang
// compiler, then run build/tests/fuzz_decoders -max_total_time=60). The first input byte picks the
// decoder and a read-size pattern; the rest is fed in those pieces, then finish(). The suite's tst_decoder_fuzz is the
// always-on randomised equivalent.
#include "io/protocol/FrameDecoder.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

using namespace imulab;
using namespace imulab::io::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const Protocol protocols[] = {Protocol::MavLink, Protocol::VectorNav, Protocol::Xsens, Protocol::Text};
    auto d = makeDecoder(protocols[data[0] & 3]);
    const std::size_t step = 1 + (data[0] >> 2); // 1..64-byte reads
    SampleBlock out;
    std::size_t fed = 0;
    for (std::size_t pos = 1; pos < size; pos += step) {
        const std::size_t n = pos + step <= size ? step : size - pos;
        d->feed(reinterpret_cast<const char *>(data + pos), n, out);
        fed += n;
    }
    d->finish(out);
    const auto &c = d->counters();
    if (c.bytes != fed || c.samples != out.size() || c.frames < c.samples || c.discardedBytes > c.bytes ||
        out.t.size() != out.counter.size() || out.temp.size() != out.t.size())
        std::abort(); // a counter that does not add up is a bug, like a crash
    return 0;
}
