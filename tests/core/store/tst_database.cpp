// Opening lab databases: a new file, migrations from every earlier schema version with a backup
// first, a failed migration left at its last good version, refusal of newer and foreign files; many
// openers of one new or old file at once, and writers waiting for each other's lock.
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/Schema.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"
#include "store/sqlite/SqliteEngine.h"

#include <QDir>
#include <QJsonObject>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <atomic>
#include <memory>
#include <vector>

using namespace imulab::store;

namespace {

/// A raw connection that bypasses the store, to build old files and look at them as they are.
class RawFile
{
public:
    explicit RawFile(const QString &path) : m_name(QStringLiteral("raw-%1").arg(++s_count))
    {
        auto db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_name);
        db.setDatabaseName(path);
        db.open();
    }
    ~RawFile()
    {
        QSqlDatabase::database(m_name).close();
        QSqlDatabase::removeDatabase(m_name);
    }
    QSqlDatabase db() const { return QSqlDatabase::database(m_name); }
    QVariant value(const QString &sql) const
    {
        Statement q(db(), sql);
        return q.exec() && q.next() ? q.value(0) : QVariant();
    }
    bool exec(const QString &sql) const
    {
        Statement q(db(), sql);
        return q.exec();
    }
    QStringList schema() const
    {
        Statement q(db(), QStringLiteral("SELECT type || ' ' || name || ': ' || coalesce(sql, '') FROM sqlite_master ORDER BY type, name"));
        QStringList out;
        if (q.exec())
            while (q.next())
                out << q.value(0).toString();
        return out;
    }

private:
    QString m_name;
    static inline int s_count = 0;
};

/// A file at schema `version`, built from the historical steps exactly as released builds wrote it.
void buildAtVersion(const QString &path, int version)
{
    RawFile f(path);
    for (const auto &m : migrations(sqlite::engine())) {
        if (m.version > version)
            break;
        for (const auto &sql : m.statements)
            QVERIFY2(f.exec(sql), qPrintable(sql));
        QString error;
        if (m.after)
            QVERIFY2(m.after(f.db(), &error), qPrintable(error));
        QVERIFY(f.exec(QStringLiteral("PRAGMA user_version = %1").arg(m.version)));
    }
    if (version >= 1)
        QVERIFY(f.exec(QStringLiteral("INSERT INTO units(serial, created_at, updated_at) VALUES('OLD-1', 'x', 'x')")));
}

/// What one of several openers of the same file saw.
struct Opened
{
    bool ok = false;
    QString error;
    OpenReport report;
    int version = -1;
};

/// Opens `path` from `n` threads at once (each with its own connection, as Qt wants) and closes it again.
std::vector<Opened> openAtOnce(const QString &path, int n, const OpenOptions &options)
{
    std::vector<Opened> out(static_cast<std::size_t>(n));
    std::atomic<int> ready{0};
    std::vector<std::unique_ptr<QThread>> threads;
    for (int i = 0; i < n; ++i) {
        threads.emplace_back(QThread::create([&, i] {
            ++ready;
            while (ready.load() < n)
                QThread::yieldCurrentThread();
            Opened &o = out[static_cast<std::size_t>(i)];
            auto c = Connection::open(path, options, &o.error, &o.report);
            o.ok = c != nullptr;
            o.version = c ? c->schemaVersion() : -1;
        }));
        threads.back()->start();
    }
    for (auto &t : threads)
        t->wait();
    return out;
}

/// The SQLite engine with its schema pieces replaced by markers, to see what the generic schema asks for.
class MarkerEngine : public sqlite::SqliteEngine
{
public:
    QString columnType(Column type) const override
    {
        switch (type) {
        case Column::Key: return QStringLiteral("<key>");
        case Column::Integer: return QStringLiteral("<int>");
        case Column::Real: return QStringLiteral("<real>");
        case Column::Boolean: return QStringLiteral("<bool>");
        case Column::Blob: return QStringLiteral("<blob>");
        }
        return {};
    }
    QStringList refusal(const QString &name, const QString &table, Change change, const QString &message) const override
    {
        return {QStringLiteral("<refuse %1 %2 on %3: %4>")
                    .arg(name, change == Change::Update ? QStringLiteral("update") : QStringLiteral("delete"), table, message)};
    }
};

} // namespace

