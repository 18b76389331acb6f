// Reading calibration recordings: label runs, section files, units, and clear errors.
#include "analysis/calibration/PositionRecording.h"
#include "units/Units.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using namespace imulab::calibration;

namespace {
QString write(const QTemporaryDir &dir, const char *name, const QByteArray &text)
{
    const QString path = dir.filePath(QLatin1String(name));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(text);
    return path;
}
} // namespace

class TestPositionRecording : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void labelRunsBecomeSections()
    {
        const QString path = write(m_dir, "l.csv",
                                   "acc_x,acc_y,acc_z,position\n1,0,0,+x\n1,0,0,+x\n0,0,0,turn\n-1,0,0,x_a\n-1,0,0,x_a\n-1,0,0,x_a\n");
        PositionRecordingOptions o;
        o.accUnit = InputUnit{units::kG};
        QString error;
        const auto s = readPositionRecording(path, o, &error);
        QVERIFY2(s, qPrintable(error));
        QCOMPARE(s->sections.size(), std::size_t(3));
        QCOMPARE(s->sections[0].label, QStringLiteral("+x"));
        QCOMPARE(s->sections[0].begin, std::size_t(0));
        QCOMPARE(s->sections[0].end, std::size_t(2));
        QVERIFY(!s->sections[1].up); // "turn" is not a position
        QCOMPARE(*s->sections[2].up, Eigen::Vector3d(-1, 0, 0));
        QCOMPARE(s->acc[0][0], units::kG); // g converted to m/s²
        QVERIFY(s->gyro[0].empty());
    }

    void unitsAreParsed_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("ok");
        QTest::newRow("m/s^2") << "m/s^2" << true;
        QTest::newRow("m/s²") << QString::fromUtf8("m/s²") << true;
        QTest::newRow("mg") << "mg" << true;
        QTest::newRow("a.u.") << "a.u." << true;
        QTest::newRow("furlong") << "furlong" << false;
    }
    void unitsAreParsed()
    {
        QFETCH(QString, text);
        QFETCH(bool, ok);
        QCOMPARE(parseInputUnit(units::Quantity::Acceleration, text).has_value(), ok);
    }

    void badSectionFilesAreExplained_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("reason");
        QTest::newRow("not json") << QByteArray("{\"+x\": ") << "not JSON";
        QTest::newRow("array") << QByteArray("[1, 2]") << "expected a JSON object";
        QTest::newRow("no end") << QByteArray("{\"+x\": {\"start\": 0}}") << "needs numeric";
        QTest::newRow("past the end") << QByteArray("{\"+x\": {\"start\": 0, \"end\": 99}}") << "inside the 10 data rows";
        QTest::newRow("empty range") << QByteArray("{\"+x\": {\"start\": 5, \"end\": 5}}") << "not a range";
        QTest::newRow("bad up") << QByteArray("{\"p\": {\"start\": 0, \"end\": 5, \"up\": [0, 0]}}") << "unit vector";
    }
    void badSectionFilesAreExplained()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, reason);
        QString error;
        QVERIFY(!parseSections(json, 10, &error));
        QVERIFY2(error.contains(reason), qPrintable(error));
    }

    void sectionsAreSortedAndCarryTheirUpVector()
    {
        QString error;
        const auto s = parseSections("{\"z_p\": {\"start\": 5, \"end\": 9}, \"tilt\": {\"start\": 0, \"end\": 4, \"up\": [0, 0.6, 0.8]}}", 10, &error);
        QVERIFY2(s, qPrintable(error));
        QCOMPARE(s->size(), std::size_t(2));
        QCOMPARE(s->at(0).label, QStringLiteral("tilt"));
        QVERIFY((*s->at(0).up - Eigen::Vector3d(0, 0.6, 0.8)).norm() < 1e-15);
        QCOMPARE(*s->at(1).up, Eigen::Vector3d(0, 0, 1));
    }

    void missingColumnsAndFilesNameTheProblem()
    {
        QString error;
        QVERIFY(!readPositionRecording(write(m_dir, "n.csv", "x,y,z\n1,2,3\n"), {}, &error));
        QVERIFY2(error.contains(QLatin1String("acc_x")) && error.contains(QLatin1String("n.csv")), qPrintable(error));
        QVERIFY(!readPositionRecording(m_dir.filePath(QStringLiteral("absent.csv")), {}, &error));
        QVERIFY(error.contains(QLatin1String("absent.csv")));
        PositionRecordingOptions o;
        o.labelsColumn = QStringLiteral("acc_x"); // numeric, not labels
        QVERIFY(!readPositionRecording(write(m_dir, "m.csv", "acc_x,acc_y,acc_z\n1,2,3\n"), o, &error));
        QVERIFY2(error.contains(QLatin1String("--labels")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestPositionRecording)
#include "tst_positionrecording.moc"
