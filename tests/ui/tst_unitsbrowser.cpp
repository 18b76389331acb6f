// The Units tab: the units/sessions/steps/recordings models on the GUI connection, searching, the notes
// of units, sessions and steps edited through the widgets, and confirmed, audited deletions that the
// store refuses when results refer to what would go.
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"
#include "units/BrowserModels.h"
#include "units/NotesEditor.h"
#include "units/UnitsBrowser.h"

#include <QJsonArray>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

class TestUnitsBrowser : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_path;
    QString m_pristine;
    int m_copies = 0;

    /// A private copy of the database as initTestCase left it, for tests that change or delete.
    QString copyOfDemo()
    {
        const QString path = m_dir.filePath(QStringLiteral("copy-%1.sqlite").arg(++m_copies));
        if (!QFile::copy(m_pristine, path))
            qFatal("cannot copy the demo database");
        return path;
    }

    static qint64 count(const ui::LabDatabase &db, const QString &table)
    {
        store::Statement q(db.connection()->db(), QStringLiteral("SELECT count(*) FROM %1").arg(table));
        if (!q.exec() || !q.next())
            qFatal("%s", qPrintable(q.error()));
        return q.value(0).toLongLong();
    }

    static qint64 demoUnit(const ui::LabDatabase &db)
    {
        return store::UnitRepository(*db.connection(), {}).bySerial(QStringLiteral("VIRT-DEMO-01"))->id;
    }

    static QPushButton *button(const ui::UnitsBrowser &b, const char *name)
    {
        auto *p = b.findChild<QPushButton *>(QLatin1String(name));
        if (!p)
            qFatal("no button %s", name);
        return p;
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_path = m_dir.filePath(QStringLiteral("lab.sqlite"));
        procedure::DemoContents small;
        small.dwellSeconds = 2;
        small.transitionSeconds = 1;
        small.staticSeconds = 5;
        QString error;
        QVERIFY2(procedure::buildDemo(m_path, small, {}, &error), qPrintable(error));
        {
            // a second unit to search for
            ui::LabDatabase db;
            QVERIFY(db.open(m_path));
            store::Unit u;
            u.serial = QStringLiteral("AIS-0042");
            u.model = QStringLiteral("AIS402");
            u.manufacturer = QStringLiteral("AXIS");
            u.accelRange = 2 * 9.80665;
            QVERIFY(store::UnitRepository(*db.connection(), QStringLiteral("t")).add(u, &error));
        } // closed, so the file alone holds everything (WAL checkpointed)
        m_pristine = m_dir.filePath(QStringLiteral("pristine.sqlite"));
        QVERIFY(QFile::copy(m_path, m_pristine));
    }

    /// Replaces the editor's text the way a person does, so it counts as an edit.
    static void type(QPlainTextEdit *editor, const QString &text)
    {
        editor->selectAll();
        QTest::keyClicks(editor, text);
    }

    void theModelsShowUnitsSessionsAndRecordingsWithUnits()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::UnitsModel units;
        QVERIFY(units.reload(db.connection()));
        QCOMPARE(units.rowCount(), 2);
        const int aisRow = units.rowOf(store::UnitRepository(*db.connection(), {}).bySerial(QStringLiteral("AIS-0042"))->id);
        QCOMPARE(units.index(aisRow, ui::UnitsModel::AccelRange).data().toString(), QStringLiteral("± 2.0"));
        QVERIFY(units.headerData(ui::UnitsModel::AccelRange, Qt::Horizontal).toString().contains(QStringLiteral("(g)")));
        const qint64 demo = store::UnitRepository(*db.connection(), {}).bySerial(QStringLiteral("VIRT-DEMO-01"))->id;
        ui::SessionsModel sessions;
        QVERIFY(sessions.reload(db.connection(), demo));
        QCOMPARE(sessions.rowCount(), 1);
        QCOMPARE(sessions.index(0, ui::SessionsModel::StepsDone).data().toString(), QStringLiteral("4/8 steps, next: signal tests, before"));
        ui::RecordingsModel recs;
        QVERIFY(recs.reload(db.connection(), demo, sessions.session(0).id));
        QCOMPARE(recs.rowCount(), 4);
        QCOMPARE(recs.index(0, ui::RecordingsModel::Step).data().toString(), QStringLiteral("Six-position test")); // not the keyword
        QCOMPARE(recs.index(0, ui::RecordingsModel::Segments).data().toString(), QStringLiteral("+x -x +y -y +z -z"));
        QCOMPARE(recs.index(1, ui::RecordingsModel::Samples).data().toString(), QLocale().toString(500));
        QVERIFY(recs.headerData(ui::RecordingsModel::Duration, Qt::Horizontal).toString().contains(QStringLiteral("(min)")));
        QVERIFY(!recs.headerData(ui::RecordingsModel::Rate, Qt::Horizontal, Qt::ToolTipRole).toString().isEmpty());
        // Which channels each recording holds (the demo unit has all six).
        QVERIFY(recs.index(0, ui::RecordingsModel::Channels).data().toString().startsWith(QStringLiteral("a xyz · g xyz")));
        QVERIFY(!recs.headerData(ui::RecordingsModel::Channels, Qt::Horizontal, Qt::ToolTipRole).toString().isEmpty());
    }

    void searchFiltersTheUnitsAndNotesAreSavedWithAnAuditEntry()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::UnitsBrowser b(&db);
        QCOMPARE(b.unitsProxy()->rowCount(), 2);
        b.setFilter(QStringLiteral("axis"));
        QCOMPARE(b.unitsProxy()->rowCount(), 1);
        b.setFilter(QStringLiteral("virt"));
        QCOMPARE(b.unitsProxy()->rowCount(), 1);
        b.selectUnit(b.unitsModel()->unit(b.unitsProxy()->mapToSource(b.unitsProxy()->index(0, 0)).row()).id);
        QCOMPARE(b.sessionsModel()->rowCount(), 1);
        QCOMPARE(b.recordingsModel()->rowCount(), 4);
        const qint64 unit = b.currentUnit();
        QVERIFY(b.saveNotes(QStringLiteral("Mounted with M3 screws.")));
        QCOMPARE(store::UnitRepository(*db.connection(), {}).byId(unit)->notes, QStringLiteral("Mounted with M3 screws."));
        const auto audit = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("unit"), unit);
        QVERIFY(!audit.empty());
        QCOMPARE(audit.back().action, QStringLiteral("update"));
        b.setFilter(QStringLiteral("M3 screws"));
        QCOMPARE(b.unitsProxy()->rowCount(), 1);
        b.setFilter(QString());
    }

    void deletingARecordingRemovesItsSamplesAndIsAudited()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::UnitsBrowser b(&db);
        b.selectUnit(store::UnitRepository(*db.connection(), {}).bySerial(QStringLiteral("VIRT-DEMO-01"))->id);
        QCOMPARE(b.recordingsModel()->rowCount(), 4);
        b.selectRecordingRow(3);
        const qint64 id = b.currentRecording();
        QVERIFY(b.deleteCurrentRecording(false));
        QCOMPARE(b.recordingsModel()->rowCount(), 3); // the browser reloaded
        QVERIFY(!store::RecordingRepository(*db.connection(), {}).byId(id));
        const auto audit = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("recording"), id);
        QCOMPARE(audit.back().action, QStringLiteral("delete"));
        QCOMPARE(audit.back().details.value(QStringLiteral("samples")).toInteger(), 500);
    }

    void sessionAndStepNotesAreEditedThroughTheWidgetsAndStored()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        ui::UnitsBrowser b(&db);
        b.resize(1400, 900);
        b.show();
        QVERIFY(QTest::qWaitForWindowExposed(&b));
        QVERIFY(b.selectUnit(demoUnit(db)));
        const qint64 sid = b.currentSession();
        QVERIFY(sid > 0);
        const QString before = store::SessionRepository(*db.connection(), {}).byId(sid)->notes;

        // the session's notes: typed into its editor, stored with its button
        QPlainTextEdit *sessionEdit = b.sessionNotes()->editor();
        QVERIFY(!b.sessionNotes()->saveButton()->isEnabled()); // nothing typed yet
        sessionEdit->moveCursor(QTextCursor::End);
        QTest::keyClicks(sessionEdit, QStringLiteral(" Shaker at 5 g rms."));
        QVERIFY(b.sessionNotes()->saveButton()->isEnabled());
        QTest::mouseClick(b.sessionNotes()->saveButton(), Qt::LeftButton);
        QVERIFY2(b.outcome().contains(QStringLiteral("saved")), qPrintable(b.outcome()));
        QVERIFY(!b.sessionNotes()->saveButton()->isEnabled());
        const QString after = before + QStringLiteral(" Shaker at 5 g rms.");
        QCOMPARE(store::SessionRepository(*db.connection(), {}).byId(sid)->notes, after);
        const auto log = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("session"), sid);
        QCOMPARE(log.back().action, QStringLiteral("update"));
        QCOMPARE(log.back().details.value(QStringLiteral("before")).toObject().value(QStringLiteral("notes")).toString(), before);
        QCOMPARE(log.back().details.value(QStringLiteral("after")).toObject().value(QStringLiteral("notes")).toString(), after);

        // a step's notes: edited in the Notes cell of the steps table, stored on Enter
        QCOMPARE(b.stepsModel()->rowCount(), 8);
        QTableView *steps = b.stepsView();
        const QModelIndex cell = b.stepsModel()->index(3, ui::StepsModel::Notes);
        QCOMPARE(b.stepsModel()->index(3, ui::StepsModel::Kind).data().toString(), QStringLiteral("Vibration"));
        steps->setCurrentIndex(cell);
        steps->edit(cell);
        auto *editor = steps->viewport()->findChild<QLineEdit *>();
        QVERIFY(editor);
        editor->setText(QStringLiteral("2 h random, 5 g rms"));
        QTest::keyClick(editor, Qt::Key_Return); // the delegate commits on the next event-loop turn
        QTRY_VERIFY2(b.outcome().contains(QStringLiteral("step 4 (Vibration) saved")), qPrintable(b.outcome()));
        const qint64 stepId = b.stepsModel()->step(3).id;
        QCOMPARE(store::AuditLog(*db.connection(), {}).entries(QStringLiteral("step"), stepId).back().action, QStringLiteral("update"));

        // a new browser reads both back
        ui::UnitsBrowser again(&db);
        QVERIFY(again.selectUnit(demoUnit(db)));
        QCOMPARE(again.sessionNotes()->text(), after);
        QCOMPARE(again.sessionsModel()->index(0, ui::SessionsModel::Notes).data().toString(), after);
        QCOMPARE(again.stepsModel()->index(3, ui::StepsModel::Notes).data().toString(), QStringLiteral("2 h random, 5 g rms"));
        QCOMPARE(store::SessionRepository(*db.connection(), {}).byId(sid)->steps[3].notes, QStringLiteral("2 h random, 5 g rms"));
        // only the Notes column is editable
        QVERIFY(!(b.stepsModel()->flags(b.stepsModel()->index(3, ui::StepsModel::Status)) & Qt::ItemIsEditable));

        // a recording's notes: the same, audited, and only its Notes cell
        auto *recs = b.recordingsModel();
        QVERIFY(recs->rowCount() > 0);
        const QModelIndex note = recs->index(0, ui::RecordingsModel::Notes);
        QVERIFY(recs->flags(note) & Qt::ItemIsEditable);
        QVERIFY(!(recs->flags(recs->index(0, ui::RecordingsModel::Samples)) & Qt::ItemIsEditable));
        const qint64 recordingId = recs->recording(0).id;
        const QString earlier = recs->recording(0).notes;
        QVERIFY(recs->setData(note, QStringLiteral("cable re-seated at 02:10")));
        QTRY_VERIFY2(b.outcome().contains(QStringLiteral("Notes of recording %1 saved").arg(recordingId)), qPrintable(b.outcome()));
        QCOMPARE(store::RecordingRepository(*db.connection(), {}).byId(recordingId)->notes, QStringLiteral("cable re-seated at 02:10"));
        const auto audit = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("recording"), recordingId);
        QVERIFY(!audit.empty());
        QCOMPARE(audit.back().details.value(QStringLiteral("before")).toObject().value(QStringLiteral("notes")).toString(), earlier);
    }

    void anEditInProgressSurvivesAReloadAndIsSavedWhenLeft()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        ui::UnitsBrowser b(&db);
        const qint64 demo = demoUnit(db);
        QVERIFY(b.selectUnit(demo));
        const qint64 sid = b.currentSession();
        type(b.unitNotes()->editor(), QStringLiteral("typed, not saved yet"));
        type(b.sessionNotes()->editor(), QStringLiteral("session text, not saved yet"));
        db.notifyChanged(); // e.g. a recording finished in the Live tab
        QCOMPARE(b.unitNotes()->text(), QStringLiteral("typed, not saved yet"));
        QCOMPARE(b.sessionNotes()->text(), QStringLiteral("session text, not saved yet"));
        QVERIFY(b.unitNotes()->isModified());
        QVERIFY(store::UnitRepository(*db.connection(), {}).byId(demo)->notes != QStringLiteral("typed, not saved yet"));

        // choosing another unit stores both edits instead of dropping them
        QVERIFY(b.selectUnit(store::UnitRepository(*db.connection(), {}).bySerial(QStringLiteral("AIS-0042"))->id));
        QCOMPARE(store::UnitRepository(*db.connection(), {}).byId(demo)->notes, QStringLiteral("typed, not saved yet"));
        QCOMPARE(store::SessionRepository(*db.connection(), {}).byId(sid)->notes, QStringLiteral("session text, not saved yet"));
        QVERIFY(!b.sessionNotes()->editor()->isEnabled()); // AIS-0042 has no session
        QCoreApplication::processEvents(); // the deferred reload
        QVERIFY(b.selectUnit(demo));
        QCOMPARE(b.unitNotes()->text(), QStringLiteral("typed, not saved yet"));
    }

    void aSessionOpensAsACampaign()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        ui::UnitsBrowser b(&db);
        QVERIFY(b.selectUnit(demoUnit(db)));
        const qint64 sid = b.currentSession();
        QVERIFY(sid > 0);
        QSignalSpy requested(&b, &ui::UnitsBrowser::campaignRequested);
        QVERIFY(button(b, "openCampaign")->isEnabled());
        button(b, "openCampaign")->click();
        QCOMPARE(requested.count(), 1);
        QCOMPARE(requested.first().at(0).toLongLong(), sid);
        QVERIFY(b.deleteCurrentSession(false));
        QVERIFY(!button(b, "openCampaign")->isEnabled()); // no session left to open
    }

    void deletingASessionWithoutResultsRemovesItsRowsAndIsAudited()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        ui::UnitsBrowser b(&db);
        QVERIFY(b.selectUnit(demoUnit(db)));
        const qint64 sid = b.currentSession();
        QCOMPARE(b.recordingsModel()->rowCount(), 4);
        QVERIFY(button(b, "deleteSession")->isEnabled());
        QVERIFY(count(db, QStringLiteral("chunks")) > 0);
        QSignalSpy problems(&b, &ui::UnitsBrowser::problem);
        QVERIFY(b.deleteCurrentSession(false));
        QCOMPARE(problems.count(), 0);
        QCOMPARE(b.sessionsModel()->rowCount(), 0); // the browser reloaded
        QCOMPARE(b.stepsModel()->rowCount(), 0);
        QCOMPARE(b.recordingsModel()->rowCount(), 0);
        QVERIFY(!button(b, "deleteSession")->isEnabled()); // nothing selected now
        QVERIFY(!button(b, "abortSession")->isEnabled());
        QVERIFY(!store::SessionRepository(*db.connection(), {}).byId(sid));
        for (const char *table : {"sessions", "steps", "recordings", "recording_channels", "chunks", "overview", "segments"})
            QVERIFY2(count(db, QLatin1String(table)) == 0, table); // the demo has this one session only
        const auto log = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("session"), sid);
        QCOMPARE(log.back().action, QStringLiteral("delete"));
        QCOMPARE(log.back().details.value(QStringLiteral("recordings")).toArray().size(), 4);
        QCOMPARE(log.back().details.value(QStringLiteral("steps")).toArray().size(), 8);
        QVERIFY(b.outcome().contains(QStringLiteral("deleted")));
    }

    void aDeletionRefusedForResultsLeavesTheDataAndShowsWhy()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        const qint64 demo = demoUnit(db);
        ui::UnitsBrowser b(&db);
        QVERIFY(b.selectUnit(demo));
        const qint64 sid = b.currentSession();
        store::Result r;
        r.kind = store::ResultKind::Allan;
        r.unitId = demo;
        r.sessionId = sid;
        r.inputs = {{b.recordingsModel()->recording(1).id, {}}};
        r.coefficients = {{QStringLiteral("gyro_x.N"), 1.2e-4}};
        QString error;
        QVERIFY2(store::ResultRepository(*db.connection(), QStringLiteral("t")).add(r, &error), qPrintable(error));
        db.notifyChanged();
        QCOMPARE(b.resultsTable()->rowCount(), 1);
        const qint64 chunks = count(db, QStringLiteral("chunks")), audits = count(db, QStringLiteral("audit_log"));

        QSignalSpy problems(&b, &ui::UnitsBrowser::problem);
        QVERIFY(!b.deleteCurrentSession(false));
        QCOMPARE(problems.count(), 1);
        const QString message = problems.takeFirst().at(0).toString();
        QVERIFY2(message.contains(QStringLiteral("holds 1 stored result(s) (#%1)").arg(r.id)), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("mark it aborted")), qPrintable(message));
        QCOMPARE(b.outcome(), message);
        QVERIFY(!b.deleteCurrentUnit(false));
        QCOMPARE(problems.count(), 1);
        QVERIFY(problems.takeFirst().at(0).toString().contains(QStringLiteral("VIRT-DEMO-01")));
        b.selectRecordingRow(1);
        QVERIFY(!b.deleteCurrentRecording(false));
        QCOMPARE(problems.count(), 1);
        // nothing went, and nothing was written
        QCOMPARE(b.sessionsModel()->rowCount(), 1);
        QCOMPARE(b.recordingsModel()->rowCount(), 4);
        QCOMPARE(count(db, QStringLiteral("chunks")), chunks);
        QCOMPARE(count(db, QStringLiteral("audit_log")), audits);

        // what the message offers instead
        QVERIFY(button(b, "abortSession")->isEnabled());
        QVERIFY(b.abortCurrentSession(false));
        QCOMPARE(store::SessionRepository(*db.connection(), {}).byId(sid)->status, store::SessionStatus::Aborted);
        QVERIFY(!button(b, "abortSession")->isEnabled());
    }

    void deletingAUnitRemovesItAndMovesToTheNext()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(copyOfDemo()));
        const qint64 demo = demoUnit(db);
        ui::UnitsBrowser b(&db);
        QVERIFY(b.selectUnit(demo));
        QVERIFY(button(b, "deleteUnit")->isEnabled());
        QVERIFY(b.deleteCurrentUnit(false));
        QCOMPARE(b.unitsModel()->rowCount(), 1);
        QVERIFY(!store::UnitRepository(*db.connection(), {}).byId(demo));
        QCOMPARE(count(db, QStringLiteral("recordings")), 0);
        QCOMPARE(b.unitsModel()->unit(0).serial, QStringLiteral("AIS-0042"));
        QCOMPARE(b.currentUnit(), b.unitsModel()->unit(0).id); // the browser shows what is left
        QCOMPARE(b.sessionsModel()->rowCount(), 0);
        QVERIFY(!button(b, "deleteSession")->isEnabled());
        const auto log = store::AuditLog(*db.connection(), {}).entries(QStringLiteral("unit"), demo);
        QCOMPARE(log.back().action, QStringLiteral("delete"));
        QCOMPARE(log.back().details.value(QStringLiteral("serial")).toString(), QStringLiteral("VIRT-DEMO-01"));
        QCOMPARE(log.back().details.value(QStringLiteral("recordings")).toArray().size(), 4);

        QVERIFY(b.deleteCurrentUnit(false));
        QCOMPARE(b.unitsModel()->rowCount(), 0);
        QVERIFY(!button(b, "deleteUnit")->isEnabled()); // nothing left to select
        QVERIFY(!b.unitNotes()->editor()->isEnabled());
        QVERIFY(!b.deleteCurrentUnit(false));
    }
};

QTEST_MAIN(TestUnitsBrowser)
#include "tst_unitsbrowser.moc"
