// A child process records into a database whose files may grow only a little (RLIMIT_FSIZE), so
// the disk is "full" mid-recording: a clear error, the earlier data intact, the file consistent.
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace imulab;
using namespace imulab::store;

class TestFullDisk : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aFullDiskStopsTheRecordingWithAReasonAndKeepsEverythingBefore()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        QString error, hashBefore;
        qint64 earlier = 0;
        SampleBlock earlierSamples;
        {
            auto c = Connection::open(path, {}, &error);
            QVERIFY2(c, qPrintable(error));
            const auto unit = UnitRepository(c->db(), QStringLiteral("t")).findOrAdd(QStringLiteral("CHILD-1"), &error);
            Recording r;
            r.unitId = unit->id;
            r.sampleRate = 100;
            QVERIFY(RecordingRepository(c->db(), QStringLiteral("t")).create(r, &error));
            earlier = r.id;
            RecordingWriter w(path, r.id, {});
            QVERIFY(w.start(&error));
            sim::VirtualImu imu(*sim::preset(QStringLiteral("paper")), sim::Environment::torino(), 2);
            earlierSamples = imu.generate(3000);
            w.append(earlierSamples);
            QVERIFY(w.finish(&error));
            hashBefore = RecordingRepository(c->db(), QStringLiteral("t")).byId(earlier)->contentHash;
        }

        QProcess child;
        child.start(QStringLiteral(IMULAB_STORE_CHILD_PATH), {QStringLiteral("fill"), path, QStringLiteral("3000000")});
        QVERIFY(child.waitForFinished(120000));
        QCOMPARE(child.exitStatus(), QProcess::NormalExit);
        QCOMPARE(child.exitCode(), 1);
        const QString message = QString::fromLocal8Bit(child.readAllStandardError()).trimmed();
        qInfo("child: %s", qPrintable(message));
        QVERIFY2(message.contains(QLatin1String("stopped")), qPrintable(message));
        QVERIFY2(message.contains(QLatin1String("disk"), Qt::CaseInsensitive), qPrintable(message));
        QVERIFY2(message.contains(QLatin1String("kept")), qPrintable(message));
        const qint64 id = QString::fromLatin1(child.readAllStandardOutput()).section(QLatin1Char(' '), 1).trimmed().toLongLong();
        QVERIFY(id > earlier);

        auto c = Connection::open(path, {}, &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->integrityCheck(), QStringLiteral("ok"));
        RecordingRepository repo(c->db(), QStringLiteral("t"));
        // The earlier recording, bit for bit.
        QCOMPARE(repo.byId(earlier)->contentHash, hashBefore);
        const auto back = RecordingReader(c->db()).readAll(earlier, &error);
        QVERIFY(back);
        QCOMPARE(back->size(), earlierSamples.size());
        QVERIFY(std::memcmp(back->acc[2].data(), earlierSamples.acc[2].data(), back->size() * 8) == 0);
        // The one cut short: interrupted, with what it managed to store, all of it readable.
        const auto cut = repo.byId(id);
        QCOMPARE(cut->status, RecordingStatus::Interrupted);
        QVERIFY(cut->sampleCount > 0);
        QVERIFY2(RecordingReader(c->db()).verify(id, &error), qPrintable(error));
        QCOMPARE(qint64(RecordingReader(c->db()).readAll(id, &error)->size()), cut->sampleCount);
    }
};

QTEST_GUILESS_MAIN(TestFullDisk)
#include "tst_fulldisk.moc"
