// A child process records the virtual IMU into a database in real time and is killed with SIGKILL
// at a random moment. Reopening must find the recording interrupted, the file intact, and at most
// one second of samples missing compared with what the child had handed to the writer.
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab::store;

class TestCrashRecovery : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aKilledRecorderLosesAtMostOneSecond_data()
    {
        QTest::addColumn<double>("rate");
        QTest::addColumn<int>("killAfterMs");
        // A random moment each run (the seed is printed, so a failure can be replayed by hand).
        const quint32 seed = QRandomGenerator::system()->generate();
        qInfo("kill-moment seed %u", seed);
        QRandomGenerator random(seed);
        QTest::newRow("100 Hz") << 100.0 << int(random.bounded(1200, 4000));
        QTest::newRow("2 kHz") << 2000.0 << int(random.bounded(1200, 4000));
        QTest::newRow("2 kHz again") << 2000.0 << int(random.bounded(1200, 4000));
    }
    void aKilledRecorderLosesAtMostOneSecond()
    {
        QFETCH(double, rate);
        QFETCH(int, killAfterMs);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        QProcess child;
        child.start(QStringLiteral(IMULAB_STORE_CHILD_PATH), {QStringLiteral("crash"), path, QString::number(rate)});
        QVERIFY(child.waitForStarted());
        QVERIFY(child.waitForReadyRead(10000));
        QTest::qWait(killAfterMs);
        child.kill(); // SIGKILL: no destructor, no flush, no close
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        const QStringList lines = QString::fromLatin1(child.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(lines.size() >= 2);
        QVERIFY(lines.first().startsWith(QLatin1String("recording ")));
        const qint64 id = lines.first().mid(10).toLongLong();
        qint64 handed = 0;
        for (const QString &l : lines)
            if (l.startsWith(QLatin1String("handed ")))
                handed = l.mid(7).toLongLong();
        QVERIFY(handed > 0);

        QString error;
        OpenReport report;
        auto c = Connection::open(path, {}, &error, &report);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->integrityCheck(), QStringLiteral("ok"));
        QCOMPARE(report.recovered, std::vector<qint64>{id});
        const auto r = RecordingRepository(c->db(), QStringLiteral("t")).byId(id);
        QVERIFY(r);
        QCOMPARE(r->status, RecordingStatus::Interrupted);
        const qint64 lost = handed - r->sampleCount;
        qInfo("rate %g Hz, killed after %d ms: %lld handed over, %lld stored, %lld lost", rate, killAfterMs,
              static_cast<long long>(handed), static_cast<long long>(r->sampleCount), static_cast<long long>(lost));
        QVERIFY2(lost <= static_cast<qint64>(rate), qPrintable(QStringLiteral("%1 samples lost").arg(lost)));
        QVERIFY(r->sampleCount > 0);

        // Still usable: every stored sample reads back, consecutive, and the hash proves them.
        const auto samples = RecordingReader(c->db()).readAll(id, &error);
        QVERIFY2(samples, qPrintable(error));
        QCOMPARE(qint64(samples->size()), r->sampleCount);
        for (std::size_t i = 1; i < samples->size(); ++i)
            QCOMPARE(samples->counter[i], samples->counter[i - 1] + 1);
        QVERIFY2(RecordingReader(c->db()).verify(id, &error), qPrintable(error));
        // A second open has nothing left to recover.
        OpenReport again;
        QVERIFY(Connection::open(path, {}, &error, &again));
        QVERIFY(again.recovered.empty());
    }
};

QTEST_GUILESS_MAIN(TestCrashRecovery)
#include "tst_crashrecovery.moc"
