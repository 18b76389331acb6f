#include "io/CsvSampleWriter.h"

#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace imulab;

class TestCsvSampleWriter : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void writesHeaderAndRoundTripValues()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.csv"));
        std::FILE *f = std::fopen(path.toLocal8Bit().constData(), "wb");
        QVERIFY(f);
        SampleBlock b;
        b.t = {0.0, 0.01};
        b.acc = {std::vector<double>{0.1, 1.0 / 3.0}, {-2e-5, 5}, {9.80665, -9.8}};
        b.gyro = {std::vector<double>{1e-300, 0}, {0.5, 0.25}, {-0.125, 1e10}};
        b.counter = {0, 1};
        {
            io::CsvSampleWriter w(f, false);
            QVERIFY(w.write(b));
            QVERIFY(w.flush());
            QCOMPARE(w.rowsWritten(), std::uint64_t(2));
        }
        std::fclose(f);
        std::ifstream in(path.toStdString());
        std::string header, row1, row2;
        std::getline(in, header);
        std::getline(in, row1);
        std::getline(in, row2);
        QCOMPARE(header, std::string("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z"));
        QCOMPARE(row1, std::string("0,0.1,-2e-05,9.80665,1e-300,0.5,-0.125"));
        // 1/3 must read back to the same double.
        std::stringstream ss(row2);
        std::string cell;
        std::getline(ss, cell, ',');
        std::getline(ss, cell, ',');
        QCOMPARE(std::stod(cell), 1.0 / 3.0);
    }

    void refusesAMissingTemperatureChannel()
    {
        std::FILE *f = std::tmpfile();
        io::CsvSampleWriter w(f, true);
        SampleBlock b;
        b.t = {0};
        b.acc = {std::vector<double>{0}, {0}, {0}};
        b.gyro = {std::vector<double>{0}, {0}, {0}};
        QVERIFY(!w.write(b));
        QVERIFY(w.errorString().contains(QLatin1String("temp")));
        std::fclose(f);
    }

    void writesOnlyTheChannelsItIsGiven()
    {
        // An accelerometer-only recording: no empty gyro columns, no invented zeros.
        std::FILE *f = std::tmpfile();
        {
            io::CsvSampleWriter w(f, kAccChannels);
            SampleBlock b;
            b.t = {0, 0.01};
            b.acc = {std::vector<double>{1, 2}, {3, 4}, {5, 6}};
            QVERIFY(w.write(b));
            b.acc[2].clear(); // a block that lacks one of them is refused
            QVERIFY(!w.write(b));
            QVERIFY(w.errorString().contains(QLatin1String("acc_z")));
        }
        std::rewind(f);
        char text[256] = {};
        const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
        QCOMPARE(QByteArray(text, int(n)), QByteArray("t,acc_x,acc_y,acc_z\n0,1,3,5\n0.01,2,4,6\n"));
        std::fclose(f);
    }

    void reportsAFullDisk()
    {
        std::FILE *f = std::fopen("/dev/full", "wb");
        if (!f)
            QFAIL("/dev/full is missing on this machine");
        SampleBlock b;
        for (int i = 0; i < 40000; ++i) {
            b.t.push_back(i * 0.01);
            for (int k = 0; k < 3; ++k) {
                b.acc[k].push_back(0.123456789 * i);
                b.gyro[k].push_back(-0.987654321 * i);
            }
        }
        io::CsvSampleWriter w(f, false);
        const bool wrote = w.write(b) && w.flush();
        QVERIFY(!wrote);
        QVERIFY2(w.errorString().contains(QLatin1String("No space")), qPrintable(w.errorString()));
        std::fclose(f);
    }
};

QTEST_GUILESS_MAIN(TestCsvSampleWriter)
#include "tst_csvsamplewriter.moc"
