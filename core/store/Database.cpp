#include "store/Database.h"

#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/Sql.h"

#include <QAtomicInteger>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLockFile>
#include <QStandardPaths>
#include <QThread>

#include <map>
#include <mutex>

Q_LOGGING_CATEGORY(lcStore, "imulab.store", QtInfoMsg)

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::Connection", s); }

/// How long an opener waits for another one creating or migrating the schema (a migration backs up
/// the whole database first).
constexpr int kSchemaLockWaitMs = 120000;

QString uniqueConnectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("imulab.store.%1").arg(counter.fetchAndAddRelaxed(1));
}

/// Applies every step newer than the database, each in its own transaction with its version, so a
/// failure leaves it at the last version that completed. Runs under the schema lock, so the backup is
/// made once; each step still re-reads the version under the write lock, in case an imulab that
/// predates the schema lock migrated meanwhile.
bool migrate(const Engine &engine, const QSqlDatabase &db, const QString &path, const std::vector<Migration> &steps,
             int from, OpenReport &report, QString *error)
{
    const bool existing = from > 0; // a new file is created, not migrated: nothing to say about it
    if (existing) {
        const auto backup = engine.backup(db, path, from, error);
        if (!backup)
            return false;
        report.backupPath = *backup;
        qCInfo(lcStore) << "backed up" << path << "to" << *backup << "before migrating from version" << from;
    }
    for (const auto &step : steps) {
        if (step.version <= from)
            continue;
        auto failed = [&](const QString &why) {
            return fail(error, tr("%1: migration to schema version %2 failed, file left at version %3: %4")
                                   .arg(path).arg(step.version).arg(from).arg(why));
        };
        Transaction tx(db);
        if (!tx.active())
            return failed(tx.error());
        QString e;
        const auto now = engine.schemaState(db, &e);
        if (!now)
            return failed(e);
        if (now->version >= step.version) {
            from = now->version;
            continue;
        }
        for (const auto &sql : step.statements) {
            Statement s(db, sql);
            if (!s.exec())
                return failed(s.error());
        }
        if (step.after && !step.after(db, &e))
            return failed(e);
        if (!engine.setSchemaVersion(db, step.version, &e) || !tx.commit(&e))
            return failed(e);
        if (existing)
            qCInfo(lcStore) << path << "migrated to schema version" << step.version;
        from = step.version;
    }
    report.versionAfter = from;
    return true;
}

/// Waits for the schema lock, polling, until this opener holds it (`lock` set, `state` read again under
/// it) or someone else has brought the database to `target` (`lock` empty, `state` the new one).
bool awaitSchemaTurn(const Engine &engine, const QSqlDatabase &db, const QString &path, int target,
                     std::unique_ptr<SchemaLock> &lock, SchemaState &state, QString *error)
{
    lock = engine.schemaLock(path);
    QElapsedTimer waited;
    waited.start();
    for (;;) {
        const SchemaLock::Attempt attempt = lock->tryLock();
        if (attempt == SchemaLock::Attempt::Failed)
            return fail(error, tr("%1: cannot create the lock file %2").arg(path, lock->name()));
        QString e;
        const auto now = engine.schemaState(db, &e);
        if (!now)
            return fail(error, engine.unreadable(path, e));
        state = *now;
        if (attempt == SchemaLock::Attempt::Taken)
            return true;
        if (state.version >= target) {
            lock.reset();
            return true;
        }
        if (waited.elapsed() > kSchemaLockWaitMs)
            return fail(error, tr("%1: another imulab has been creating or migrating its schema for over %2 s (it holds %3)")
                                   .arg(path).arg(kSchemaLockWaitMs / 1000).arg(lock->name()));
        QThread::msleep(20);
    }
}

