// Randomised robustness of every decoder (the in-suite equivalent of a fuzz target): streams of valid
// frames mixed with garbage, bit flips, truncations and random read sizes. Bounded by an iteration
// count, so it is deterministic and takes about a second per protocol. Also exact counters on a
// known stream. Run under -fsanitize=address,undefined for the sanitizer check.
#include "io/protocol/Encoders.h"
#include "io/protocol/FrameDecoder.h"

#include <QTest>

#include <random>

using namespace imulab;
using namespace imulab::io::protocol;

Q_DECLARE_METATYPE(imulab::io::protocol::Protocol)

namespace {
SampleBlock sampleBlock(std::size_t n, std::uint64_t firstCounter = 0)
{
    SampleBlock b;
    for (std::size_t i = 0; i < n; ++i) {
        b.t.push_back(0.01 * double(i + 1));
        for (int k = 0; k < 3; ++k) {
            b.acc[k].push_back(0.1 * k + 0.001 * double(i));
            b.gyro[k].push_back(-0.01 * k);
        }
        b.temp.push_back(25.0);
        b.counter.push_back(firstCounter + i);
    }
    return b;
}

std::string encodeAll(Protocol p, const SampleBlock &b)
{
    auto enc = makeEncoder(p);
    std::string s = enc->preamble();
    for (std::size_t i = 0; i < b.size(); ++i)
        enc->encode(b, i, s);
    return s;
}

void addProtocolRows()
{
    QTest::addColumn<Protocol>("protocol");
    QTest::newRow("mavlink") << Protocol::MavLink;
    QTest::newRow("vectornav") << Protocol::VectorNav;
    QTest::newRow("xsens") << Protocol::Xsens;
    QTest::newRow("text") << Protocol::Text;
}

bool sane(const AcquisitionCounters &c, std::uint64_t fed, std::size_t emitted)
{
    return c.bytes == fed && c.samples == emitted && c.frames >= c.samples && c.discardedBytes <= c.bytes;
}
} // namespace

class TestDecoderFuzz : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void cleanStreamDecodesEverySampleAtAnyReadSize_data() { addProtocolRows(); }
    void cleanStreamDecodesEverySampleAtAnyReadSize()
    {
        QFETCH(Protocol, protocol);
        const SampleBlock in = sampleBlock(500);
        const std::string s = encodeAll(protocol, in);
        std::mt19937 rng(1);
        for (int round = 0; round < 20; ++round) {
            auto d = makeDecoder(protocol);
            SampleBlock out;
            for (std::size_t pos = 0; pos < s.size();) {
                const std::size_t n = std::min<std::size_t>(s.size() - pos, 1 + rng() % 97);
                d->feed(s.data() + pos, n, out);
                pos += n;
            }
            QCOMPARE(out.size(), in.size());
            QCOMPARE(d->counters().missingSamples, std::uint64_t(0));
            QCOMPARE(d->counters().checksumErrors, std::uint64_t(0));
            QCOMPARE(out.counter, in.counter);
        }
    }

    void randomCorruptionNeverCrashesAndCountersStaySane_data() { addProtocolRows(); }
    void randomCorruptionNeverCrashesAndCountersStaySane()
    {
        QFETCH(Protocol, protocol);
        const std::string clean = encodeAll(protocol, sampleBlock(200));
        std::mt19937 rng(42);
        for (int round = 0; round < 2000; ++round) {
            std::string s = clean;
            const int edits = int(rng() % 40);
            for (int e = 0; e < edits; ++e) {
                const std::size_t at = rng() % s.size();
                switch (rng() % 5) {
                case 0: s[at] = char(s[at] ^ (1 << (rng() % 8))); break;                  // bit flip
                case 1: s.insert(at, std::string(1 + rng() % 40, char(rng()))); break;    // garbage burst
                case 2: s.erase(at, 1 + rng() % 30); break;                               // lost bytes
                case 3: s.insert(at, 1, "\xFA\xFD\xFE$\n"[rng() % 5]); break;             // false sync bytes
                default: s[at] = char(rng()); break;
                }
            }
            if (round % 10 == 0) // pure noise
                for (auto &c : s)
                    c = char(rng());
            auto d = makeDecoder(protocol);
            SampleBlock out;
            for (std::size_t pos = 0; pos < s.size();) {
                const std::size_t n = std::min<std::size_t>(s.size() - pos, 1 + rng() % 300);
                d->feed(s.data() + pos, n, out);
                pos += n;
            }
            d->finish(out);
            QVERIFY(sane(d->counters(), s.size(), out.size()));
            QCOMPARE(out.t.size(), out.counter.size());
            QCOMPARE(out.acc[2].size(), out.temp.size());
            QVERIFY(out.size() <= 200 + std::size_t(edits)); // corruption cannot invent many samples
            for (std::size_t i = 1; i < out.counter.size(); ++i)
                QVERIFY(out.counter[i] > out.counter[i - 1]);
        }
    }

    void countersAddUpOnAKnownStream_data() { addProtocolRows(); }
    void countersAddUpOnAKnownStream()
    {
        QFETCH(Protocol, protocol);
        const SampleBlock in = sampleBlock(10);
        auto enc = makeEncoder(protocol);
        std::string s = "\x01\x02\x03\x04\x05\n"; // garbage first (a partial line for text)
        s += enc->preamble();
        std::string one;
        for (std::size_t i = 0; i < in.size(); ++i) {
            one.clear();
            enc->encode(in, i, one);
            if (i == 4) // corrupt the sample's last checksum byte
                one[one.size() - (protocol == Protocol::Text || protocol == Protocol::VectorNav ? 3 : 1)] ^= 0x01;
            s += one;
        }
        auto d = makeDecoder(protocol);
        SampleBlock out;
        d->feed(s.data(), s.size(), out);
        const auto &c = d->counters();
        QCOMPARE(c.bytes, std::uint64_t(s.size()));
        QCOMPARE(c.samples, std::uint64_t(9));
        QCOMPARE(c.checksumErrors, std::uint64_t(1));
        QCOMPARE(c.missingSamples, std::uint64_t(protocol == Protocol::VectorNav ? 0 : 1)); // VN carries no counter
        QVERIFY(c.discardedBytes >= (protocol == Protocol::Text ? 0u : 5u));
    }
};

QTEST_GUILESS_MAIN(TestDecoderFuzz)
#include "tst_decoder_fuzz.moc"
