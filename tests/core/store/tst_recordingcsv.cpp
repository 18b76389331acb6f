// CSV export and import of recordings: RFC 4180 with units in the header, bit-exact round trips,
// units recognised or declared, a rate instead of a time column, and clear errors for bad files.
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingCsv.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"
#include "units/Units.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace imulab;
using namespace imulab::store;

namespace {
bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
}
void writeFile(const QString &path, const QByteArray &text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}
} // namespace

class TestRecordingCsv : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<Connection> m_c;
    qint64 m_unit = 0;

    qint64 recorded(const QString &preset, double seconds)
    {
        auto model = *sim::preset(preset);
        sim::VirtualImu imu(model, sim::Environment::torino(), 9);
        Recording r;
        r.unitId = m_unit;
        r.sampleRate = model.sampleRate;
        r.hasTemperature = model.temperature.enabled;
        QString error;
        RecordingRepository(m_c->db(), QStringLiteral("t")).create(r, &error);
        RecordingWriter w(m_path, r.id, {});
        w.start(&error);
        w.append(imu.generate(static_cast<std::size_t>(model.sampleRate * seconds)));
        if (!w.finish(&error))
            qFatal("%s", qPrintable(error));
        return r.id;
    }

private Q_SLOTS:
    void init()
    {
        m_path = m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction()));
        QString error;
        m_c = Connection::open(m_path, {}, &error);
        QVERIFY2(m_c, qPrintable(error));
        m_unit = UnitRepository(m_c->db(), QStringLiteral("t")).findOrAdd(QStringLiteral("C-1"), &error)->id;
    }
    void cleanup() { m_c.reset(); }

    void exportIsRfc4180WithOneHeaderLineWithUnits()
    {
        const qint64 id = recorded(QStringLiteral("consumer"), 2);
        const QString csv = m_dir.filePath(QStringLiteral("out.csv"));
        QString error;
        QVERIFY2(exportRecordingCsv(*m_c, id, csv, &error), qPrintable(error));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray all = f.readAll();
        QVERIFY(all.startsWith("t [s],acc_x [m/s^2],acc_y [m/s^2],acc_z [m/s^2],gyro_x [rad/s],gyro_y [rad/s],"
                               "gyro_z [rad/s],temp [degC],counter\r\n"));
        QCOMPARE(all.count("\r\n"), 1 + 400);
        QCOMPARE(all.count('\n'), all.count("\r\n")); // no bare LF
        QVERIFY(!all.mid(all.indexOf("\r\n")).contains(' ')); // C locale numbers, no padding
        const QList<QByteArray> second = all.split('\n')[1].trimmed().split(',');
        QCOMPARE(second.size(), 9);
        QCOMPARE(second[8], QByteArray("0")); // the device counter of the first sample
    }

    void exportThenImportIsExactToTheBit()
    {
        const qint64 id = recorded(QStringLiteral("consumer"), 5);
        const QString csv = m_dir.filePath(QStringLiteral("round.csv"));
        QString error;
        QVERIFY(exportRecordingCsv(*m_c, id, csv, &error));
        const auto back = importRecordingCsv(*m_c, m_unit, csv, {}, &error);
        QVERIFY2(back, qPrintable(error));
        const auto a = RecordingReader(m_c->db()).readAll(id, &error);
        const auto b = RecordingReader(m_c->db()).readAll(*back, &error);
        QVERIFY(sameBits(a->t, b->t));
        for (int i = 0; i < 3; ++i) {
            QVERIFY(sameBits(a->acc[i], b->acc[i]));
            QVERIFY(sameBits(a->gyro[i], b->gyro[i]));
        }
        QVERIFY(sameBits(a->temp, b->temp));
        QCOMPARE(a->counter, b->counter);
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(*back);
        QCOMPARE(r->sourceKind, SourceKind::Import);
        QCOMPARE(r->sampleRate, 200.0);
        QCOMPARE(r->status, RecordingStatus::Complete);
        QCOMPARE(r->source.value(QStringLiteral("sha256")).toString().size(), 64);
        // Exporting the import gives the same file, byte for byte.
        const QString again = m_dir.filePath(QStringLiteral("again.csv"));
        QVERIFY(exportRecordingCsv(*m_c, *back, again, &error));
        QFile f1(csv), f2(again);
        QVERIFY(f1.open(QIODevice::ReadOnly) && f2.open(QIODevice::ReadOnly));
        QCOMPARE(f1.readAll(), f2.readAll());
    }

    void unitsInTheHeaderAreConvertedToSi()
    {
        const QString csv = m_dir.filePath(QStringLiteral("units.csv"));
        writeFile(csv, "time (ms),ax (g),ay (g),az (g),gx (deg/s),gy (deg/s),gz (deg/s)\n"
                       "0,0,0,1,0,0,90\n10,0,0,1,0,0,90\n20,0,0,1,0,0,90\n");
        QString error;
        const auto id = importRecordingCsv(*m_c, m_unit, csv, {}, &error);
        QVERIFY2(id, qPrintable(error));
        const auto s = RecordingReader(m_c->db()).readAll(*id, &error);
        QCOMPARE(s->t[2], 0.02);
        QCOMPARE(s->acc[2][0], units::kG);
        QCOMPARE(s->gyro[2][1], 90 * units::kDegree);
        QCOMPARE(RecordingRepository(m_c->db(), QStringLiteral("t")).byId(*id)->sampleRate, 100.0);
    }

    void declaredUnitsAndARateStandInForWhatTheFileLacks()
    {
        const QString csv = m_dir.filePath(QStringLiteral("bare.csv"));
        writeFile(csv, "acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,1000,0,0,0\n0,0,1000,0,0,0\n");
        CsvImportOptions o;
        o.sampleRate = 50;
        o.accelUnit = QStringLiteral("mg");
        QString error;
        const auto id = importRecordingCsv(*m_c, m_unit, csv, o, &error);
        QVERIFY2(id, qPrintable(error));
        const auto s = RecordingReader(m_c->db()).readAll(*id, &error);
        QCOMPARE(s->t[1], 0.02);
        QCOMPARE(s->acc[2][1], 1000 * units::kMilliG);
        QCOMPARE(s->counter[1], std::uint64_t(1));
    }

    void anySubsetOfTheChannelsIsImportedAndExportedAsItIs_data()
    {
        QTest::addColumn<QByteArray>("header");
        QTest::addColumn<QString>("channels");
        QTest::newRow("accelerometer only") << QByteArray("t,acc_x,acc_y,acc_z") << QStringLiteral("acc_x, acc_y, acc_z");
        QTest::newRow("gyro only, with temperature") << QByteArray("t,gyro_x,gyro_y,gyro_z,temp")
                                                     << QStringLiteral("gyro_x, gyro_y, gyro_z, temp");
        QTest::newRow("one axis") << QByteArray("t,acc_z") << QStringLiteral("acc_z");
    }

    void anySubsetOfTheChannelsIsImportedAndExportedAsItIs()
    {
        QFETCH(QByteArray, header);
        QFETCH(QString, channels);
        const int columns = header.count(',');
        QByteArray text = header + '\n';
        for (int i = 0; i < 300; ++i) {
            text += QByteArray::number(i * 0.01, 'g', 17);
            for (int c = 0; c < columns; ++c)
                text += ',' + QByteArray::number(0.1 * c + 1e-3 * i, 'g', 17);
            text += '\n';
        }
        const QString csv = m_dir.filePath(QStringLiteral("subset.csv"));
        writeFile(csv, text);
        QString error;
        const auto id = importRecordingCsv(*m_c, m_unit, csv, {}, &error);
        QVERIFY2(id, qPrintable(error));
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(*id);
        QCOMPARE(r->channelList(), channels);
        QCOMPARE(r->sampleCount, qint64(300));
        const auto s = RecordingReader(m_c->db()).readAll(*id, &error);
        for (int c = 0; c < kValueChannels; ++c)
            QCOMPARE(s->values(c).size(), (r->valueChannels() & valueChannelBit(c)) ? std::size_t(300) : std::size_t(0));
        // Out again with exactly its own columns, and the same numbers.
        const QString out = m_dir.filePath(QStringLiteral("subset-out.csv"));
        QVERIFY2(exportRecordingCsv(*m_c, *id, out, &error), qPrintable(error));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.readLine().trimmed();
        QCOMPARE(head.count(','), columns + 1); // t, the channels, counter
        for (const QString &name : channels.split(QStringLiteral(", ")))
            QVERIFY2(head.contains(name.toLatin1()), head.constData());
        const auto back = importRecordingCsv(*m_c, m_unit, out, {}, &error);
        QVERIFY2(back, qPrintable(error));
        const auto s2 = RecordingReader(m_c->db()).readAll(*back, &error);
        for (int c = 0; c < kValueChannels; ++c)
            QVERIFY(sameBits(s->values(c), s2->values(c)));
    }

    void badFilesAreRefusedWithWhereAndWhat_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no header") << QByteArray("0,1,2,3,4,5,6\n") << QStringLiteral(":1: a header line is needed");
        QTest::newRow("no motion column") << QByteArray("t,temp\n0,20\n0.01,20\n")
                                          << QStringLiteral("no acceleration or rate column");
        QTest::newRow("unknown unit") << QByteArray("t,acc_x [furlong],acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,0,0,0,0\n")
                                      << QStringLiteral("unknown unit 'furlong'");
        QTest::newRow("time backwards") << QByteArray("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n")
                                        << QStringLiteral(":4: time does not increase");
        QTest::newRow("no rate") << QByteArray("acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,0,0,0\n")
                                 << QStringLiteral("give the sample rate");
        QTest::newRow("ragged") << QByteArray("t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,0,0,0,0\n1,0,0\n")
                                << QStringLiteral(":3:");
    }
    void badFilesAreRefusedWithWhereAndWhat()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        const QString csv = m_dir.filePath(QStringLiteral("bad.csv"));
        writeFile(csv, text);
        QString error;
        QVERIFY(!importRecordingCsv(*m_c, m_unit, csv, {}, &error));
        QVERIFY2(error.contains(expected), qPrintable(error));
        QCOMPARE(RecordingRepository(m_c->db(), QStringLiteral("t")).list({}).size(), std::size_t(0)); // nothing half-made
    }

    void anExportThatCannotBeWrittenSaysWhereAndLeavesNoFile()
    {
        const qint64 id = recorded(QStringLiteral("paper"), 1);
        QString error;
        const QString path = m_dir.filePath(QStringLiteral("no/such/dir/out.csv"));
        QVERIFY(!exportRecordingCsv(*m_c, id, path, &error));
        QVERIFY2(error.contains(path), qPrintable(error));
        QVERIFY(!QFile::exists(path));
    }
};

QTEST_GUILESS_MAIN(TestRecordingCsv)
#include "tst_recordingcsv.moc"