/// A recording still `recording` whose writer no longer holds its lock was cut short by a crash.
bool recover(const QSqlDatabase &db, const QString &path, OpenReport &report, QString *error)
{
    Statement open(db, QStringLiteral("SELECT id FROM recordings WHERE status = 'recording'"));
    if (!open.exec())
        return fail(error, open.error());
    std::vector<qint64> candidates;
    while (open.next())
        candidates.push_back(open.value(0).toLongLong());
    RecordingRepository recordings(db, defaultActor());
    Statement status(db, QStringLiteral("SELECT status FROM recordings WHERE id = ?"));
    for (qint64 id : candidates) {
        QLockFile lock(recordingLockPath(path, id));
        lock.setStaleLockTime(0); // only a dead writer's lock is stale, however old a live one is
        if (!lock.tryLock(0))
            continue; // a live writer (this process or another) still owns it
        Transaction tx(db);
        if (!tx.active())
            return fail(error, tr("%1: cannot recover recording %2: %3").arg(path).arg(id).arg(tx.error()));
        // Its writer may have closed it, and let go of the lock, since the query above.
        if (!status.exec({id}))
            return fail(error, status.error());
        const bool stillOpen = status.next() && status.value(0).toString() == keyword(RecordingStatus::Recording);
        status.query().finish();
        if (!stillOpen)
            continue;
        QString e;
        if (!recordings.seal(id, RecordingStatus::Interrupted, tr("the writer stopped without closing the recording"),
                             QStringLiteral("recover"), &e) ||
            !tx.commit(&e))
            return fail(error, tr("%1: cannot recover recording %2: %3").arg(path).arg(id).arg(e));
        lock.unlock();
        report.recovered.push_back(id);
        qCWarning(lcStore) << "recording" << id << "in" << path << "was left open by a crash; marked interrupted";
    }
    return true;
}

} // namespace

std::unique_ptr<Connection> Connection::open(const QString &path, const OpenOptions &options, QString *error,
                                             OpenReport *reportOut)
{
    OpenReport localReport;
    OpenReport &report = reportOut ? *reportOut : localReport;
    const Engine &engine = engineFor(path);
    const std::vector<Migration> steps = options.migrations ? *options.migrations : migrations(engine);
    const int target = steps.back().version;

    if (!engine.exists(path)) {
        if (!options.create || options.readOnly) {
            fail(error, tr("%1: no such database").arg(path));
            return nullptr;
        }
        if (!engine.prepareLocation(path, error))
            return nullptr;
    }

    std::unique_ptr<Connection> c(new Connection(engine, uniqueConnectionName(), path));
    c->m_readOnly = options.readOnly;
    auto state = engine.connect(c->m_name, path, options, error);
    if (!state)
        return nullptr;
    const QSqlDatabase db = c->db();
    setLockPatience(db, static_cast<int>(options.lockPatienceSeconds * 1000));
    auto refused = [&](const SchemaState &now) {
        if (now.version > target)
            return !fail(error, tr("%1 was written by a newer imulab (schema version %2; this version reads up to %3). "
                                   "Open it with that newer imulab; it is left untouched.")
                                    .arg(path).arg(now.version).arg(target));
        if (now.version == 0 && now.tables > 0)
            return !fail(error, engine.notALabDatabase(path));
        return false;
    };
    if (refused(*state))
        return nullptr;
    if (state->version == 0 && state->tables == 0) {
        if (!options.create || options.readOnly) {
            fail(error, tr("%1 is an empty file, not a lab database; only a command that records or imports creates one")
                            .arg(path));
            return nullptr;
        }
        report.created = true;
    }
    if (options.readOnly) {
        // Nothing below may write: no schema lock, no journal switch, no migration, no recovery.
        if (state->version < target) {
            fail(error, tr("%1 is read-only and has schema version %2; this imulab needs version %3, and migrating "
                           "would write to it. Open a writable copy.").arg(path).arg(state->version).arg(target));
            return nullptr;
        }
        report.versionBefore = report.versionAfter = state->version;
        engine.opened(path);
        return c;
    }
    // Someone else may be creating or migrating this database right now (several recorders started at
    // once): one opener at a time does it, the others wait until it is done or their turn comes.
    std::unique_ptr<SchemaLock> schemaLock;
    if (state->version < target &&
        (!awaitSchemaTurn(engine, db, path, target, schemaLock, *state, error) || refused(*state)))
        return nullptr;
    report.versionBefore = report.versionAfter = state->version;
    if (state->version == 0 && state->tables == 0 && options.create && !engine.prepareEmpty(db, path, error))
        return nullptr;
    if (!engine.configure(db, path, options, error))
        return nullptr;
    if (report.versionBefore < target) {
        if (!options.migrate) {
            fail(error, tr("%1 has schema version %2 and needs migrating to %3: run 'imulab-cli db migrate --db %1'")
                            .arg(path).arg(report.versionBefore).arg(target));
            return nullptr;
        }
        if (!migrate(engine, db, path, steps, report.versionBefore, report, error))
            return nullptr;
    }
    schemaLock.reset();
    if (options.recover && !recover(db, path, report, error))
        return nullptr;
    if (report.created)
        qCDebug(lcStore) << "created a new lab database" << path;
    engine.opened(path);
    return c;
}

