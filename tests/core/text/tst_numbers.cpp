#include "text/Numbers.h"

#include <QTest>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

using imulab::text::appendShortest;
using imulab::text::shortest;

namespace {
std::uint64_t bits(double v)
{
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

/// Reads `text` back without a locale; the test's own check, independent of the writer.
double readBack(const QString &text)
{
    const QByteArray latin = text.toLatin1();
    double v = 0;
    const auto r = std::from_chars(latin.constData(), latin.constData() + latin.size(), v);
    return r.ec == std::errc() && r.ptr == latin.constData() + latin.size() ? v : std::nan("");
}
} // namespace

class TestNumbers : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void writesTheShortestForm_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("text");
        QTest::newRow("tenth") << 0.1 << "0.1";
        QTest::newRow("binary noise kept") << 0.1 + 0.2 << "0.30000000000000004";
        QTest::newRow("third") << 1.0 / 3 << "0.3333333333333333";
        QTest::newRow("integer") << 100.0 << "100";
        QTest::newRow("zero") << 0.0 << "0";
        QTest::newRow("negative zero keeps its sign") << -0.0 << "-0";
        QTest::newRow("tiny") << 1e-300 << "1e-300";
        QTest::newRow("smallest normal") << std::numeric_limits<double>::min() << "2.2250738585072014e-308";
        QTest::newRow("longest") << -std::numeric_limits<double>::min() << "-2.2250738585072014e-308";
        QTest::newRow("smallest denormal") << std::numeric_limits<double>::denorm_min() << "5e-324";
        QTest::newRow("a denormal") << 3 * std::numeric_limits<double>::denorm_min() << "1.5e-323";
        QTest::newRow("largest") << std::numeric_limits<double>::max() << "1.7976931348623157e+308";
        QTest::newRow("large exponent") << 1e22 << "1e+22";
        QTest::newRow("standard gravity") << 9.80665 << "9.80665";
    }
    void writesTheShortestForm()
    {
        QFETCH(double, value);
        QFETCH(QString, text);
        QCOMPARE(shortest(value), text);
        std::string appended = "x,";
        appendShortest(appended, value);
        QCOMPARE(QString::fromStdString(appended), QStringLiteral("x,") + text);
    }

    void readsBackToTheSameBits()
    {
        // Random bit patterns cover every exponent, denormals included; the generator is seeded.
        std::mt19937_64 random(20100101);
        int checked = 0;
        for (int i = 0; i < 100000; ++i) {
            const std::uint64_t b = random();
            double v;
            std::memcpy(&v, &b, sizeof v);
            if (!std::isfinite(v))
                continue;
            const QString text = shortest(v);
            QVERIFY2(bits(readBack(text)) == b, qPrintable(text));
            ++checked;
        }
        QVERIFY(checked > 99000);
    }

    void nonFiniteValuesAsToCharsWritesThem()
    {
        // CSV writers pass them through (a missing temperature is nan); allan maps them itself.
        const double inf = std::numeric_limits<double>::infinity();
        QCOMPARE(shortest(std::numeric_limits<double>::quiet_NaN()), QStringLiteral("nan"));
        QCOMPARE(shortest(-std::numeric_limits<double>::quiet_NaN()), QStringLiteral("-nan"));
        QCOMPARE(shortest(inf), QStringLiteral("inf"));
        QCOMPARE(shortest(-inf), QStringLiteral("-inf"));
        std::string out;
        appendShortest(out, std::nan(""));
        QCOMPARE(out, std::string("nan"));
    }
};

QTEST_GUILESS_MAIN(TestNumbers)
#include "tst_numbers.moc"