class TestDatabase : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void theGenericSchemaTakesEveryEngineSpecificPieceFromTheEngine()
    {
        // What a server engine must supply: nothing of SQLite's own dialect is left once the pieces are its.
        const MarkerEngine marker;
        QStringList refusals;
        QString all;
        for (const auto &m : migrations(marker))
            for (const auto &sql : m.statements) {
                if (sql.startsWith(QLatin1String("<refuse ")))
                    refusals << sql;
                all += sql + QLatin1Char('\n');
            }
        for (const char *sqliteOnly : {"INTEGER", "REAL", "BLOB", "TRIGGER", "RAISE", "AUTOINCREMENT", "PRAGMA", "${"})
            QVERIFY2(!all.contains(QLatin1String(sqliteOnly)), sqliteOnly);
        QVERIFY(all.contains(QLatin1String("id <key>,")));
        QVERIFY(all.contains(QLatin1String("data <blob> NOT NULL")));
        QVERIFY(all.contains(QLatin1String("has_temperature <bool> NOT NULL DEFAULT 0")));
        QCOMPARE(refusals, (QStringList{
                               QStringLiteral("<refuse results_immutable update on results: results are never edited; store a correction as a new result>"),
                               QStringLiteral("<refuse results_undeletable delete on results: results are never deleted>"),
                               QStringLiteral("<refuse result_inputs_immutable update on result_inputs: result inputs are never edited>"),
                               QStringLiteral("<refuse allan_points_immutable update on allan_points: Allan curves are never edited>"),
                               QStringLiteral("<refuse audit_immutable update on audit_log: the audit log is append-only>"),
                               QStringLiteral("<refuse audit_undeletable delete on audit_log: the audit log is append-only>"),
                               QStringLiteral("<refuse chunks_immutable update on chunks: raw samples are never edited>"),
                               QStringLiteral("<refuse vibration_events_immutable update on vibration_events: the vibration log is "
                                              "append-only; log a correction as a new event>"),
                               QStringLiteral("<refuse vibration_events_undeletable delete on vibration_events: the vibration log is "
                                              "append-only>"),
                               QStringLiteral("<refuse reports_immutable update on reports: an issued report is never edited; make a new one>"),
                               QStringLiteral("<refuse reports_undeletable delete on reports: an issued report is never deleted>")}));
    }

    void aNewFileGetsTheCurrentSchemaInWalWithForeignKeys()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/lab.sqlite"));
        QString error;
        OpenReport report;
        auto c = Connection::open(path, {}, &error, &report);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->schemaVersion(), currentSchemaVersion());
        QCOMPARE(report.versionBefore, 0);
        QVERIFY(report.backupPath.isEmpty()); // nothing to back up in a new file
        Statement mode(c->db(), QStringLiteral("PRAGMA journal_mode"));
        QVERIFY(mode.exec() && mode.next());
        QCOMPARE(mode.value(0).toString(), QStringLiteral("wal"));
        Statement fk(c->db(), QStringLiteral("PRAGMA foreign_keys"));
        QVERIFY(fk.exec() && fk.next());
        QCOMPARE(fk.value(0).toInt(), 1);
        QCOMPARE(c->integrityCheck(), QStringLiteral("ok"));
    }

    void connectionsAreNamedAndRemovedWithTheirOwner()
    {
        QTemporaryDir dir;
        QString error, name;
        {
            auto a = Connection::open(dir.filePath(QStringLiteral("a.sqlite")), {}, &error);
            auto b = Connection::open(dir.filePath(QStringLiteral("a.sqlite")), {}, &error);
            QVERIFY(a && b);
            QVERIFY(a->name() != b->name());
            name = a->name();
            QVERIFY(QSqlDatabase::contains(name));
        }
        QVERIFY(!QSqlDatabase::contains(name));
    }

    void everyEarlierVersionMigratesWithABackupAndKeepsItsData_data()
    {
        QTest::addColumn<int>("version");
        for (int v = 0; v < currentSchemaVersion(); ++v)
            QTest::addRow("from v%d", v) << v;
    }
    void everyEarlierVersionMigratesWithABackupAndKeepsItsData()
    {
        QFETCH(int, version);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.sqlite"));
        buildAtVersion(path, version);
        QString error;
        OpenReport report;
        auto c = Connection::open(path, {}, &error, &report);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(report.versionBefore, version);
        QCOMPARE(report.versionAfter, currentSchemaVersion());
        QCOMPARE(c->schemaVersion(), currentSchemaVersion());
        if (version > 0) {
            QVERIFY(QFile::exists(report.backupPath));
            RawFile backup(report.backupPath);
            QCOMPARE(backup.value(QStringLiteral("PRAGMA user_version")).toInt(), version);
            QVERIFY(UnitRepository(c->db(), QStringLiteral("t")).bySerial(QStringLiteral("OLD-1")));
        }
    }

    void versionsFiveAndSixLetResultsBeSignalTestsAndComparisonsAndStillRefuseOtherKinds()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("v4.sqlite"));
        buildAtVersion(path, 4);
        {
            RawFile f(path); // a version 4 file refuses the kind
            QVERIFY(!f.exec(QStringLiteral("INSERT INTO results(kind, unit_id, parameters, coefficients, inputs_hash, "
                                           "software_version, created_at, created_by) VALUES('signal_test', 1, '{}', '{}', "
                                           "'', '', '', '')")));
        }
        QString error;
        auto c = Connection::open(path, {}, &error);
        QVERIFY2(c, qPrintable(error));
        const auto unit = UnitRepository(c->db(), QStringLiteral("t")).bySerial(QStringLiteral("OLD-1"));
        QVERIFY(unit);
        Result r;
        r.kind = ResultKind::SignalTest;
        r.unitId = unit->id;
        r.parameters = {{QStringLiteral("run"), QJsonObject{{QStringLiteral("name"), QStringLiteral("sine z 0.3 g 6 Hz")}}}};
        const auto id = ResultRepository(c->db(), QStringLiteral("t")).add(r, &error);
        QVERIFY2(id, qPrintable(error));
        QCOMPARE(ResultRepository(c->db(), QStringLiteral("t")).byId(*id)->kind, ResultKind::SignalTest);
        r.kind = ResultKind::Comparison;
        r.parameters = {{QStringLiteral("criteria"), QJsonObject{}}};
        const auto comparison = ResultRepository(c->db(), QStringLiteral("t")).add(r, &error);
        QVERIFY2(comparison, qPrintable(error));
        QCOMPARE(ResultRepository(c->db(), QStringLiteral("t")).byId(*comparison)->kind, ResultKind::Comparison);
        QCOMPARE(c->integrityCheck(), QStringLiteral("ok"));
        c.reset();
        RawFile f(path); // the CHECK is still there for anything else, on a connection opened afresh
        QVERIFY(!f.exec(QStringLiteral("INSERT INTO results(kind, unit_id, parameters, coefficients, inputs_hash, "
                                       "software_version, created_at, created_by) VALUES('coffee', 1, '{}', '{}', '', '', '', '')")));
        QVERIFY(f.value(QStringLiteral("SELECT sql FROM sqlite_schema WHERE name = 'results'")).toString().contains(
            QStringLiteral("'calibration', 'allan', 'signal_test', 'comparison'")));
    }

    void theReleasedVersionOneFixtureOpensUnchanged()
    {
        // A file written by the first release: its schema must still be what version 1 creates,
        // or someone edited a released migration step instead of adding one.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("v1.sqlite"));
        QVERIFY(QFile::copy(QStringLiteral(IMULAB_STORE_FIXTURES "/v1.sqlite"), path));
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
        QStringList fixtureSchema;
        {
            RawFile raw(path);
            QCOMPARE(raw.value(QStringLiteral("PRAGMA user_version")).toInt(), 1);
            fixtureSchema = raw.schema();
        }
        const QString fresh = dir.filePath(QStringLiteral("fresh.sqlite"));
        buildAtVersion(fresh, 1);
        QCOMPARE(fixtureSchema, RawFile(fresh).schema());
        QString error;
        auto c = Connection::open(path, {}, &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->integrityCheck(), QStringLiteral("ok"));
        // Every table holds rows, so a future migration is tested on all of them.
        for (const char *table : {"units", "sessions", "steps", "recordings", "recording_channels", "chunks", "overview",
                                  "segments", "results", "result_inputs", "allan_points", "audit_log"}) {
            Statement q(c->db(), QStringLiteral("SELECT count(*) FROM %1").arg(QLatin1String(table)));
            QVERIFY(q.exec() && q.next());
            QVERIFY2(q.value(0).toInt() > 0, table);
        }
        const auto result = ResultRepository(c->db(), QStringLiteral("t")).byId(1);
        QVERIFY(result);
        QCOMPARE(result->allanCurve.size(), std::size_t(1));
        QCOMPARE(result->inputs[0].contentHash, RecordingRepository(c->db(), QStringLiteral("t")).byId(1)->contentHash);
        QString verifyError;
        QVERIFY2(RecordingReader(c->db()).verify(1, &verifyError), qPrintable(verifyError));
        QCOMPARE(RecordingReader(c->db()).readAll(1, &verifyError)->size(), std::size_t(50));
    }

    void aFailedMigrationLeavesTheFileAtItsLastVersion()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        buildAtVersion(path, currentSchemaVersion());
        std::vector<Migration> steps = migrations(sqlite::engine());
        const int next = currentSchemaVersion() + 1;
        steps.push_back({next, QStringLiteral("broken"),
                         {QStringLiteral("CREATE TABLE firmware(id INTEGER PRIMARY KEY)"), QStringLiteral("CREATE TABLE")}});
        OpenOptions o;
        o.migrations = &steps;
        QString error;
        OpenReport report;
        QVERIFY(!Connection::open(path, o, &error, &report));
        QVERIFY2(error.contains(QStringLiteral("version %1").arg(next)), qPrintable(error));
        QVERIFY(QFile::exists(report.backupPath));
        RawFile raw(path);
        QCOMPARE(raw.value(QStringLiteral("PRAGMA user_version")).toInt(), currentSchemaVersion());
        QCOMPARE(raw.value(QStringLiteral("SELECT count(*) FROM sqlite_master WHERE name = 'firmware'")).toInt(), 0);
        QCOMPARE(raw.value(QStringLiteral("SELECT serial FROM units")).toString(), QStringLiteral("OLD-1"));
    }

    void aNewStepAppliesOnTopOfTheData()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        buildAtVersion(path, currentSchemaVersion());
        std::vector<Migration> steps = migrations(sqlite::engine());
        steps.push_back({currentSchemaVersion() + 1, QStringLiteral("firmware"),
                         {QStringLiteral("ALTER TABLE units ADD COLUMN firmware TEXT NOT NULL DEFAULT ''")}});
        OpenOptions o;
        o.migrations = &steps;
        QString error;
        auto c = Connection::open(path, o, &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->schemaVersion(), currentSchemaVersion() + 1);
        Statement q(c->db(), QStringLiteral("SELECT serial, firmware FROM units"));
        QVERIFY(q.exec() && q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("OLD-1"));
    }

    void aFileFromANewerVersionIsRefusedAndLeftAlone()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.sqlite"));
        buildAtVersion(path, currentSchemaVersion());
        {
            RawFile raw(path);
            QVERIFY(raw.exec(QStringLiteral("PRAGMA user_version = %1").arg(currentSchemaVersion() + 3)));
        }
        QString error;
        QVERIFY(!Connection::open(path, {}, &error));
        QVERIFY2(error.contains(QLatin1String("newer imulab")), qPrintable(error));
        QVERIFY(error.contains(QString::number(currentSchemaVersion() + 3)));
        QCOMPARE(RawFile(path).value(QStringLiteral("PRAGMA user_version")).toInt(), currentSchemaVersion() + 3);
        QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.bak")}).size(), 0);
    }

    void anOlderFileIsNotMigratedWhenMigrationIsOff()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.sqlite"));
        buildAtVersion(path, currentSchemaVersion());
        {
            RawFile raw(path);
            QVERIFY(raw.exec(QStringLiteral("PRAGMA user_version = 0")));
            QVERIFY(raw.exec(QStringLiteral("DROP TABLE audit_log")));
        }
        OpenOptions o;
        o.migrate = false;
        QString error;
        QVERIFY(!Connection::open(path, o, &error)); // version 0 with tables: not ours
        QVERIFY2(error.contains(QLatin1String("not an imulab database")), qPrintable(error));
    }

    void foreignAndDamagedFilesAreRefused()
    {
        QTemporaryDir dir;
        const QString garbage = dir.filePath(QStringLiteral("garbage.sqlite"));
        QFile f(garbage);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8192, 'x'));
        f.close();
        QString error;
        QVERIFY(!Connection::open(garbage, {}, &error));
        QVERIFY2(error.contains(garbage), qPrintable(error));

        OpenOptions noCreate;
        noCreate.create = false;
        QVERIFY(!Connection::open(dir.filePath(QStringLiteral("missing.sqlite")), noCreate, &error));
        QVERIFY(error.contains(QLatin1String("no such database")));
    }

    void aNewFileOpenedByManyAtOnceGetsItsSchemaOnce()
    {
        // Several recorders started together on a new lab file: a few rounds, the race is in the first moments.
        for (int round = 0; round < 5; ++round) {
            QTemporaryDir dir;
            const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
            const auto opened = openAtOnce(path, 6, {});
            int creators = 0;
            for (const Opened &o : opened) {
                QVERIFY2(o.ok, qPrintable(o.error));
                QCOMPARE(o.version, currentSchemaVersion());
                creators += o.report.versionBefore == 0 ? 1 : 0;
            }
            QCOMPARE(creators, 1);
            QCOMPARE(RawFile(path).value(QStringLiteral("PRAGMA integrity_check")).toString(), QStringLiteral("ok"));
            QVERIFY(!QFile::exists(path + QStringLiteral(".schema.lock")));
        }
    }

    void anOlderFileOpenedByManyAtOnceIsMigratedOnceWithOneBackup()
    {
        std::vector<Migration> steps = migrations(sqlite::engine());
        steps.push_back({currentSchemaVersion() + 1, QStringLiteral("firmware"),
                         {QStringLiteral("ALTER TABLE units ADD COLUMN firmware TEXT NOT NULL DEFAULT ''")}});
        OpenOptions o;
        o.migrations = &steps;
        for (int round = 0; round < 3; ++round) {
            QTemporaryDir dir;
            const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
            buildAtVersion(path, currentSchemaVersion());
            const auto opened = openAtOnce(path, 6, o);
            QStringList backups;
            for (const Opened &each : opened) {
                QVERIFY2(each.ok, qPrintable(each.error)); // a second ALTER would fail: duplicate column
                QCOMPARE(each.version, currentSchemaVersion() + 1);
                if (!each.report.backupPath.isEmpty())
                    backups << each.report.backupPath;
            }
            QCOMPARE(backups.size(), 1);
            QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.bak")}).size(), 1);
            QCOMPARE(RawFile(backups.first()).value(QStringLiteral("PRAGMA user_version")).toInt(), currentSchemaVersion());
            QCOMPARE(RawFile(path).value(QStringLiteral("SELECT serial || firmware FROM units")).toString(), QStringLiteral("OLD-1"));
        }
    }

    void aWriterThatLooksBeforeItWritesWaitsForAnotherOne()
    {
        // Two recorders of a new unit: the second looks the serial up while the first is adding it, and
        // must find it once the first commits (not add it again, nor give up after the busy timeout).
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        QString error;
        auto c = Connection::open(path, {}, &error);
        QVERIFY2(c, qPrintable(error));
        std::atomic<bool> holding{false};
        qint64 addedId = 0;
        QString addError;
        std::unique_ptr<QThread> first(QThread::create([&] {
            auto own = Connection::open(path, {}, &addError);
            if (!own)
                return;
            {
                Transaction tx(own->db());
                Unit u;
                u.serial = QStringLiteral("BENCH-1");
                if (!tx.active() || !UnitRepository(own->db(), QStringLiteral("first")).add(u, &addError))
                    return;
                holding = true;
                QThread::msleep(kBusyTimeoutMs + 1000);
                if (tx.commit(&addError))
                    addedId = u.id;
            }
        }));
        first->start();
        QTRY_VERIFY(holding || first->isFinished());
        QVERIFY2(holding, qPrintable(addError));
        const auto found = UnitRepository(c->db(), QStringLiteral("second")).findOrAdd(QStringLiteral("BENCH-1"), &error);
        first->wait();
        QVERIFY2(addedId > 0, qPrintable(addError));
        QVERIFY2(found, qPrintable(error));
        QCOMPARE(found->id, addedId);
        Statement count(c->db(), QStringLiteral("SELECT count(*) FROM units"));
        QVERIFY(count.exec() && count.next());
        QCOMPARE(count.value(0).toInt(), 1);
    }

    void theDefaultDatabaseIsTheGuisAppDataFile()
    {
        QVERIFY(defaultDatabasePath().endsWith(QLatin1String("/imulab/imulab/imulab.sqlite")));
    }

    void aNewFileHasLargePagesAnOlderOneKeepsItsOwn()
    {
        // 64 KiB pages keep a chunk of samples in one page (the 12 h read touches a sixteenth of
        // the pages); a file made before keeps its page size.
        QTemporaryDir dir;
        QString error;
        {
            auto c = Connection::open(dir.filePath(QStringLiteral("new.sqlite")), {}, &error);
            QVERIFY2(c, qPrintable(error));
            Statement q(c->db(), QStringLiteral("PRAGMA page_size"));
            QVERIFY(q.exec() && q.next());
            QCOMPARE(q.value(0).toInt(), 65536);
        }
        const QString old = dir.filePath(QStringLiteral("old.sqlite"));
        {
            QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("raw-old"));
            raw.setDatabaseName(old);
            QVERIFY(raw.open());
            QSqlQuery(raw).exec(QStringLiteral("PRAGMA page_size = 4096"));
            QSqlQuery(raw).exec(QStringLiteral("CREATE TABLE t(x)"));
            QSqlQuery(raw).exec(QStringLiteral("DROP TABLE t"));
            raw.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw-old"));
        auto c = Connection::open(old, {}, &error);
        QVERIFY2(c, qPrintable(error));
        Statement q(c->db(), QStringLiteral("PRAGMA page_size"));
        QVERIFY(q.exec() && q.next());
        QCOMPARE(q.value(0).toInt(), 4096);
    }
};

QTEST_GUILESS_MAIN(TestDatabase)
#include "tst_database.moc"
