// Several writers on one lab file, as on a bench PC with two IMUs (or the GUI and the CLI): four
// imulab-cli record started at once on a new file at 1 kHz while a reader keeps checking and listing it.
// Every recording must end complete with every sample, the reader must never fail, and `db check` must
// be clean afterwards. A few rounds, each on a new file, since the races are in the first moments.
#include "TestSupport.h"
#include "core/io/AcquisitionTestSupport.h"

#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <set>
#include <vector>

using namespace imulab;
using namespace imulab::test;

namespace {
constexpr int kRecorders = 4;
constexpr int kRateHz = 1000;
constexpr int kSeconds = 4;
} // namespace

class TestCliRecordConcurrent : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void fourRecordersAndAReaderOnANewFileStoreEverySample_data()
    {
        QTest::addColumn<int>("round");
        for (int round = 1; round <= 3; ++round)
            QTest::addRow("round %d", round) << round;
    }
    void fourRecordersAndAReaderOnANewFileStoreEverySample()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        std::vector<std::unique_ptr<QProcess>> recorders;
        for (int i = 0; i < kRecorders; ++i) {
            auto p = std::make_unique<QProcess>();
            p->start(QStringLiteral(IMULAB_CLI_PATH),
                     {QStringLiteral("record"), QStringLiteral("--sim"), QStringLiteral("paper"), QStringLiteral("--rate"),
                      QString::number(kRateHz), QStringLiteral("--duration"), QStringLiteral("%1s").arg(kSeconds),
                      QStringLiteral("--unit"), QStringLiteral("BENCH-%1").arg(i % 2), QStringLiteral("--db"), db});
            recorders.push_back(std::move(p));
        }
        std::vector<QString> err(kRecorders);
        auto running = [&] {
            bool any = false;
            for (int i = 0; i < kRecorders; ++i) {
                recorders[i]->waitForFinished(0);
                err[i] += QString::fromUtf8(recorders[i]->readAllStandardError());
                any = any || recorders[i]->state() != QProcess::NotRunning;
            }
            return any;
        };
        // The reader starts once a recorder reports progress, so the file has its schema (a reader of a
        // file no one has created yet is refused, which is not what this tests).
        auto recording = [&] {
            for (const QString &e : err)
                if (e.contains(QLatin1String("record: ")))
                    return true;
            return false;
        };
        while (running() && !recording())
            QTest::qWait(20);

        int reads = 0;
        QStringList readerFailures;
        while (running()) {
            for (const QStringList &args : {QStringList{QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db},
                                            QStringList{QStringLiteral("recordings"), QStringLiteral("--db"), db}}) {
                const CliRun r = runCli(args);
                ++reads;
                if (r.code != 0)
                    readerFailures << args.first() + QStringLiteral(": ") + r.err.trimmed();
            }
        }
        QVERIFY2(readerFailures.isEmpty(), qPrintable(readerFailures.join(QLatin1Char('\n'))));
        QVERIFY(reads > 0);

        std::set<qint64> ids;
        for (int i = 0; i < kRecorders; ++i) {
            QProcess &p = *recorders[i]; // finished: the reader ran until none was left
            err[i] += QString::fromUtf8(p.readAllStandardError());
            QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, qPrintable(err[i]));
            bool ok = false;
            const qint64 id = QString::fromUtf8(p.readAllStandardOutput()).trimmed().split(QLatin1Char('\n')).last().toLongLong(&ok);
            QVERIFY(ok && id > 0);
            ids.insert(id);
        }
        QCOMPARE(int(ids.size()), kRecorders);

        {
            QString e;
            store::OpenOptions o;
            o.create = false;
            auto c = store::Connection::open(db, o, &e);
            QVERIFY2(c, qPrintable(e));
            store::RecordingRepository repo(c->db(), QStringLiteral("test"));
            for (qint64 id : ids) {
                const auto row = repo.byId(id);
                QVERIFY(row);
                QCOMPARE(row->status, store::RecordingStatus::Complete);
                QCOMPARE(row->sampleCount, qint64(kRateHz) * kSeconds);
                QCOMPARE(row->counters.missingSamples, quint64(0));
                QCOMPARE(row->counters.gaps, quint64(0));
                const auto samples = store::RecordingReader(c->db()).readAll(id, &e);
                QVERIFY2(samples, qPrintable(e));
                QCOMPARE(qint64(samples->size()), row->sampleCount);
                QCOMPARE(samples->counter.front(), std::uint64_t(0));
                QVERIFY(contiguous(*samples, 0, samples->size()));
            }
        }
        const CliRun check = runCli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db});
        QVERIFY2(check.code == 0, qPrintable(check.err));
        QVERIFY2(check.out.contains(QStringLiteral("%1 recordings verified").arg(kRecorders)), qPrintable(check.out));
    }
};

QTEST_GUILESS_MAIN(TestCliRecordConcurrent)
#include "tst_cli_record_concurrent.moc"
