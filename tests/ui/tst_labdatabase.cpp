// The bench application's lab database: --db/File menu opening, the remembered path, the first-start
// demo offer and its contents, store errors as one counted notice.
#include "MainWindow.h"
#include "NoticeBar.h"
#include "lab/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QApplication>
#include <QDialog>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

class TestLabDatabase : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init() { QSettings().clear(); }

    void anEmptyDatabaseOffersTheDemoOnceAndRemembersThePath()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        ui::MainWindow w;
        QVERIFY(w.openDatabase(path));
        QCOMPARE(w.database()->path(), path);
        QCOMPARE(ui::LabDatabase::rememberedPath(), path);
        QCOMPARE(w.notices()->key(), QStringLiteral("demo"));
        QVERIFY(w.notices()->isVisibleTo(&w));
        // dismissing it: not offered again for that file
        emit w.notices()->dismissed(QStringLiteral("demo"));
        ui::MainWindow again;
        QVERIFY(again.openDatabase(path));
        QVERIFY(again.notices()->key().isEmpty());
    }

    void theDemoHoldsAUnitASessionAndFourRecordingsWithLabelledFaces()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        ui::MainWindow w;
        QVERIFY(w.openDatabase(path));
        QSignalSpy changed(w.database(), &ui::LabDatabase::changed);
        QSignalSpy done(w.demoBuilder(), &ui::DemoBuilder::finished);
        w.createDemo();
        QVERIFY(done.wait(120000));
        QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        QCOMPARE(changed.count(), 1);
        QVERIFY(!w.database()->isEmpty());
        const auto units = store::UnitRepository(w.database()->db(), QStringLiteral("t")).all();
        QCOMPARE(units.size(), std::size_t(1));
        store::RecordingRepository recs(w.database()->db(), QStringLiteral("t"));
        const auto list = recs.list({});
        QCOMPARE(list.size(), std::size_t(4));
        int withFaces = 0, damaged = 0;
        for (const auto &r : list) {
            QCOMPARE(r.status, QStringLiteral("complete"));
            QVERIFY(r.sessionId && r.stepId);
            const auto seg = recs.segments(r.id);
            if (seg.size() == 6) {
                ++withFaces;
                QCOMPARE(seg.front().label, QStringLiteral("+x"));
                QCOMPARE(seg.back().label, QStringLiteral("-z"));
            }
            damaged += r.source.value(QStringLiteral("damaged")).toBool();
        }
        QCOMPARE(withFaces, 2);
        QCOMPARE(damaged, 2);
        // The steps that hold recordings are done, with a start and an end, as a real run leaves them.
        const auto session = store::SessionRepository(w.database()->db(), QStringLiteral("t")).byId(*list.front().sessionId);
        QVERIFY(session);
        int doneSteps = 0;
        for (const auto &st : session->steps)
            if (st.status == QLatin1String("done")) {
                ++doneSteps;
                QVERIFY2(!st.startedAt.isEmpty() && !st.endedAt.isEmpty() && st.startedAt <= st.endedAt, qPrintable(st.kind));
            }
        QVERIFY(doneSteps >= 2);
        QCOMPARE(w.notices()->key(), QStringLiteral("demo-done"));
    }

    void aStoreErrorIsOneCountedNoticeAndNoDialog()
    {
        QTemporaryDir dir;
        ui::MainWindow w;
        // a directory is no database
        QVERIFY(!w.openDatabase(dir.path()));
        QVERIFY(!w.openDatabase(dir.path()));
        QVERIFY(!w.openDatabase(dir.path()));
        QCOMPARE(w.notices()->key(), QStringLiteral("store"));
        QCOMPARE(w.notices()->count(), 3);
        QVERIFY(w.notices()->text().contains(QStringLiteral("(3×)")));
        for (QWidget *top : QApplication::topLevelWidgets())
            QVERIFY(!qobject_cast<QDialog *>(top) || !top->isVisible());
    }

    void theExecutableOpensTheFileGivenByDbAndRemembersIt()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("given.sqlite"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(IMULAB_GUI_PATH), {QStringLiteral("--db"), path, QStringLiteral("--quit-after"), QStringLiteral("500")});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(err.isEmpty(), qPrintable(err));
        QVERIFY(QFile::exists(path)); // created, with the schema
        // the application's own settings (organisation and application "imulab")
        QCOMPARE(QSettings(QStringLiteral("imulab"), QStringLiteral("imulab")).value(QStringLiteral("database/path")).toString(), path);
    }

    void buildDemoCanBeCancelled()
    {
        QTemporaryDir dir;
        QString error;
        int calls = 0;
        QVERIFY(!ui::buildDemo(dir.filePath(QStringLiteral("c.sqlite")), {}, [&](double) { return ++calls < 3; }, &error));
        QCOMPARE(error, QStringLiteral("cancelled"));
    }
};

QTEST_MAIN(TestLabDatabase)
#include "tst_labdatabase.moc"
