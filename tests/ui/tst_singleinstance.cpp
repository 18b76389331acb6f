// One window per lab database: a second SingleInstance on the same file delivers its message to the
// first, one on another file does not; the real imulab started twice on one database ends the second
// start at once, saying why; a session-transfer file given to the window is imported and said so.
#include "MainWindow.h"
#include "NoticeBar.h"
#include "SingleInstance.h"
#include "TestSupport.h"
#include "lab/LabDatabase.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>

using namespace imulab;

class TestSingleInstance : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void aSecondStartOnTheSameDatabaseReachesTheFirst()
    {
        const QString db = m_dir.filePath(QStringLiteral("lab.sqlite"));
        ui::SingleInstance first(db);
        QVERIFY(!first.forward({QStringLiteral("raise")})); // nobody holds it yet
        QString why;
        QVERIFY2(first.listen(&why), qPrintable(why));
        QSignalSpy received(&first, &ui::SingleInstance::messageReceived);
        // The same file under another spelling is the same database.
        ui::SingleInstance second(m_dir.path() + QStringLiteral("/./lab.sqlite"));
        QCOMPARE(second.serverName(), first.serverName());
        QVERIFY(second.forward({QStringLiteral("raise"), QStringLiteral("/data/AIS-0042.imulab")}));
        QVERIFY(received.wait(5000));
        QCOMPARE(received.first().first().toStringList(), (QStringList{QStringLiteral("raise"), QStringLiteral("/data/AIS-0042.imulab")}));
        ui::SingleInstance other(m_dir.filePath(QStringLiteral("other.sqlite")));
        QVERIFY(other.serverName() != first.serverName());
        QVERIFY(!other.forward({QStringLiteral("raise")}));
    }

    void theRealAppEndsASecondStartAndSaysWhy()
    {
        const QString db = m_dir.filePath(QStringLiteral("app.sqlite"));
        QProcess first;
        first.start(QStringLiteral(IMULAB_GUI_PATH), {QStringLiteral("--db"), db, QStringLiteral("--quit-after"), QStringLiteral("15000")});
        QVERIFY(first.waitForStarted());
        // Wait until the first window listens (its database file exists by then).
        QElapsedTimer t;
        t.start();
        while (!ui::SingleInstance(db).forward({QStringLiteral("ping")}) && t.elapsed() < 10000)
            QTest::qWait(100);
        QProcess second;
        second.start(QStringLiteral(IMULAB_GUI_PATH), {QStringLiteral("--db"), db, QStringLiteral("--quit-after"), QStringLiteral("15000")});
        QVERIFY(second.waitForFinished(10000)); // it did not open a window of its own
        QCOMPARE(second.exitCode(), 0);
        QVERIFY2(QString::fromUtf8(second.readAllStandardError()).contains(QLatin1String("is already open in another window")),
                 "the second start says why it ends");
        first.kill();
        first.waitForFinished();
    }

    void aSessionFileGivenToTheWindowIsImported()
    {
        // A campaign made elsewhere, exported as a session-transfer file.
        const QString elsewhere = m_dir.filePath(QStringLiteral("bench.sqlite"));
        const QString file = m_dir.filePath(QStringLiteral("AIS-0099.imulab"));
        auto r = test::runCli({"campaign", "new", "--unit", "AIS-0099", "--template", "quick", "--db", elsewhere});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = test::runCli({"export", "--session", r.lastLine(), "-o", file, "--db", elsewhere});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        ui::MainWindow w;
        QVERIFY(w.openDatabase(m_dir.filePath(QStringLiteral("lab2.sqlite"))));
        QVERIFY(w.importSessionFile(file));
        const auto labels = w.notices()->findChildren<QLabel *>();
        bool said = false;
        for (const auto *l : labels)
            said = said || l->text().contains(QLatin1String("Imported from"));
        QVERIFY(said);
        QVERIFY(!w.importSessionFile(m_dir.filePath(QStringLiteral("absent.imulab"))));
    }
};

QTEST_MAIN(TestSingleInstance)
#include "tst_singleinstance.moc"
