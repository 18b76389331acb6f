// The bench application's lab database: --db/File menu opening, the remembered path, the first-start
// demo offer and its contents, store errors as one counted notice.
#include "MainWindow.h"
#include "NoticeBar.h"
#include "devices/BenchPage.h"
#include "devices/DevicePanel.h"
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "review/ReviewView.h"
#include "units/BrowserModels.h"
#include "units/NotesEditor.h"
#include "units/UnitsBrowser.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QDialog>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace imulab;

namespace {

/// Permission bits stop no write by root, and CI runs the tests as root: while one of these lives, the
/// process is "nobody" (real and effective ids, so access(2) answers for nobody too); the saved set-user-ID
/// keeps root, which the destructor takes back. Run as anyone else, it changes nothing.
class AsUnprivileged
{
public:
    AsUnprivileged()
    {
        if (geteuid() == 0)
            m_dropped = setresgid(kNobody, kNobody, 0) == 0 && setresuid(kNobody, kNobody, 0) == 0;
    }
    ~AsUnprivileged()
    {
        if (m_dropped && setresuid(0, 0, 0) == 0)
            setresgid(0, 0, 0);
    }
    AsUnprivileged(const AsUnprivileged &) = delete;
    AsUnprivileged &operator=(const AsUnprivileged &) = delete;
    [[nodiscard]] static bool active() { return geteuid() != 0; }

private:
    static constexpr uid_t kNobody = 65534;
    bool m_dropped = false;
};

/// A small demo lab database at `path`, closed (WAL folded back), in a folder others may enter.
bool makeDemo(const QString &path, QString *error)
{
    procedure::DemoContents small;
    small.dwellSeconds = 1;
    small.transitionSeconds = 1;
    small.staticSeconds = 3;
    ::chmod(QFile::encodeName(QFileInfo(path).absolutePath()).constData(), 0755);
    return procedure::buildDemo(path, small, {}, error);
}

QByteArray contents(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool anyDialogVisible()
{
    for (QWidget *top : QApplication::topLevelWidgets())
        if (qobject_cast<QDialog *>(top) && top->isVisible())
            return true;
    return false;
}

} // namespace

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
        QSignalSpy done(w.demoBuilder(), &procedure::DemoBuilder::finished);
        w.createDemo();
        QVERIFY(done.wait(120000));
        QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        QCOMPARE(changed.count(), 1);
        QVERIFY(!w.database()->isEmpty());
        const auto units = store::UnitRepository(*w.database()->connection(), QStringLiteral("t")).all();
        QCOMPARE(units.size(), std::size_t(1));
        store::RecordingRepository recs(*w.database()->connection(), QStringLiteral("t"));
        const auto list = recs.list({});
        QCOMPARE(list.size(), std::size_t(4));
        int withFaces = 0, damaged = 0;
        for (const auto &r : list) {
            QCOMPARE(r.status, store::RecordingStatus::Complete);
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
        const auto session = store::SessionRepository(*w.database()->connection(), QStringLiteral("t")).byId(*list.front().sessionId);
        QVERIFY(session);
        int doneSteps = 0;
        for (const auto &st : session->steps)
            if (st.status == store::StepStatus::Done) {
                ++doneSteps;
                QVERIFY2(!st.startedAt.isEmpty() && !st.endedAt.isEmpty() && st.startedAt <= st.endedAt, qPrintable(store::keyword(st.kind)));
            }
        QVERIFY(doneSteps >= 2);
        QCOMPARE(w.notices()->key(), QStringLiteral("demo-done"));
    }

