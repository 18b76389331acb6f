// Decoder throughput per protocol: MB/s and frames/s over a stream of encoded virtual-IMU samples fed
// in 4 KiB reads (what a serial read delivers), best of five runs. Target ≥ 50 MB/s (40× a 12 Mbaud link).
// "mavlink v2 + unknown" interleaves messages we cannot check and line noise, as an autopilot link does.
// Run: build/tests/bench/bench_decoders [megabytes-per-protocol]
#include "io/protocol/Encoders.h"
#include "io/protocol/FrameDecoder.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace imulab;
using namespace imulab::io::protocol;

namespace {
/// What an autopilot sends: each HIGHRES_IMU followed by a message we do not decode (ATTITUDE, id 30,
/// whose CRC we cannot check), and every 50 samples a 20-byte burst of line noise holding magic bytes.
class AutopilotEncoder : public FrameEncoder
{
public:
    void encode(const SampleBlock &b, std::size_t i, std::string &out) override
    {
        m_imu.encode(b, i, out);
        std::string attitude(28, '\0');
        for (std::size_t k = 0; k < attitude.size(); ++k)
            attitude[k] = char((i * 31 + k * 7) & 0xFF);
        out += MavLinkEncoder::frame(true, unsigned(i), 1, 1, 30, 39, attitude);
        if (i % 50 == 0)
            out += std::string("\x13\xFD\x40\x00\x00\x07\x01\x01\x21\x43\x65\xFE\x10\x20\x30\xFD\xFF\x00\x55\xAA", 20);
    }

private:
    MavLinkEncoder m_imu{true};
};
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const double megabytes = argc > 1 ? std::atof(argv[1]) : 64.0;
    struct Case
    {
        const char *name;
        Protocol protocol;
        std::unique_ptr<FrameEncoder> encoder;
    };
    Case cases[] = {
        {"mavlink v2 HIGHRES_IMU", Protocol::MavLink, std::make_unique<MavLinkEncoder>(true)},
        {"mavlink v1 HIGHRES_IMU", Protocol::MavLink, std::make_unique<MavLinkEncoder>(false)},
        {"mavlink v2 + unknown", Protocol::MavLink, std::make_unique<AutopilotEncoder>()},
        {"vectornav binary", Protocol::VectorNav, std::make_unique<VectorNavEncoder>(VectorNavEncoder::Form::Binary)},
        {"vectornav ascii $VNIMU", Protocol::VectorNav, std::make_unique<VectorNavEncoder>(VectorNavEncoder::Form::AsciiXor)},
        {"xsens MTData2 float32", Protocol::Xsens, std::make_unique<XsensEncoder>(0)},
        {"text csv + *HH", Protocol::Text, std::make_unique<TextLineEncoder>(true)},
    };
    auto model = *sim::preset(QStringLiteral("consumer"));
    model.sampleRate = 1000;
    for (auto &c : cases) {
        // One second of samples, encoded once, repeated up to the target size.
        sim::VirtualImu imu(model, sim::Environment::torino(), 1);
        const SampleBlock b = imu.generate(1000);
        std::string unit = c.encoder->preamble();
        for (std::size_t i = 0; i < b.size(); ++i)
            c.encoder->encode(b, i, unit);
        std::string stream;
        const auto target = std::size_t(megabytes * 1e6);
        while (stream.size() < target)
            stream += unit;
        double best = 1e30;
        std::uint64_t frames = 0;
        for (int run = 0; run < 5; ++run) {
            auto d = makeDecoder(c.protocol);
            SampleBlock out;
            out.reserve(4096, true);
            const auto t0 = std::chrono::steady_clock::now();
            for (std::size_t pos = 0; pos < stream.size(); pos += 4096) {
                out.clear(); // a source hands each read's samples on
                d->feed(stream.data() + pos, std::min<std::size_t>(4096, stream.size() - pos), out);
            }
            const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            best = std::min(best, dt);
            frames = d->counters().frames;
        }
        std::printf("%-24s %7.1f MB  %8.1f MB/s  %10.3e frames/s  (%llu frames)\n", c.name, stream.size() / 1e6,
                    stream.size() / 1e6 / best, double(frames) / best, static_cast<unsigned long long>(frames));
    }
    return 0;
}