Connection::~Connection()
{
    {
        QSqlDatabase db = QSqlDatabase::database(m_name, false);
        m_engine->closing(db, m_path, m_readOnly);
        db.close();
    }
    QSqlDatabase::removeDatabase(m_name);
}

QSqlDatabase Connection::db() const { return QSqlDatabase::database(m_name, false); }

int Connection::schemaVersion() const
{
    const auto state = m_engine->schemaState(db(), nullptr);
    return state ? state->version : -1;
}

QString Connection::integrityCheck() const { return m_engine->integrityCheck(db()); }

std::optional<std::vector<DanglingReference>> Connection::danglingReferences(QString *error) const
{
    return m_engine->danglingReferences(db(), error);
}

qint64 Connection::sizeOnDisk() const { return m_engine->sizeOnDisk(m_path); }

std::vector<std::pair<QString, qint64>> Connection::rowCounts() const
{
    std::vector<std::pair<QString, qint64>> out;
    for (const char *table : {"units", "sessions", "steps", "recordings", "chunks", "segments", "results", "audit_log"}) {
        // The table names are our own constants, not input.
        Statement q(db(), QStringLiteral("SELECT count(*) FROM %1").arg(QLatin1String(table)));
        out.emplace_back(QLatin1String(table), q.exec() && q.next() ? q.value(0).toLongLong() : -1);
    }
    return out;
}

QString defaultDatabasePath()
{
    // AppDataLocation is <data>/<org>/<app>; imulab-cli's own application name would give another folder.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    return data + QStringLiteral("/imulab/imulab/imulab.sqlite");
}

void removeDatabase(const QString &location) { engineFor(location).remove(location); }

QString defaultActor()
{
    QString user = qEnvironmentVariable("USER");
    if (user.isEmpty())
        user = qEnvironmentVariable("LOGNAME");
    return user.isEmpty() ? QStringLiteral("unknown") : user;
}

QString recordingLockPath(const QString &databasePath, qint64 recordingId)
{
    return QFileInfo(databasePath).absoluteFilePath() + QStringLiteral(".recording-%1.lock").arg(recordingId);
}

namespace {

/// Locks of new recordings whose writer has not started yet, by lock file.
struct HeldLocks
{
    std::mutex mutex;
    std::map<QString, std::unique_ptr<QLockFile>> locks;
};

HeldLocks &heldLocks()
{
    static HeldLocks held;
    return held;
}

} // namespace

bool holdRecordingLock(const QString &databasePath, qint64 recordingId, QString *error)
{
    const QString file = recordingLockPath(databasePath, recordingId);
    HeldLocks &held = heldLocks();
    std::lock_guard guard(held.mutex);
    if (held.locks.count(file))
        return true;
    auto lock = std::make_unique<QLockFile>(file);
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0))
        return fail(error, tr("%1: cannot take the lock %2 of the new recording").arg(databasePath, file));
    held.locks.emplace(file, std::move(lock));
    return true;
}

std::unique_ptr<QLockFile> takeRecordingLock(const QString &databasePath, qint64 recordingId)
{
    HeldLocks &held = heldLocks();
    std::lock_guard guard(held.mutex);
    const auto it = held.locks.find(recordingLockPath(databasePath, recordingId));
    if (it == held.locks.end())
        return nullptr;
    auto lock = std::move(it->second);
    held.locks.erase(it);
    return lock;
}

void releaseRecordingLock(const QString &databasePath, qint64 recordingId)
{
    HeldLocks &held = heldLocks();
    std::lock_guard guard(held.mutex);
    held.locks.erase(recordingLockPath(databasePath, recordingId));
}

} // namespace imulab::store
