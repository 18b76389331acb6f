// MAVLink decoder against every vector of refdata/protocols/mavlink_vectors.txt, plus framing:
// split at every offset, every single-bit flip, sequence gaps, filters, signed and truncated frames.
#include "ProtocolTestSupport.h"
#include "RefDataTestMain.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/Encoders.h"
#include "io/protocol/MavLinkDecoder.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imulab;
using namespace imulab::io::protocol;
using namespace testsupport;

namespace {
const Factory kMake = [] { return std::make_unique<MavLinkDecoder>(); };
double f32(double v) { return double(float(v)); }

SampleBlock imuSamples(std::size_t n)
{
    SampleBlock b;
    for (std::size_t i = 0; i < n; ++i) {
        b.t.push_back(1.0 + 1e-3 * double(i));
        for (int k = 0; k < 3; ++k) {
            b.acc[k].push_back(0.5 * k + 1e-4 * double(i));
            b.gyro[k].push_back(-0.01 * k);
        }
        b.temp.push_back(25.0);
        b.counter.push_back(i);
    }
    return b;
}
} // namespace

class TestMavLinkDecoder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        // Here, so a missing file is one failure naming it, not an empty data table further on.
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("mavlink_vectors.txt")));
    }

    void crcCheckValueIsTheDocumentedOne()
    {
        const QByteArray s("123456789");
        QCOMPARE(checksum::mcrf4xx(reinterpret_cast<const unsigned char *>(s.constData()), 9), std::uint16_t(0x6F91));
    }

    void crcExtraValuesFollowFromTheFieldLists()
    {
        // mavparse's rule (PROTOCOLS.md §1): "NAME ", then "type name " per non-extension field in wire order.
        const auto extra = [](const QByteArray &name, const QList<QByteArray> &fields) {
            QByteArray text = name + ' ';
            for (const auto &f : fields)
                text += f + ' ';
            const auto crc = checksum::mcrf4xx(reinterpret_cast<const unsigned char *>(text.constData()), std::size_t(text.size()));
            return unsigned((crc & 0xFF) ^ (crc >> 8));
        };
        QList<QByteArray> scaled{"uint32_t time_boot_ms"};
        for (const char *n : {"xacc", "yacc", "zacc", "xgyro", "ygyro", "zgyro", "xmag", "ymag", "zmag"})
            scaled << QByteArray("int16_t ") + n;
        const QList<QByteArray> heartbeat{"uint32_t custom_mode", "uint8_t type", "uint8_t autopilot", "uint8_t base_mode",
                                          "uint8_t system_status", "uint8_t mavlink_version"};
        const std::pair<unsigned, unsigned> expected[] = {
            {MavLinkDecoder::kScaledImu, extra("SCALED_IMU", scaled)},
            {MavLinkDecoder::kScaledImu2, extra("SCALED_IMU2", scaled)},
            {MavLinkDecoder::kScaledImu3, extra("SCALED_IMU3", scaled)},
            {MavLinkDecoder::kHeartbeat, extra("HEARTBEAT", heartbeat)},
        };
        for (const auto &[id, value] : expected) {
            unsigned char crcExtra = 0;
            unsigned maxLen = 0;
            QVERIFY(MavLinkDecoder::messageInfo(id, &crcExtra, &maxLen));
            QCOMPARE(unsigned(crcExtra), value);
        }
        QCOMPARE(extra("SCALED_IMU", scaled), 170u); // the documented value, so the rule itself is right
    }

    void everyVectorIsAcceptedOrRejectedAsDocumented_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<bool>("accept");
        const auto vectors = readVectors(QStringLiteral("mavlink_vectors.txt"));
        QCOMPARE(int(vectors.size()), 10);
        for (const auto &v : vectors)
            QTest::newRow(qPrintable(v.name)) << v.bytes() << v.accept();
    }
    void everyVectorIsAcceptedOrRejectedAsDocumented()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(bool, accept);
        const Result r = decodeAll(kMake, bytes);
        QCOMPARE(r.block.size(), std::size_t(accept ? 1 : 0));
        QCOMPARE(r.counters.frames, std::uint64_t(accept ? 1 : 0));
        QCOMPARE(r.counters.checksumErrors, std::uint64_t(accept ? 0 : 1));
        QCOMPARE(r.counters.bytes, std::uint64_t(bytes.size()));
    }

    void acceptVectorsDecodeToTheDocumentedValues_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("fields");
        QTest::addColumn<int>("msgid");
        for (const auto &v : readVectors(QStringLiteral("mavlink_vectors.txt")))
            if (v.accept())
                QTest::newRow(qPrintable(v.name)) << v.bytes() << v.keys.value("fields") << v.keys.value("msgid").toInt();
    }
    void acceptVectorsDecodeToTheDocumentedValues()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, fields);
        QFETCH(int, msgid);
        const Result r = decodeAll(kMake, bytes);
        QCOMPARE(r.block.size(), std::size_t(1));
        const auto f = testsupport::fields(fields);
        const char *acc[] = {"xacc", "yacc", "zacc"}, *gyro[] = {"xgyro", "ygyro", "zgyro"};
        for (int k = 0; k < 3; ++k) {
            const double a = f.value(acc[k]).toDouble(), g = f.value(gyro[k]).toDouble();
            if (msgid == 105) { // float32 SI on the wire
                QCOMPARE(r.block.acc[k][0], f32(a));
                QCOMPARE(r.block.gyro[k][0], f32(g));
            } else if (msgid == 26) { // mG and mrad/s
                QCOMPARE(r.block.acc[k][0], a * 1e-3 * 9.80665);
                QCOMPARE(r.block.gyro[k][0], g * 1e-3);
            } else { // RAW_IMU with the default 1 mg / 1 mrad/s per count
                QCOMPARE(r.block.acc[k][0], a * (1e-3 * 9.80665));
                QCOMPARE(r.block.gyro[k][0], g * 1e-3);
            }
        }
        if (msgid == 26) {
            QCOMPARE(r.block.t[0], f.value("time_boot_ms").toDouble() * 1e-3);
        } else {
            QCOMPARE(r.block.t[0], double(f.value("time_usec").toULongLong()) * 1e-6);
        }
        if (msgid == 105)
            QCOMPARE(r.block.temp[0], f32(f.value("temperature").toDouble()));
        else if (f.contains("temperature") && bytes.at(0) == char(0xFD))
            QCOMPARE(r.block.temp[0], f.value("temperature").toDouble() * 0.01);
        else
            QVERIFY(std::isnan(r.block.temp[0])); // v1 never carries the extension
    }

    void everyVectorSplitAtEveryOffsetDecodesTheSame()
    {
        for (const auto &v : readVectors(QStringLiteral("mavlink_vectors.txt"))) {
            const QByteArray b = QByteArray("\x00\xFD\x13garbage", 10) + v.bytes() + v.bytes();
            const Result whole = decodeAll(kMake, b);
            for (int cut = 0; cut <= b.size(); ++cut) {
                const Result r = decodeSplit(kMake, b, cut);
                QVERIFY2(sameSamples(r.block, whole.block), qPrintable(v.name + QString::number(cut)));
                QCOMPARE(r.counters.frames, whole.counters.frames);
            }
            QCOMPARE(whole.block.size(), std::size_t(v.accept() ? 2 : 0));
        }
    }

    void everySingleBitFlipIsRejectedAndTheNextFrameStillDecodes()
    {
        for (const auto &v : readVectors(QStringLiteral("mavlink_vectors.txt"))) {
            if (!v.accept())
                continue;
            const QByteArray good = v.bytes();
            const Result ref = decodeAll(kMake, good);
            for (int bit = 0; bit < good.size() * 8; ++bit) {
                QByteArray bad = good;
                bad[bit / 8] = char(bad[bit / 8] ^ (1 << (bit % 8)));
                // Zero padding lets a false magic inside the corrupted frame claim its full length and fail.
                const Result r = decodeAll(kMake, bad + good + QByteArray(300, '\0'));
                QVERIFY2(r.block.size() == 1, qPrintable(v.name + QStringLiteral(" bit %1").arg(bit)));
                QCOMPARE(r.block.acc[2][0], ref.block.acc[2][0]);
                QCOMPARE(r.block.t[0], ref.block.t[0]);
            }
        }
    }

    void sequenceGapsCountMissingSamplesAndAdvanceTheCounter()
    {
        MavLinkEncoder enc(true, 1, 200);
        SampleBlock in;
        for (std::uint64_t c : {0, 1, 2, 5, 6, 300}) { // 300 mod 256 = 44: a gap of 37 seen through the 8-bit seq
            in.t.push_back(double(c) * 0.01);
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(1.0 + k), in.gyro[k].push_back(0.1 * k);
            in.counter.push_back(c);
        }
        std::string bytes;
        for (std::size_t i = 0; i < in.size(); ++i)
            enc.encode(in, i, bytes);
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(bytes.data(), bytes.size(), out);
        QCOMPARE(out.size(), std::size_t(6));
        QCOMPARE(d.counters().missingSamples, std::uint64_t(2 + 37));
        QCOMPARE(out.counter, (std::vector<std::uint64_t>{0, 1, 2, 5, 6, 44}));
    }

    void heartbeatsDoNotCountAsGapsOrSamples()
    {
        MavLinkEncoder enc;
        SampleBlock in;
        for (std::uint64_t c = 0; c < 5; ++c) {
            in.t.push_back(double(c));
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(0), in.gyro[k].push_back(0);
            in.counter.push_back(c);
        }
        std::string bytes;
        for (std::size_t i = 0; i < in.size(); ++i) {
            enc.encode(in, i, bytes);
            enc.keepAlive(bytes);
        }
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(bytes.data(), bytes.size(), out);
        QCOMPARE(out.size(), std::size_t(5));
        QCOMPARE(d.counters().missingSamples, std::uint64_t(0));
        QCOMPARE(d.counters().frames, std::uint64_t(10));
    }

    void signedFramesAreSkippedOverTheirSignature()
    {
        std::string payload(24, '\0');
        payload[4] = 0x10; // xacc = 16 mG
        const std::string s = MavLinkEncoder::frame(true, 0, 1, 1, 26, 170, payload, true, true);
        const std::string plain = MavLinkEncoder::frame(true, 1, 1, 1, 26, 170, payload);
        MavLinkDecoder d;
        SampleBlock out;
        d.feed((s + plain).data(), s.size() + plain.size(), out);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(d.counters().discardedBytes, std::uint64_t(0)); // the signature was not scanned as garbage
        QCOMPARE(out.acc[0][0], 16e-3 * 9.80665);
    }

    void systemAndComponentFiltersDropOtherSenders()
    {
        std::string payload(24, '\0');
        const std::string a = MavLinkEncoder::frame(true, 0, 1, 200, 26, 170, payload);
        const std::string b = MavLinkEncoder::frame(true, 0, 2, 200, 26, 170, payload);
        const std::string c = MavLinkEncoder::frame(true, 1, 1, 1, 26, 170, payload);
        MavLinkDecoder::Options o;
        o.systemId = 1;
        o.componentId = 200;
        MavLinkDecoder d(o);
        SampleBlock out;
        const std::string all = a + b + c;
        d.feed(all.data(), all.size(), out);
        QCOMPARE(out.size(), std::size_t(1));
        QCOMPARE(d.counters().filtered, std::uint64_t(2));
    }

    void onlyTheFirstImuMessageTypeIsDecoded()
    {
        const std::string scaled = MavLinkEncoder::frame(true, 0, 1, 1, 26, 170, std::string(24, '\1'));
        const std::string raw = MavLinkEncoder::frame(true, 1, 1, 1, 27, 144, std::string(29, '\1'));
        const std::string all = scaled + raw + scaled;
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(all.data(), all.size(), out);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(d.lockedMessageId(), 26u);
        QCOMPARE(d.counters().filtered, std::uint64_t(1));
    }

    void unknownMessagesAreCountedAndSkipped()
    {
        const std::string unknown = MavLinkEncoder::frame(true, 0, 1, 1, 33, 104, std::string(28, '\2'));
        const std::string scaled = MavLinkEncoder::frame(true, 1, 1, 1, 26, 170, std::string(24, '\1'));
        // An unknown frame whose payload holds a false magic (0xFD): skipped whole, not scanned.
        std::string payload(28, '\2');
        payload[5] = char(0xFD);
        const std::string tricky = MavLinkEncoder::frame(true, 2, 1, 1, 30, 39, payload);
        const std::string all = unknown + scaled + tricky + scaled;
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(all.data(), all.size(), out);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(d.counters().unknownMessages, std::uint64_t(2));
        QCOMPARE(d.counters().discardedBytes, std::uint64_t(0));
        QCOMPARE(d.counters().checksumErrors, std::uint64_t(0));
    }

    void aFalseHeaderOfAnUnknownIdHidesNoFrame()
    {
        // The issue's case: garbage holding a false magic, a large length and an id we cannot check,
        // whose claimed frame ends exactly on a magic byte: the start of a frame, or a 0xFD inside one.
        SampleBlock in = imuSamples(4);
        in.t[1] = 253e-6; // time_usec 253: the second frame's first payload byte is 0xFD
        MavLinkEncoder enc;
        std::string frames;
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < in.size(); ++i) {
            starts.push_back(frames.size());
            enc.encode(in, i, frames);
        }
        QCOMPARE(static_cast<unsigned char>(frames[starts[1] + 10]), 0xFDu);
        const SampleBlock want = decodeAll(kMake, QByteArray::fromStdString(frames)).block;
        QCOMPARE(want.size(), in.size());
        const std::string filler("\x13\x37\x00\x42\x99", 5);
        for (const bool v2 : {true, false}) {
            for (const std::size_t landOn : {starts[2], starts[1] + 10, starts[3]}) {
                const std::size_t len = filler.size() + landOn - 2; // header + len + CRC = header + filler + landOn
                QVERIFY(len <= 255);
                std::string header = v2 ? std::string("\xFD\x00\x00\x00\x07\x01\x01\xDE\xBC\x0A", 10)
                                        : std::string("\xFE\x00\x07\x01\x01\xC8", 6); // ids 0x0ABCDE, 200: unknown
                header[1] = char(len);
                const std::string all = header + filler + frames;
                MavLinkDecoder d;
                SampleBlock out;
                d.feed(all.data(), all.size(), out);
                const QByteArray why = QByteArray(v2 ? "v2" : "v1") + " landing at " + QByteArray::number(qulonglong(landOn));
                QVERIFY2(sameSamples(out, want), why.constData()); // without waiting for the end of the stream
                QCOMPARE(d.counters().unknownMessages, std::uint64_t(0));
                QCOMPARE(d.counters().discardedBytes, std::uint64_t(all.size() - frames.size()));
            }
        }
        // A real message of an unknown id, followed by a frame, is still skipped whole.
        const std::string attitude = MavLinkEncoder::frame(true, 9, 1, 1, 30, 39, std::string(28, '\xFD'));
        const Result r = decodeAll(kMake, QByteArray::fromStdString(attitude + frames));
        QVERIFY(sameSamples(r.block, want));
        QCOMPARE(r.counters.unknownMessages, std::uint64_t(1));
        QCOMPARE(r.counters.discardedBytes, std::uint64_t(0));
    }

    void framesHeldBackByAFalseHeaderAreDecodedAtTheEndOfTheStream_data()
    {
        QTest::addColumn<QByteArray>("head");
        QTest::addColumn<QByteArray>("tail");
        QTest::addColumn<int>("samples");
        const SampleBlock in = imuSamples(2);
        MavLinkEncoder enc;
        std::string highres;
        for (std::size_t i = 0; i < in.size(); ++i)
            enc.encode(in, i, highres);
        std::string scaled;
        for (unsigned seq = 0; seq < 2; ++seq) {
            std::string payload(22, '\0');
            payload[4] = char(0x10 + seq); // xacc
            scaled += MavLinkEncoder::frame(false, seq, 1, 1, MavLinkDecoder::kScaledImu, 170, payload);
        }
        // An id we cannot check with the largest length, then two frames: 267 bytes claimed, 158 there.
        QTest::newRow("unknown id") << QByteArray("\xFD\xFF\x00\x00\x07\x01\x01\xDE\xBC\x0A", 10)
                                    << QByteArray::fromStdString(highres) << 2;
        // The header of a cut HIGHRES_IMU frame (63 bytes claimed, 75 with header and CRC), then two
        // 30-byte SCALED_IMU frames: 70 bytes there.
        QTest::newRow("cut frame") << QByteArray("\xFD\x3F\x00\x00\x07\x01\x01\x69\x00\x00", 10)
                                   << QByteArray::fromStdString(scaled) << 2;
    }
    void framesHeldBackByAFalseHeaderAreDecodedAtTheEndOfTheStream()
    {
        QFETCH(QByteArray, head);
        QFETCH(QByteArray, tail);
        QFETCH(int, samples);
        const QByteArray all = head + tail;
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(all.constData(), std::size_t(all.size()), out);
        QCOMPARE(out.size(), std::size_t(0)); // the header's claimed frame is not complete yet
        d.finish(out);
        QCOMPARE(out.size(), std::size_t(samples));
        QVERIFY(sameSamples(out, decodeAll(kMake, tail).block));
        QCOMPARE(d.counters().discardedBytes, std::uint64_t(head.size()));
        // The stream may go on after finish(), as a new stretch: nothing was left behind.
        d.feed(tail.constData(), std::size_t(tail.size()), out);
        QCOMPARE(out.size(), std::size_t(2 * samples));
    }

    void aSignedFrameCutInItsSignatureAtTheEndStillDecodes()
    {
        std::string payload(24, '\0');
        payload[4] = 0x10;
        const std::string s = MavLinkEncoder::frame(true, 0, 1, 1, 26, 170, payload, true, true);
        MavLinkDecoder d;
        SampleBlock out;
        d.feed(s.data(), s.size() - 5, out); // its CRC is there, 5 of the 13 signature bytes are not
        QCOMPARE(out.size(), std::size_t(0));
        d.finish(out);
        QCOMPARE(out.size(), std::size_t(1));
        QCOMPARE(out.acc[0][0], 16e-3 * 9.80665);
    }

    void theIssuesStreamLosesNoSample()
    {
        // 20 s of HIGHRES_IMU at 1 kHz with 1 % corrupted frames, 2 % random garbage bursts of 1-40
        // bytes and a HEARTBEAT a second, fed in 4 KiB reads: every intact frame is decoded. Before the
        // rule, the decoder lost 1 to 4 samples in four of these eight streams (seeds 2, 4, 5, 8).
        const std::size_t n = 20000;
        const SampleBlock in = imuSamples(n);
        for (unsigned seed = 1; seed <= 8; ++seed) {
            std::mt19937 rng(seed);
            MavLinkEncoder enc;
            std::string all;
            std::vector<double> want; // acc x of every intact frame
            for (std::size_t i = 0; i < n; ++i) {
                if (rng() % 100 < 2)
                    for (std::size_t k = 1 + rng() % 40; k > 0; --k)
                        all.push_back(char(rng()));
                std::string f;
                enc.encode(in, i, f);
                if (rng() % 100 < 1)
                    f[rng() % f.size()] ^= char(1 + rng() % 255);
                else
                    want.push_back(f32(in.acc[0][i]));
                all += f;
                if (i % 1000 == 999)
                    enc.keepAlive(all);
            }
            MavLinkDecoder d;
            SampleBlock out;
            for (std::size_t pos = 0; pos < all.size(); pos += 4096)
                d.feed(all.data() + pos, std::min<std::size_t>(4096, all.size() - pos), out);
            d.finish(out);
            QVERIFY2(out.acc[0] == want, qPrintable(QStringLiteral("seed %1: %2 of %3 samples").arg(seed).arg(out.size()).arg(want.size())));
        }
    }

    void ourEncoderMatchesTheTruncatedReferenceFrame()
    {
        // mavlink2_highres_imu_rest_truncated, rebuilt from its documented fields with our encoder's framing.
        std::string p;
        const auto le = [&](std::uint64_t v, int n) { for (int k = 0; k < n; ++k) p.push_back(char((v >> (8 * k)) & 0xFF)); };
        le(1234567890, 8);
        for (float f : {0.0f, 0.0f, -9.80665f, 0.001f, -0.002f, 0.0005f, 0.2f, 0.0f, 0.4f, 1013.25f, 0.0f, 0.0f, 25.0f})
            le(bytes::bitsOf(f), 4);
        le(0x1FFF, 2);
        p.push_back(0);
        const std::string f = MavLinkEncoder::frame(true, 3, 1, 1, 105, 93, p);
        for (const auto &v : readVectors(QStringLiteral("mavlink_vectors.txt")))
            if (v.name == QLatin1String("mavlink2_highres_imu_rest_truncated"))
                QCOMPARE(QByteArray(f.data(), int(f.size())), v.bytes());
    }
};

IMULAB_REFDATA_TEST_MAIN(TestMavLinkDecoder)
#include "tst_mavlinkdecoder.moc"
