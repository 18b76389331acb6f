// Xsens MTData2 decoder against every vector of refdata/protocols/xsens_mtdata2_vectors.txt and the
// recorded MTi-G-710 stream (xsens_go_testdata1: 100 frames, golden values), plus framing tests.
#include "ProtocolTestSupport.h"
#include "RefDataTestMain.h"

#include "io/protocol/Encoders.h"
#include "io/protocol/XsensDecoder.h"

#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::io::protocol;
using namespace testsupport;

namespace {
const Factory kMake = [] { return std::make_unique<XsensDecoder>(); };

bool near(double a, double b, double rel = 1e-6) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); }

struct GoldenFrame
{
    long counter = -1;
    std::vector<double> acc, gyro;
};

std::vector<GoldenFrame> readGolden()
{
    std::vector<GoldenFrame> out;
    QFile f(refdata(QStringLiteral("xsens_go_testdata1/output.golden")));
    if (!f.open(QIODevice::ReadOnly))
        return out;
    QString section;
    for (const QByteArray &raw : f.readAll().split('\n')) {
        const QString line = QString::fromUtf8(raw);
        if (!line.startsWith(QLatin1Char(' ')) && line.endsWith(QLatin1Char(':'))) {
            section = line.chopped(1);
            if (section == QLatin1String("PacketCounter"))
                out.push_back({});
            continue;
        }
        if (out.empty() || line.trimmed().isEmpty())
            continue;
        const QString v = line.trimmed();
        if (section == QLatin1String("PacketCounter"))
            out.back().counter = v.toLong();
        else if (section.startsWith(QLatin1String("Acceleration(")))
            out.back().acc.push_back(v.mid(2).toDouble());
        else if (section.startsWith(QLatin1String("RateOfTurn(")))
            out.back().gyro.push_back(v.mid(2).toDouble());
    }
    return out;
}
} // namespace