    void aReadOnlyFileOpensReadOnlyWithOneNoticeAndNothingThatWrites()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        QString error;
        QVERIFY2(makeDemo(path, &error), qPrintable(error));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        QVERIFY(::chmod(QFile::encodeName(dir.path()).constData(), 0777) == 0); // only the file is read-only
        const QByteArray before = contents(path);
        {
            AsUnprivileged nobody;
            QVERIFY2(nobody.active(), "running as root, and setresuid() to nobody failed: no read-only case to test");
            ui::MainWindow w;
            QVERIFY(w.openDatabase(path));
            // Said once: one notice, a permanent mark in the status bar.
            QCOMPARE(w.notices()->key(), QStringLiteral("readonly"));
            QCOMPARE(w.notices()->count(), 1);
            QVERIFY(w.notices()->text().contains(QStringLiteral("read-only")));
            auto *mark = w.findChild<QLabel *>(QStringLiteral("readOnlyState"));
            QVERIFY(mark && mark->isVisibleTo(&w));
            // Everything is there to look at.
            ui::UnitsBrowser *units = w.unitsBrowser();
            QVERIFY(units->recordingsModel()->rowCount() > 0);
            // What would write is disabled.
            for (const char *name : {"actionCreateDemo", "actionRecord", "actionSixPosition"})
                QVERIFY2(!w.findChild<QAction *>(QLatin1String(name))->isEnabled(), name);
            for (const char *name : {"deleteRecording", "deleteSession", "deleteUnit", "abortSession"})
                QVERIFY2(!units->findChild<QPushButton *>(QLatin1String(name))->isEnabled(), name);
            QVERIFY(units->unitNotes()->editor()->isReadOnly());
            QVERIFY(units->sessionNotes()->editor()->isReadOnly());
            const auto notesCell = units->recordingsModel()->index(0, ui::RecordingsModel::Notes);
            QVERIFY(!(units->recordingsModel()->flags(notesCell) & Qt::ItemIsEditable));
            QVERIFY(w.benchPage()->devicePanel()->connectDevice()); // the virtual IMU: looking is fine
            QVERIFY(!w.findChild<QPushButton *>(QStringLiteral("recordButton"))->isEnabled());
            w.benchPage()->devicePanel()->disconnectDevice();
            // Asked for anyway (Delete recording → Yes): refused with one line, no store error.
            const int recordings = units->recordingsModel()->rowCount();
            QVERIFY(!units->deleteCurrentRecording(false));
            QVERIFY(!units->saveNotes(QStringLiteral("changed")));
            QVERIFY2(units->outcome().contains(QStringLiteral("read-only")), qPrintable(units->outcome()));
            QCOMPARE(units->recordingsModel()->rowCount(), recordings);
            QCOMPARE(w.notices()->key(), QStringLiteral("readonly"));
            QCOMPARE(w.notices()->count(), 1);
            QVERIFY(!anyDialogVisible());
        }
        QCOMPARE(contents(path), before);
    }

    void aWalDatabaseInAReadOnlyFolderOpensAndReads()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("archive"));
        QVERIFY(QDir().mkpath(folder));
        const QString path = folder + QStringLiteral("/lab.sqlite");
        QString error;
        QVERIFY2(makeDemo(path, &error), qPrintable(error));
        QVERIFY(!QFile::exists(path + QStringLiteral("-wal"))); // closed: the WAL folded back and gone
        QVERIFY(::chmod(QFile::encodeName(dir.path()).constData(), 0755) == 0);
        QVERIFY(::chmod(QFile::encodeName(folder).constData(), 0555) == 0); // no -shm can be created here
        {
            AsUnprivileged nobody;
            QVERIFY2(nobody.active(), "running as root, and setresuid() to nobody failed: no read-only case to test");
            ui::MainWindow w;
            QVERIFY2(w.openDatabase(path), qPrintable(w.notices()->text()));
            QCOMPARE(w.notices()->key(), QStringLiteral("readonly"));
            QVERIFY(w.unitsBrowser()->recordingsModel()->rowCount() > 0);
            // The Review reads through a connection of its own, read-only too.
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QSignalSpy loaded(w.reviewView(), &ui::ReviewView::spanLoaded);
            QVERIFY(w.reviewView()->openRecording(w.unitsBrowser()->recordingsModel()->recording(0).id));
            QVERIFY(loaded.wait(10000));
            QVERIFY(w.reviewView()->detailPoints() > 0);
            QCOMPARE(w.notices()->key(), QStringLiteral("readonly"));
            QCOMPARE(w.notices()->count(), 1);
        }
        QVERIFY(!QFile::exists(path + QStringLiteral("-shm")));
        QVERIFY(::chmod(QFile::encodeName(folder).constData(), 0755) == 0);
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
        QVERIFY(!procedure::buildDemo(dir.filePath(QStringLiteral("c.sqlite")), {}, [&](double) { return ++calls < 3; }, &error));
        QCOMPARE(error, QStringLiteral("cancelled"));
    }
};

QTEST_MAIN(TestLabDatabase)
#include "tst_labdatabase.moc"
