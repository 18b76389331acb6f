#include "units/Duration.h"

#include <QTest>

using namespace imulab::units;

class TestDuration : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void parsesTheUsualForms_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<double>("seconds");
        QTest::newRow("seconds") << "90s" << 90.0;
        QTest::newRow("bare") << "12.5" << 12.5;
        QTest::newRow("minutes") << "20min" << 1200.0;
        QTest::newRow("hours") << "12h" << 43200.0;
        QTest::newRow("fraction") << "1.5h" << 5400.0;
        QTest::newRow("ms") << "250ms" << 0.25;
        QTest::newRow("days") << "2d" << 172800.0;
        QTest::newRow("spaces") << " 5 min " << 300.0;
        QTest::newRow("exponent") << "1e3s" << 1000.0;
        QTest::newRow("compound") << "1 h 30 min" << 5400.0;
        QTest::newRow("compound-s") << "2 min 25 s" << 145.0;
        QTest::newRow("compound-tight") << "1h30min" << 5400.0;
    }
    void parsesTheUsualForms()
    {
        QFETCH(QString, text);
        QFETCH(double, seconds);
        const auto d = parseDuration(text);
        QVERIFY(d.has_value());
        QCOMPARE(*d, seconds);
    }

    void rejectsAnythingElse_data()
    {
        QTest::addColumn<QString>("text");
        for (const char *t : {"", "h", "-5s", "5 parsecs", "12hh", "1,5h", "nan", "inf", "5s extra", "1 h 30", "1 h -5 min",
                              "h 30 min"})
            QTest::newRow(t) << QString::fromLatin1(t);
    }
    void rejectsAnythingElse()
    {
        QFETCH(QString, text);
        QVERIFY(!parseDuration(text).has_value());
    }

    void formatsForPeople()
    {
        QCOMPARE(formatDuration(0.25), QStringLiteral("250 ms"));
        QCOMPARE(formatDuration(90), QStringLiteral("90 s"));
        QCOMPARE(formatDuration(1200), QStringLiteral("20 min"));
        QCOMPARE(formatDuration(43200), QStringLiteral("12 h"));
        QCOMPARE(formatDuration(5400), QStringLiteral("1 h 30 min"));
    }

    void anExactFormReadsBackToTheSameSeconds()
    {
        QCOMPARE(formatDurationExact(1200), QStringLiteral("20 min"));
        QCOMPARE(formatDurationExact(3630), QStringLiteral("1 h 30 s"));
        QCOMPARE(formatDurationExact(0), QStringLiteral("0 s"));
        for (double s : {0.0, 0.25, 2.5, 59.0, 145.0, 3630.0, 5400.0, 43200.0, 43201.5, 18000.0, 1e-3})
            QCOMPARE(*parseDuration(formatDurationExact(s)), s);
    }
};

QTEST_GUILESS_MAIN(TestDuration)
#include "tst_duration.moc"