class TestXsensDecoder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        // Here, so a missing file is one failure naming it, not an empty data table further on.
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("xsens_mtdata2_vectors.txt")));
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("xsens_go_testdata1/output.golden")));
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("xsens_go_testdata1/output.bin")));
    }

    void everyVectorIsAcceptedOrRejectedAsDocumented_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<bool>("accept");
        const auto vectors = readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"));
        QCOMPARE(int(vectors.size()), 14);
        for (const auto &v : vectors)
            QTest::newRow(qPrintable(v.name)) << v.bytes() << v.accept();
    }
    void everyVectorIsAcceptedOrRejectedAsDocumented()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(bool, accept);
        const Result r = decodeAll(kMake, bytes);
        QCOMPARE(r.counters.frames, std::uint64_t(accept ? 1 : 0));
        QCOMPARE(r.counters.checksumErrors, std::uint64_t(accept ? 0 : 1));
        QCOMPARE(r.counters.samples + r.counters.unknownMessages, std::uint64_t(accept ? 1 : 0));
    }

    void fullCaptureDecodesAccelerationRateAndTemperature()
    {
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"))) {
            if (v.name != QLatin1String("xsens_mtdata2_full"))
                continue;
            const Result r = decodeAll(kMake, v.bytes());
            QCOMPARE(r.block.size(), std::size_t(1));
            const auto f = fields(v.keys.value("fields"));
            const auto acc = tuple(f.value("Acceleration")), gyro = tuple(f.value("RateOfTurn"));
            for (int k = 0; k < 3; ++k) {
                QVERIFY(near(r.block.acc[k][0], acc[k]));
                QVERIFY(near(r.block.gyro[k][0], gyro[k]));
            }
            QCOMPARE(r.block.temp[0], 37.625); // exact in float32
            QCOMPARE(r.block.t[0], 20332454 * 1e-4);
            QCOMPARE(r.counters.clippedSamples, std::uint64_t(0));
        }
    }

    void clippingInTheStatusWordIsCounted()
    {
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"))) {
            if (v.name != QLatin1String("xsens_mtdata2_shake_clipping"))
                continue;
            const Result r = decodeAll(kMake, v.bytes());
            QCOMPARE(r.block.size(), std::size_t(1));
            QCOMPARE(r.counters.clippedSamples, std::uint64_t(1));
            QVERIFY(near(r.block.acc[2][0], -71.76024628));
            QVERIFY(near(r.block.gyro[1][0], -10.33340263));
        }
    }

    void allFourNumberFormatsDecode()
    {
        // xsens_mtdata2_number_formats carries Fp12.20, Fp16.32 and Float64 items (no acc/gyro):
        // decode its items with the decoder's number reader and compare with MT Manager's values.
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"))) {
            if (v.name != QLatin1String("xsens_mtdata2_number_formats"))
                continue;
            const QByteArray b = v.bytes();
            const auto *p = reinterpret_cast<const unsigned char *>(b.constData()) + 4;
            const std::size_t n = std::size_t(static_cast<unsigned char>(b[3]));
            std::map<unsigned, std::vector<double>> items;
            for (std::size_t pos = 0; pos + 3 <= n;) {
                const unsigned id = bytes::be16(p + pos);
                const std::size_t sz = p[pos + 2];
                for (std::size_t at = 0; at < sz && id != 0x1020;)
                    at += xsensNumber(p + pos + 3 + at, id & 3u, &items[id].emplace_back());
                pos += 3 + sz;
            }
            const auto f = fields(v.keys.value("fields"));
            const auto check = [&](unsigned id, const QString &key) {
                const auto expect = tuple(f.value(key));
                QCOMPARE(items[id].size(), expect.size());
                for (std::size_t k = 0; k < expect.size(); ++k)
                    QVERIFY2(near(items[id][k], expect[k], 1e-6), qPrintable(key));
            };
            check(0x2031, QStringLiteral("(0x2031)"));
            check(0x8032, QStringLiteral("(0x8032)"));
            check(0xC023, QStringLiteral("(0xC023)"));
            QCOMPARE(items[0x0810].at(0), 27.4375);
        }
        // And the same formats through a whole frame, from our encoder.
        SampleBlock in;
        in.t = {1.5};
        for (int k = 0; k < 3; ++k)
            in.acc[k] = {0.5 * k - 9.75}, in.gyro[k] = {-0.125 * k};
        in.temp = {24.375};
        in.counter = {9};
        for (unsigned precision = 0; precision < 4; ++precision) {
            XsensEncoder enc(precision);
            std::string s;
            enc.encode(in, 0, s);
            XsensDecoder d;
            SampleBlock out;
            d.feed(s.data(), s.size(), out);
            QCOMPARE(out.size(), std::size_t(1));
            for (int k = 0; k < 3; ++k)
                QCOMPARE(out.acc[k][0], in.acc[k][0]); // exactly representable in all four
            QCOMPARE(out.temp[0], 24.375);
            QCOMPARE(out.t[0], 1.5);
        }
    }

    void extendedLengthFramesDecode()
    {
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"))) {
            if (v.name != QLatin1String("xsens_mtdata2_extended_length_synthetic"))
                continue;
            const Result r = decodeAll(kMake, v.bytes());
            QCOMPARE(r.counters.frames, std::uint64_t(1));
            QCOMPARE(r.block.size(), std::size_t(1)); // one packet is one sample (the last item wins)
            QCOMPARE(r.block.t[0], 123456 * 1e-4);
            QCOMPARE(r.block.acc[2][0], double(9.80665f));
        }
        // Our encoder switches to the extended form above 254 bytes.
        const std::string big = XsensEncoder::frame(0x36, std::string(300, '\0'));
        QCOMPARE(static_cast<unsigned char>(big[3]), 0xFFu);
        XsensDecoder d;
        SampleBlock out;
        d.feed(big.data(), big.size(), out);
        QCOMPARE(d.counters().frames, std::uint64_t(1));
    }

    void recordedStreamMatchesTheGoldenValues()
    {
        QFile f(refdata(QStringLiteral("xsens_go_testdata1/output.bin")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bin = f.readAll();
        QCOMPARE(bin.size(), 14337);
        const auto golden = readGolden();
        QCOMPARE(int(golden.size()), 100);
        const Result r = decodeAll(kMake, bin);
        QCOMPARE(r.counters.frames, std::uint64_t(100));
        QCOMPARE(r.counters.checksumErrors, std::uint64_t(0));
        QCOMPARE(r.counters.discardedBytes, std::uint64_t(0));
        QCOMPARE(r.counters.missingSamples, std::uint64_t(0));
        std::size_t s = 0;
        for (const auto &g : golden) {
            if (g.acc.empty() && g.gyro.empty())
                continue;
            QVERIFY(s < r.block.size());
            for (int k = 0; k < 3; ++k) {
                if (!g.acc.empty())
                    QCOMPARE(r.block.acc[k][s], g.acc[k]); // float32 printed in full: exact
                if (!g.gyro.empty())
                    QCOMPARE(r.block.gyro[k][s], g.gyro[k]);
            }
            ++s;
        }
        QCOMPARE(r.block.size(), s);
        QCOMPARE(s, std::size_t(96));
        // Split at every offset of the first 600 bytes (several frames) gives the same samples.
        for (int cut = 0; cut < 600; ++cut)
            QVERIFY(sameSamples(decodeSplit(kMake, bin, cut).block, r.block));
    }

    void everyVectorSplitAtEveryOffsetDecodesTheSame()
    {
        QByteArray all("\xFA\xFF\x36garbage\xFA", 11);
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt")))
            all += v.bytes();
        const Result whole = decodeAll(kMake, all);
        QCOMPARE(whole.counters.frames, std::uint64_t(13));
        for (int cut = 0; cut <= all.size(); ++cut) {
            const Result r = decodeSplit(kMake, all, cut);
            QVERIFY2(sameSamples(r.block, whole.block), qPrintable(QString::number(cut)));
            QCOMPARE(r.counters.frames, whole.counters.frames);
        }
    }

    void everySingleBitFlipIsRejectedAndTheNextFrameStillDecodes()
    {
        for (const auto &v : readVectors(QStringLiteral("xsens_mtdata2_vectors.txt"))) {
            if (!v.accept() || !v.name.startsWith(QLatin1String("xsens_mtdata2")))
                continue;
            const QByteArray good = v.bytes();
            const Result ref = decodeAll(kMake, good);
            for (int bit = 0; bit < good.size() * 8; ++bit) {
                QByteArray bad = good;
                bad[bit / 8] = char(bad[bit / 8] ^ (1 << (bit % 8)));
                // A flipped length can make a shorter prefix sum to zero (1 in 256): then the frame is
                // accepted with fewer items; what must hold is that the good frame after it decodes.
                const Result r = decodeAll(kMake, bad + good + QByteArray(2100, 0));
                const QByteArray why = (v.name + QStringLiteral(" bit %1").arg(bit)).toLatin1();
                QVERIFY2(r.block.size() >= ref.block.size(), why.constData());
                if (!ref.block.empty())
                    QVERIFY2(sameSamples(decodeAll(kMake, good).block, ref.block), why.constData());
                if (!ref.block.empty()) {
                    QCOMPARE(r.block.acc[0].back(), ref.block.acc[0][0]);
                }
                const bool lengthByte = bit / 8 == 3 || (static_cast<unsigned char>(good[3]) == 0xFF && bit / 8 <= 5);
                if (!lengthByte)
                    QVERIFY2(r.block.size() == ref.block.size(), why.constData());
            }
        }
    }

    void aFalseHeaderThatPassesTheSumHidesNoFrame()
    {
        // One garbage header in 256 passes the 8-bit sum. This one claims to end exactly where the third
        // frame starts, with a filler byte chosen so that it does: the two frames inside must survive.
        SampleBlock in;
        for (std::uint64_t c = 0; c < 3; ++c) {
            in.t.push_back(1.0 + 0.01 * double(c));
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(0.5 * k + double(c)), in.gyro[k].push_back(0.0);
            in.counter.push_back(c);
        }
        XsensEncoder enc;
        std::string frames;
        std::size_t twoFrames = 0;
        for (std::size_t i = 0; i < in.size(); ++i) {
            enc.encode(in, i, frames);
            if (i == 1)
                twoFrames = frames.size();
        }
        const Result want = decodeAll(kMake, QByteArray::fromStdString(frames));
        QCOMPARE(want.block.size(), in.size());
        for (const unsigned mid : {0x30u, XsensDecoder::kMtData2}) { // GoToConfig; MTData2 whose items do not fit
            // FA FF MID LEN filler | frame | frame, the second frame's last byte as its checksum: LEN =
            // 1 filler byte + the two frames - that byte.
            std::string header("\xFA\xFF", 2);
            header.push_back(char(mid));
            header.push_back(char(twoFrames));
            // The sum runs over BID..CS: FF, MID, LEN, the filler and each inner frame's preamble (the
            // rest of a frame sums to 0).
            const unsigned sum = 0xFF + mid + static_cast<unsigned char>(header[3]) + 2 * 0xFA;
            header.push_back(char((0x100 - (sum & 0xFF)) & 0xFF));
            const std::string all = header + frames;
            const Result r = decodeAll(kMake, QByteArray::fromStdString(all));
            QVERIFY2(sameSamples(r.block, want.block), qPrintable(QString::number(mid, 16)));
            QCOMPARE(r.counters.unknownMessages + r.counters.malformed, std::uint64_t(0));
            QCOMPARE(r.counters.discardedBytes, std::uint64_t(header.size()));
        }
        // A real frame of another MID, followed by a frame, is still a frame.
        const Result ack = decodeAll(kMake, QByteArray::fromStdString(XsensEncoder::frame(0x31, {}) + frames));
        QVERIFY(sameSamples(ack.block, want.block));
        QCOMPARE(ack.counters.unknownMessages, std::uint64_t(1));
    }

    void theLastFramesOfAStreamAreDecodedAtItsEnd()
    {
        SampleBlock in;
        for (std::uint64_t c = 0; c < 2; ++c) {
            in.t.push_back(0.01 * double(c + 1));
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(1.0 + k), in.gyro[k].push_back(0.0);
            in.counter.push_back(c);
        }
        XsensEncoder enc;
        std::string frames;
        for (std::size_t i = 0; i < in.size(); ++i)
            enc.encode(in, i, frames);
        // A false header with an extended length of 2000 bytes before the last two frames.
        const std::string all = std::string("\xFA\xFF\x36\xFF\x07\xD0", 6) + frames;
        XsensDecoder d;
        SampleBlock out;
        d.feed(all.data(), all.size(), out);
        QCOMPARE(out.size(), std::size_t(0)); // still waiting for the claimed 2000 bytes
        d.finish(out);
        QCOMPARE(out.size(), std::size_t(2));
        QVERIFY(sameSamples(out, decodeAll(kMake, QByteArray::fromStdString(frames)).block));
        QCOMPARE(d.counters().discardedBytes, std::uint64_t(6));
    }

    void packetCounterGapsCountMissingSamples()
    {
        XsensEncoder enc;
        SampleBlock in;
        for (std::uint64_t c : {65533, 65534, 65535, 65536, 65540}) { // wraps, then 3 lost
            in.t.push_back(double(c) * 1e-3);
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(1), in.gyro[k].push_back(0);
            in.counter.push_back(c);
        }
        std::string s;
        for (std::size_t i = 0; i < in.size(); ++i)
            enc.encode(in, i, s);
        XsensDecoder d;
        SampleBlock out;
        d.feed(s.data(), s.size(), out);
        QCOMPARE(out.size(), std::size_t(5));
        QCOMPARE(d.counters().missingSamples, std::uint64_t(3));
        QCOMPARE(out.counter, (std::vector<std::uint64_t>{0, 1, 2, 3, 7}));
    }
};

IMULAB_REFDATA_TEST_MAIN(TestXsensDecoder)
#include "tst_xsensdecoder.moc"
