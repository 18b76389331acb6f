// VectorNav decoder against every vector of refdata/protocols/vectornav_vectors.txt (ASCII with XOR and
// CRC-16, binary), plus framing: split at every offset, bit flips, interleaved ASCII and binary.
#include "ProtocolTestSupport.h"
#include "RefDataTestMain.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/Encoders.h"
#include "io/protocol/VectorNavDecoder.h"

#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::io::protocol;
using namespace testsupport;

namespace {
const Factory kMake = [] { return std::make_unique<VectorNavDecoder>(); };
double f32(double v) { return double(float(v)); }
bool isImuSentence(const Vector &v)
{
    const QString l = v.keys.value("line");
    return l.startsWith("$VNIMU") || l.startsWith("$VNYMR");
}
} // namespace

class TestVectorNavDecoder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        // Here, so a missing file is one failure naming it, not an empty data table further on.
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("vectornav_vectors.txt")));
    }

    void crcCheckValueIsTheDocumentedOne()
    {
        const QByteArray s("123456789");
        QCOMPARE(checksum::xmodem(reinterpret_cast<const unsigned char *>(s.constData()), 9), std::uint16_t(0x31C3));
    }

    void everyVectorIsAcceptedOrRejectedAsDocumented_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<bool>("accept");
        QTest::addColumn<bool>("imu");
        const auto vectors = readVectors(QStringLiteral("vectornav_vectors.txt"));
        QCOMPARE(int(vectors.size()), 22);
        for (const auto &v : vectors) {
            const bool binaryImu = v.keys.contains("hex") && v.name != QLatin1String("vn_binary_common_timestartup_ypr_library_example");
            QTest::newRow(qPrintable(v.name)) << v.bytes() << v.accept() << (isImuSentence(v) || binaryImu);
        }
    }
    void everyVectorIsAcceptedOrRejectedAsDocumented()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(bool, accept);
        QFETCH(bool, imu);
        const Result r = decodeAll(kMake, bytes);
        QCOMPARE(r.counters.frames, std::uint64_t(accept ? 1 : 0));
        QCOMPARE(r.counters.checksumErrors, std::uint64_t(accept ? 0 : 1));
        QCOMPARE(r.block.size(), std::size_t(accept && imu ? 1 : 0));
        QCOMPARE(r.counters.unknownMessages, std::uint64_t(accept && !imu ? 1 : 0));
    }

    void asciiSentencesDecodeToThePrintedValues_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("fields");
        for (const auto &v : readVectors(QStringLiteral("vectornav_vectors.txt")))
            if (v.accept() && isImuSentence(v))
                QTest::newRow(qPrintable(v.name)) << v.bytes() << v.keys.value("fields");
    }
    void asciiSentencesDecodeToThePrintedValues()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, fields);
        const Result r = decodeAll(kMake, bytes);
        QCOMPARE(r.block.size(), std::size_t(1));
        const auto f = testsupport::fields(fields);
        const auto acc = tuple(f.contains("accel") ? f.value("accel") : QString());
        const auto gyro = tuple(f.value("gyro"));
        QCOMPARE(int(acc.size()), 3);
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(r.block.acc[k][0], acc[k]); // strtod of the printed digits: exact
            QCOMPARE(r.block.gyro[k][0], gyro[k]);
        }
        if (f.contains("temp"))
            QCOMPARE(r.block.temp[0], f.value("temp").toDouble());
        QVERIFY(std::isnan(r.block.t[0])); // ASCII carries no time
    }

    void binaryPacketsDecodeToTheDocumentedValues()
    {
        for (const auto &v : readVectors(QStringLiteral("vectornav_vectors.txt"))) {
            if (v.name == QLatin1String("vn_binary_common_time_gyro_accel_synthetic")) {
                const Result r = decodeAll(kMake, v.bytes());
                QCOMPARE(r.block.size(), std::size_t(1));
                QCOMPARE(r.block.t[0], 123456789000 * 1e-9);
                QCOMPARE(r.block.gyro[0][0], f32(0.01));
                QCOMPARE(r.block.gyro[1][0], f32(-0.02));
                QCOMPARE(r.block.gyro[2][0], f32(0.005));
                QCOMPARE(r.block.acc[2][0], f32(-9.80665));
                QCOMPARE(r.block.acc[0][0], 0.0);
            } else if (v.name == QLatin1String("vn_binary_common_plus_imu_synthetic")) {
                const Result r = decodeAll(kMake, v.bytes());
                QCOMPARE(r.block.size(), std::size_t(1));
                QCOMPARE(r.block.t[0], 123456789000 * 1e-9);
                QCOMPARE(r.block.acc[0][0], f32(0.1));
                QCOMPARE(r.block.acc[1][0], f32(-0.2));
                QCOMPARE(r.block.acc[2][0], f32(-9.7));
                QCOMPARE(r.block.gyro[0][0], f32(0.001));
                QCOMPARE(r.block.gyro[1][0], f32(0.002));
                QCOMPARE(r.block.gyro[2][0], f32(-0.003));
                QCOMPARE(r.block.temp[0], 25.5);
            } else if (v.name == QLatin1String("vn_binary_common_timestartup_ypr_library_example")) {
                const Result r = decodeAll(kMake, v.bytes());
                QCOMPARE(r.counters.frames, std::uint64_t(1)); // attitude only: a frame, not a sample
                QCOMPARE(r.block.size(), std::size_t(0));
            }
        }
    }

    void everyVectorSplitAtEveryOffsetDecodesTheSame()
    {
        QByteArray all("\xFA\x01garbage$VN,,\r\n");
        for (const auto &v : readVectors(QStringLiteral("vectornav_vectors.txt")))
            all += v.bytes();
        const Result whole = decodeAll(kMake, all);
        QCOMPARE(whole.block.size(), std::size_t(6)); // 4 IMU sentences + 2 binary IMU packets
        QCOMPARE(whole.counters.frames, std::uint64_t(20));
        for (int cut = 0; cut <= all.size(); ++cut) {
            const Result r = decodeSplit(kMake, all, cut);
            QVERIFY2(sameSamples(r.block, whole.block), qPrintable(QString::number(cut)));
            QCOMPARE(r.counters.frames, whole.counters.frames);
            QCOMPARE(r.counters.checksumErrors, whole.counters.checksumErrors);
        }
    }

    void everySingleBitFlipIsRejectedAndTheNextFrameStillDecodes()
    {
        for (const auto &v : readVectors(QStringLiteral("vectornav_vectors.txt"))) {
            if (!v.accept() || !(isImuSentence(v) || v.keys.contains("hex")))
                continue;
            const QByteArray good = v.bytes();
            const Result ref = decodeAll(kMake, good);
            for (int bit = 0; bit < good.size() * 8; ++bit) {
                QByteArray bad = good;
                bad[bit / 8] = char(bad[bit / 8] ^ (1 << (bit % 8)));
                const Result r = decodeAll(kMake, bad + good + QByteArray(300, '\n'));
                const QByteArray why = (v.name + QStringLiteral(" bit %1").arg(bit)).toLatin1();
                // Flipping the case bit of a hex digit ('a' vs 'A') keeps the checksum's value: same sample twice.
                QVERIFY2(r.block.size() == ref.block.size() || r.block.size() == 2 * ref.block.size(), why.constData());
                if (!r.block.empty())
                    QCOMPARE(r.block.acc[2].back(), ref.block.acc[2][0]);
                if (r.block.size() == 2 * ref.block.size() && !ref.block.empty())
                    QVERIFY2(r.block.acc[2][0] == ref.block.acc[2][0], why.constData());
            }
        }
    }

    void ourEncoderFramesDecodeBackExactly()
    {
        SampleBlock in;
        for (int i = 0; i < 3; ++i) {
            in.t.push_back(0.005 * i);
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(f32(0.1 * k - 9.8 * (k == 2))), in.gyro[k].push_back(f32(0.001 * (k + i)));
            in.temp.push_back(25.5); // the device prints one decimal
            in.counter.push_back(std::uint64_t(i));
        }
        for (auto form : {VectorNavEncoder::Form::Binary, VectorNavEncoder::Form::AsciiXor, VectorNavEncoder::Form::AsciiCrc16}) {
            VectorNavEncoder enc(form);
            std::string bytes;
            for (std::size_t i = 0; i < in.size(); ++i)
                enc.encode(in, i, bytes);
            VectorNavDecoder d;
            SampleBlock out;
            d.feed(bytes.data(), bytes.size(), out);
            QCOMPARE(out.size(), std::size_t(3));
            for (int k = 0; k < 3; ++k)
                for (std::size_t i = 0; i < in.size(); ++i) {
                    if (form == VectorNavEncoder::Form::Binary)
                        QCOMPARE(out.acc[k][i], in.acc[k][i]);
                    else // %.9g text round-trips the float32 value
                        QCOMPARE(float(out.acc[k][i]), float(in.acc[k][i]));
                }
            QCOMPARE(out.temp[1], 25.5);
        }
    }

    void vnyMrWithCrc16AndXorGiveTheSameSample()
    {
        const std::string body = "VNYMR,+000.000,+000.000,+000.000,+00.2000,+00.0000,+00.4000,+00.000,+00.000,-09.807,+00.001000,-00.002000,+00.000500";
        const std::string both = VectorNavEncoder::sentence(body, false) + VectorNavEncoder::sentence(body, true);
        QVERIFY(both.find("*68\r\n") != std::string::npos);
        QVERIFY(both.find("*FDF9\r\n") != std::string::npos);
        VectorNavDecoder d;
        SampleBlock out;
        d.feed(both.data(), both.size(), out);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(out.acc[2][0], out.acc[2][1]);
    }

    void theLastFramesOfAStreamAreDecodedAtItsEnd()
    {
        SampleBlock in;
        for (int i = 0; i < 2; ++i) {
            in.t.push_back(0.005 * (i + 1));
            for (int k = 0; k < 3; ++k)
                in.acc[k].push_back(f32(0.5 * k + i)), in.gyro[k].push_back(f32(-0.01 * k));
            in.temp.push_back(25.5);
            in.counter.push_back(std::uint64_t(i));
        }
        VectorNavEncoder binary(VectorNavEncoder::Form::Binary), ascii(VectorNavEncoder::Form::AsciiXor);
        std::string packets;
        for (std::size_t i = 0; i < in.size(); ++i)
            binary.encode(in, i, packets);
        std::string sentence;
        ascii.encode(in, 0, sentence);
        // A false binary header claiming every Common field (198 bytes), before the last two packets.
        const std::string falseHeader("\xFA\x01\xFF\x7F", 4);
        // A sentence whose CR LF never came (the link went down after its checksum).
        const std::string cut = sentence.substr(0, sentence.size() - 2);
        for (const std::string &all : {falseHeader + packets, cut}) {
            VectorNavDecoder d;
            SampleBlock out;
            d.feed(all.data(), all.size(), out);
            QCOMPARE(out.size(), std::size_t(0));
            d.finish(out);
            const bool isCut = all == cut;
            QCOMPARE(out.size(), std::size_t(isCut ? 1 : 2));
            QCOMPARE(out.acc[1].back(), in.acc[1][out.size() - 1]);
            QCOMPARE(d.counters().discardedBytes, std::uint64_t(isCut ? 0 : falseHeader.size()));
        }
    }

    void malformedSentencesAreCountedNotDecoded()
    {
        const std::string s = VectorNavEncoder::sentence("VNIMU,1,2,3", false) + VectorNavEncoder::sentence("VNIMU,a,b,c,d,e,f,g,h,i,j,k", false);
        VectorNavDecoder d;
        SampleBlock out;
        d.feed(s.data(), s.size(), out);
        QCOMPARE(out.size(), std::size_t(0));
        QCOMPARE(d.counters().malformed, std::uint64_t(2));
    }
};

IMULAB_REFDATA_TEST_MAIN(TestVectorNavDecoder)
#include "tst_vectornavdecoder.moc"
