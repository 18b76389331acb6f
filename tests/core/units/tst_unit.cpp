#include "units/Unit.h"
#include "units/Units.h"

#include <QTest>

using namespace imulab::units;

Q_DECLARE_METATYPE(imulab::units::Quantity)

class TestUnit : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void spellingsPeopleWriteAreRead_data()
    {
        QTest::addColumn<Quantity>("quantity");
        QTest::addColumn<QString>("spelling");
        QTest::addColumn<double>("factor");
        QTest::newRow("s") << Quantity::Time << "s" << 1.0;
        QTest::newRow("ms") << Quantity::Time << "ms" << 1e-3;
        QTest::newRow("µs") << Quantity::Time << QString::fromUtf8("µs") << 1e-6;
        QTest::newRow("us") << Quantity::Time << "US" << 1e-6;
        QTest::newRow("m/s^2") << Quantity::Acceleration << "m/s^2" << 1.0;
        QTest::newRow("m/s²") << Quantity::Acceleration << QString::fromUtf8("m/s²") << 1.0;
        QTest::newRow("m / s2 spaced") << Quantity::Acceleration << " m / s2 " << 1.0;
        QTest::newRow("mps2") << Quantity::Acceleration << "mps2" << 1.0;
        QTest::newRow("g") << Quantity::Acceleration << "g" << kStandardGravity;
        QTest::newRow("G") << Quantity::Acceleration << "G" << kStandardGravity;
        QTest::newRow("mg") << Quantity::Acceleration << "mg" << 1e-3 * kStandardGravity;
        QTest::newRow("µg") << Quantity::Acceleration << QString::fromUtf8("µg") << 1e-6 * kStandardGravity;
        QTest::newRow("rad/s") << Quantity::AngularRate << "rad/s" << 1.0;
        QTest::newRow("°/s") << Quantity::AngularRate << QString::fromUtf8("°/s") << kPi / 180;
        QTest::newRow("dps") << Quantity::AngularRate << "dps" << kPi / 180;
        QTest::newRow("deg/h") << Quantity::AngularRate << "deg/h" << kPi / 180 / 3600;
        QTest::newRow("°C") << Quantity::Temperature << QString::fromUtf8("°C") << 1.0;
    }
    void spellingsPeopleWriteAreRead()
    {
        QFETCH(Quantity, quantity);
        QFETCH(QString, spelling);
        QFETCH(double, factor);
        const auto f = parseUnit(quantity, spelling);
        QVERIFY2(f, qPrintable(spelling));
        QCOMPARE(*f, factor);
    }

    void aUnitOfAnotherQuantityOrNoneIsRefused_data()
    {
        QTest::addColumn<Quantity>("quantity");
        QTest::addColumn<QString>("spelling");
        QTest::newRow("g is not a rate") << Quantity::AngularRate << "g";
        QTest::newRow("dps is not an acceleration") << Quantity::Acceleration << "dps";
        QTest::newRow("ms is not an acceleration") << Quantity::Acceleration << "ms";
        QTest::newRow("empty") << Quantity::Acceleration << "";
        QTest::newRow("furlong") << Quantity::Time << "furlong";
        QTest::newRow("kg") << Quantity::Acceleration << "kg";
    }
    void aUnitOfAnotherQuantityOrNoneIsRefused()
    {
        QFETCH(Quantity, quantity);
        QFETCH(QString, spelling);
        QVERIFY(!parseUnit(quantity, spelling));
    }

    void aColumnNameLosesItsUnitSuffixOnly()
    {
        const auto ax = splitUnitSuffix(QStringLiteral("ax_g"));
        QVERIFY(ax);
        QCOMPARE(ax->first, QStringLiteral("ax"));
        QCOMPARE(ax->second, QStringLiteral("g"));
        const auto gyro = splitUnitSuffix(QStringLiteral("gyro_x_dps"));
        QVERIFY(gyro);
        QCOMPARE(gyro->first, QStringLiteral("gyro_x"));
        QCOMPARE(splitUnitSuffix(QStringLiteral("t_us"))->first, QStringLiteral("t"));
        QVERIFY(!splitUnitSuffix(QStringLiteral("acc_x"))); // x is an axis, not a unit
        QVERIFY(!splitUnitSuffix(QStringLiteral("temp")));
        QVERIFY(!splitUnitSuffix(QStringLiteral("_g"))); // nothing before the unit
    }
};

QTEST_GUILESS_MAIN(TestUnit)
#include "tst_unit.moc"
