// Text-line decoder against refdata/protocols/ascii_csv_vectors.txt (Arduino IMU_Capture, Adafruit
// MotionCal "Uni:", Serial Plotter label:value), plus headers with units, column mappings, checksums.
#include "ProtocolTestSupport.h"
#include "RefDataTestMain.h"

#include "io/protocol/Encoders.h"
#include "io/protocol/TextLineDecoder.h"
#include "units/Units.h"

#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::io::protocol;
using namespace testsupport;

namespace {
Vector vector(const QString &name)
{
    for (const auto &v : readVectors(QStringLiteral("ascii_csv_vectors.txt")))
        if (v.name == name)
            return v;
    return {};
}
Result decode(const QByteArray &b, TextLineDecoder::Options o = {})
{
    return decodeAll([o] { return std::make_unique<TextLineDecoder>(o); }, b);
}
} // namespace

class TestTextLineDecoder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        // Here, so a missing file is one failure naming it, not an empty data table further on.
        IMULAB_REQUIRE_REFDATA_FILE(refdata(QStringLiteral("ascii_csv_vectors.txt")));
    }

    void imuCaptureLinesDecodeInGAndDegreesPerSecond_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("rest") << "csv_imu_capture_rest_z_up";
        QTest::newRow("peak") << "csv_imu_capture_vibration_peak";
    }
    void imuCaptureLinesDecodeInGAndDegreesPerSecond()
    {
        QFETCH(QString, name);
        const Vector header = vector(QStringLiteral("csv_imu_capture_header"));
        const Vector v = vector(name);
        QVERIFY(!v.name.isEmpty());
        const Result r = decode(header.bytes() + v.bytes());
        QCOMPARE(r.block.size(), std::size_t(1));
        const auto f = fields(v.keys.value("expect"));
        const char *acc[] = {"aX", "aY", "aZ"}, *gyro[] = {"gX", "gY", "gZ"};
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(r.block.acc[k][0], f.value(acc[k]).toDouble() * units::kG);
            QCOMPARE(r.block.gyro[k][0], f.value(gyro[k]).toDouble() * units::kDegree);
        }
        QCOMPARE(r.counters.unknownMessages, std::uint64_t(0)); // a header is not an unknown message
    }

    void blankLinesAreIgnoredAndTheTruncatedFirstLineRejected()
    {
        const QByteArray b = vector(QStringLiteral("csv_imu_capture_truncated_first_line")).bytes() + "\r\n\n" +
                             vector(QStringLiteral("csv_imu_capture_rest_z_up")).bytes() + "\r\n" +
                             vector(QStringLiteral("csv_imu_capture_vibration_peak")).bytes();
        const Result r = decode(b);
        QCOMPARE(r.block.size(), std::size_t(2));
        QCOMPARE(r.counters.malformed, std::uint64_t(1));
        QCOMPARE(r.counters.frames, std::uint64_t(2));
    }

    void adafruitUniRecordsDecodeInSi()
    {
        TextLineDecoder::Options o;
        o.columns = QStringList{"ax", "ay", "az", "gx", "gy", "gz", "-", "-", "-"};
        o.accUnit = 1.0;
        o.gyroUnit = 1.0;
        o.prefix = QStringLiteral("Uni");
        const Vector v = vector(QStringLiteral("adafruit_uni"));
        const Result r = decode(vector(QStringLiteral("adafruit_raw")).bytes() + v.bytes(), o);
        QCOMPARE(r.block.size(), std::size_t(1));
        QCOMPARE(r.counters.unknownMessages, std::uint64_t(1)); // the Raw: line, another prefix
        QCOMPARE(r.block.acc[2][0], 9.81);
        QCOMPARE(r.block.gyro[1][0], -0.0076);
    }

    void adafruitRawCountsDecodeWithDeclaredScales()
    {
        TextLineDecoder::Options o;
        o.columns = QStringList{"ax", "ay", "az", "gx", "gy", "gz", "-", "-", "-"};
        o.prefix = QStringLiteral("Raw");
        o.accScale = 9.8 / 8192;                  // the sketch's counts per m/s²
        o.gyroScale = units::kDegree / 16;        // 1/16 °/s
        const Vector v = vector(QStringLiteral("adafruit_raw"));
        const Result r = decode(v.bytes(), o);
        QCOMPARE(r.block.size(), std::size_t(1));
        const auto si = fields(v.keys.value("decoded_si").remove(QLatin1Char(';')));
        QVERIFY(std::abs(r.block.acc[0][0] - si.value("ax").toDouble()) < 5e-5); // printed to 4 decimals
        QVERIFY(std::abs(r.block.acc[2][0] - si.value("az").toDouble()) < 5e-4);
        QCOMPARE(r.block.acc[2][0], 8197 * 9.8 / 8192);
        QCOMPARE(r.block.gyro[0][0], 2 * (units::kDegree / 16));
        QCOMPARE(r.block.gyro[1][0] / units::kDegree, si.value("gy").toDouble());
    }

    void serialPlotterLabelsMapToAxes()
    {
        const Result r = decode(vector(QStringLiteral("serial_plotter_labelled")).bytes());
        QCOMPARE(r.block.size(), std::size_t(1));
        QCOMPARE(r.block.acc[0][0], 0.012 * units::kG);
        QCOMPARE(r.block.acc[2][0], 1.003 * units::kG);
        QVERIFY(std::isnan(r.block.gyro[0][0])); // not in the line
    }

    void headerUnitSuffixesOverrideTheDeclaredUnits()
    {
        const QByteArray b = "n,t_us,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps,temp_c\n"
                             "7,1500000,0,0,1,90,0,0,25.5\n";
        TextLineDecoder::Options o;
        o.accUnit = 1.0; // overridden by the _g suffix
        const Result r = decode(b, o);
        QCOMPARE(r.block.size(), std::size_t(1));
        QCOMPARE(r.block.t[0], 1.5);
        QCOMPARE(r.block.acc[2][0], units::kG);
        QCOMPARE(r.block.gyro[0][0], 90 * units::kDegree);
        QCOMPARE(r.block.temp[0], 25.5);
    }

    void explicitColumnsAndUnitsApplyToWhitespaceLines()
    {
        TextLineDecoder::Options o;
        o.columns = QStringList{"t", "gx", "gy", "gz", "ax", "ay", "az"};
        o.accUnit = 1.0;
        o.gyroUnit = 1.0;
        o.timeUnit = 1e-3;
        const Result r = decode("250\t0.1  0.2 0.3 1 2 9.8\r\n", o);
        QCOMPARE(r.block.size(), std::size_t(1));
        QCOMPARE(r.block.t[0], 0.25);
        QCOMPARE(r.block.gyro[2][0], 0.3);
        QCOMPARE(r.block.acc[2][0], 9.8);
    }

    void xorSuffixRejectsCorruptLines()
    {
        TextLineEncoder enc;
        SampleBlock in;
        in.t = {0.01, 0.02};
        for (int k = 0; k < 3; ++k)
            in.acc[k] = {0.5, 0.25}, in.gyro[k] = {0.0, 0.1};
        in.counter = {0, 1};
        std::string s = enc.preamble();
        enc.encode(in, 0, s);
        const std::size_t firstEnd = s.size();
        enc.encode(in, 1, s);
        s[firstEnd - 6] = s[firstEnd - 6] == '0' ? '1' : '0'; // a digit of the temperature of line 1
        const Result r = decode(QByteArray(s.data(), int(s.size())));
        QCOMPARE(r.counters.checksumErrors, std::uint64_t(1));
        QCOMPARE(r.block.size(), std::size_t(1));
        QCOMPARE(r.block.counter[0], std::uint64_t(0)); // the line with n=1 comes out as the first sample
        QCOMPARE(float(r.block.gyro[0][0]), float(0.1));
    }

    void counterColumnGapsCountMissingSamples()
    {
        const Result r = decode("n,ax,ay,az,gx,gy,gz\n1,0,0,1,0,0,0\n2,0,0,1,0,0,0\n6,0,0,1,0,0,0\n");
        QCOMPARE(r.block.size(), std::size_t(3));
        QCOMPARE(r.counters.missingSamples, std::uint64_t(3));
        QCOMPARE(r.block.counter.back(), std::uint64_t(5));
    }

    void everySplitOfAMixedStreamDecodesTheSame()
    {
        QByteArray all;
        for (const auto &v : readVectors(QStringLiteral("ascii_csv_vectors.txt")))
            all += v.bytes();
        const Result whole = decode(all);
        for (int cut = 0; cut <= all.size(); ++cut) {
            const Result r = decodeSplit([] { return std::make_unique<TextLineDecoder>(); }, all, cut);
            QVERIFY(sameSamples(r.block, whole.block));
            QCOMPARE(r.counters.malformed, whole.counters.malformed);
        }
        QVERIFY(whole.block.size() >= 3);
    }

    void binaryNoiseWithoutLineEndsIsDroppedBounded()
    {
        const Result r = decode(QByteArray(5000, '\x07') + "\n0,0,1,0,0,0\n");
        QCOMPARE(r.block.size(), std::size_t(1));
        QVERIFY(r.counters.discardedBytes >= 4000);
    }

    void saysWhichChannelsItsFramesCarry()
    {
        // An accelerometer-only unit: its recording stores acc x, y, z and nothing else.
        TextLineDecoder::Options o;
        o.columns = {QStringLiteral("t"), QStringLiteral("ax"), QStringLiteral("ay"), QStringLiteral("az")};
        QCOMPARE(TextLineDecoder(o).valueChannels(), kAccChannels);
        o.columns = {QStringLiteral("n"), QStringLiteral("gz"), QStringLiteral("temp"), QStringLiteral("-")};
        QCOMPARE(TextLineDecoder(o).valueChannels(), valueChannelBit(5) | kTemperatureChannel);
        // Columns from a header still to come: any of them may be there.
        QCOMPARE(TextLineDecoder().valueChannels(), kMotionChannels | kTemperatureChannel);
    }
};

IMULAB_REFDATA_TEST_MAIN(TestTextLineDecoder)
#include "tst_textlinedecoder.moc"
