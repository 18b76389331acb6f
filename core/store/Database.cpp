#include "store/Database.h"

#include "store/RecordingRepository.h"
#include "store/Sql.h"
#include "platform/OutputFile.h"

#include <QAtomicInteger>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLockFile>
#include <QStandardPaths>
#include <QThread>
#include <QUrl>

#include <map>
#include <mutex>
#include <optional>

Q_LOGGING_CATEGORY(lcStore, "imulab.store", QtInfoMsg)

namespace imulab::store {

namespace {

constexpr int kPageSize = 65536; // SQLite's largest

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::Connection", s); }

/// How long an opener waits for another one creating or migrating the schema (a migration backs up
/// the whole file first).
constexpr int kSchemaLockWaitMs = 120000;

QString uniqueConnectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("imulab.store.%1").arg(counter.fetchAndAddRelaxed(1));
}

QVariant pragma(const QSqlDatabase &db, const QString &sql, QString *error)
{
    Statement q(db, sql);
    if (!q.exec() || !q.next()) {
        fail(error, q.error().isEmpty() ? tr("no answer to %1").arg(sql) : q.error());
        return {};
    }
    return q.value(0);
}

/// What a file holds before anything is changed.
struct FileState
{
    int version = 0;
    int tables = 0;
};

/// user_version and the table count in one statement, so from one snapshot: a creator elsewhere
/// commits its tables and its version together.
std::optional<FileState> fileState(const QSqlDatabase &db, QString *error)
{
    Statement q(db, QStringLiteral("SELECT (SELECT user_version FROM pragma_user_version), "
                                   "(SELECT count(*) FROM sqlite_master WHERE type = 'table')"));
    if (!q.exec() || !q.next()) {
        fail(error, q.error());
        return std::nullopt;
    }
    return FileState{q.value(0).toInt(), q.value(1).toInt()};
}

QString schemaLockPath(const QString &path) { return QFileInfo(path).absoluteFilePath() + QStringLiteral(".schema.lock"); }

QString backupName(const QString &path, int version)
{
    const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString candidate = QStringLiteral("%1.v%2-%3.bak").arg(path).arg(version).arg(stamp);
    for (int i = 2; QFileInfo::exists(candidate); ++i)
        candidate = QStringLiteral("%1.v%2-%3-%4.bak").arg(path).arg(version).arg(stamp).arg(i);
    return candidate;
}

/// Applies every step newer than the file, each in its own transaction with its user_version,
/// so a failure leaves the file at the last version that completed. Runs under the schema lock, so
/// the backup is made once; each step still re-reads the version under the write lock, in case an
/// imulab that predates the schema lock migrated meanwhile.
bool migrate(const QSqlDatabase &db, const QString &path, const std::vector<Migration> &steps, int from,
             OpenReport &report, QString *error)
{
    if (from > 0) {
        // A copy of the file as it was, in one consistent snapshot, before anything changes.
        const QString backup = backupName(path, from);
        Statement vacuum(db, QStringLiteral("VACUUM INTO ?"));
        if (!vacuum.exec({backup}))
            return fail(error, tr("%1: cannot write the backup copy %2 before migrating: %3").arg(path, backup, vacuum.error()));
        report.backupPath = backup;
        qCInfo(lcStore) << "backed up" << path << "to" << backup << "before migrating from version" << from;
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
        const auto now = fileState(db, &e);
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
        // PRAGMA takes no bound values; the version is our own integer, never outside input.
        Statement version(db, QStringLiteral("PRAGMA user_version = %1").arg(step.version));
        QString commitError;
        if (!version.exec() || !tx.commit(&commitError))
            return failed(version.error().isEmpty() ? commitError : version.error());
        if (from > 0)
            qCInfo(lcStore) << path << "migrated to schema version" << step.version;
        from = step.version;
    }
    report.versionAfter = from;
    return true;
}

/// Waits for the schema lock, polling, until this opener holds it (`lock` set, `state` read again under
/// it) or someone else has brought the file to `target` (`lock` empty, `state` the new one).
bool awaitSchemaTurn(const QSqlDatabase &db, const QString &path, int target, std::unique_ptr<QLockFile> &lock,
                     FileState &state, QString *error)
{
    const QString lockPath = schemaLockPath(path);
    lock = std::make_unique<QLockFile>(lockPath);
    lock->setStaleLockTime(0); // only a dead opener's lock is stale, however long a migration takes
    QElapsedTimer waited;
    waited.start();
    for (;;) {
        const bool mine = lock->tryLock(0);
        if (!mine && lock->error() != QLockFile::LockFailedError)
            return fail(error, tr("%1: cannot create the lock file %2").arg(path, lockPath));
        QString e;
        const auto now = fileState(db, &e);
        if (!now)
            return fail(error, tr("%1: not a readable SQLite database: %2").arg(path, e));
        state = *now;
        if (mine)
            return true;
        if (state.version >= target) {
            lock.reset();
            return true;
        }
        if (waited.elapsed() > kSchemaLockWaitMs)
            return fail(error, tr("%1: another imulab has been creating or migrating its schema for over %2 s (it holds %3)")
                                   .arg(path).arg(kSchemaLockWaitMs / 1000).arg(lockPath));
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
        const bool stillOpen = status.next() && status.value(0).toString() == QLatin1String("recording");
        status.query().finish();
        if (!stillOpen)
            continue;
        QString e;
        if (!recordings.seal(id, QStringLiteral("interrupted"), tr("the writer stopped without closing the recording"),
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
    const std::vector<Migration> &steps = options.migrations ? *options.migrations : migrations();
    const int target = steps.back().version;

    const QFileInfo info(path);
    if (!info.exists()) {
        if (!options.create || options.readOnly) {
            fail(error, tr("%1: no such database").arg(path));
            return nullptr;
        }
        if (!QDir().mkpath(info.absolutePath())) {
            fail(error, tr("%1: cannot create the folder %2").arg(path, info.absolutePath()));
            return nullptr;
        }
    }

    std::unique_ptr<Connection> c(new Connection(uniqueConnectionName(), path));
    c->m_readOnly = options.readOnly;
    if (!c->connect(options, false, error))
        return nullptr;
    QString e;
    auto state = fileState(c->db(), &e);
    const bool walHasContent = QFileInfo(path + QStringLiteral("-wal")).size() > 0;
    if (!state && options.readOnly && walHasContent) {
        fail(error, tr("%1 cannot be read here: its -wal holds changes not yet folded into it (its writer did not "
                       "close it), and SQLite may not create the -shm it needs. Copy the file and its -wal to a "
                       "folder you can write (%2).").arg(path, e));
        return nullptr;
    }
    if (!state && options.readOnly) {
        // A WAL file in a folder we cannot write: SQLite cannot create the -shm it reads through.
        // With no -wal content to miss, an immutable open reads the file alone.
        qCInfo(lcStore).noquote() << path << "is in a folder this process cannot write; reading it as immutable";
        if (!c->connect(options, true, error))
            return nullptr;
        state = fileState(c->db(), &e);
    }
    if (!state) {
        // SQLite keeps its WAL index beside the file, so a read-only folder fails even a read, with an
        // error about writing: name the folder instead of calling the database unreadable.
        const QFileInfo folder(QFileInfo(path).absolutePath());
        if (!folder.isWritable())
            fail(error, tr("%1: cannot open: its folder %2 is not writable, and SQLite needs to create %3-wal and %3-shm "
                           "there (make the folder writable, or copy the database to one that is)")
                            .arg(path, folder.filePath(), QFileInfo(path).fileName()));
        else
            fail(error, tr("%1: not a readable SQLite database: %2").arg(path, e));
        return nullptr;
    }
    const QSqlDatabase db = c->db();
    auto refused = [&](const FileState &now) {
        if (now.version > target)
            return !fail(error, tr("%1 was written by a newer imulab (schema version %2; this version reads up to %3). "
                                   "Open it with that newer imulab; it is left untouched.")
                                    .arg(path).arg(now.version).arg(target));
        if (now.version == 0 && now.tables > 0)
            return !fail(error, tr("%1 is a SQLite file but not an imulab database (no schema version); it is left "
                                   "untouched.").arg(path));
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
        platform::OutputFile::protect(path);
        return c;
    }
    // Someone else may be creating or migrating this file right now (several recorders started at once):
    // one opener at a time does it, the others wait until it is done or their turn comes.
    std::unique_ptr<QLockFile> schemaLock;
    if (state->version < target && (!awaitSchemaTurn(db, path, target, schemaLock, *state, error) || refused(*state)))
        return nullptr;
    report.versionBefore = report.versionAfter = state->version;
    if (state->version == 0 && state->tables == 0 && options.create) {
        // A new file: 64 KiB pages, so a chunk of samples sits in one page instead of a chain of
        // 4 KiB overflow pages; reading a 12 h recording back then touches a sixteenth of the pages
        // (bench_stored_allan). It only takes before the first table; older files keep theirs.
        Statement pageSize(db, QStringLiteral("PRAGMA page_size = %1").arg(kPageSize));
        if (!pageSize.exec()) {
            fail(error, tr("%1: %2").arg(path, pageSize.error()));
            return nullptr;
        }
    }
    const QVariant mode = pragma(db, QStringLiteral("PRAGMA journal_mode = WAL"), &e);
    if (mode.toString().compare(QLatin1String("wal"), Qt::CaseInsensitive) != 0) {
        fail(error, tr("%1: cannot switch to the WAL journal: %2").arg(path, e.isEmpty() ? mode.toString() : e));
        return nullptr;
    }
    for (const QString &sql : {QStringLiteral("PRAGMA foreign_keys = ON"),
                               options.durable ? QStringLiteral("PRAGMA synchronous = FULL")
                                               : QStringLiteral("PRAGMA synchronous = NORMAL")}) {
        Statement s(db, sql);
        if (!s.exec()) {
            fail(error, tr("%1: %2").arg(path, s.error()));
            return nullptr;
        }
    }
    if (report.versionBefore < target) {
        if (!options.migrate) {
            fail(error, tr("%1 has schema version %2 and needs migrating to %3: run 'imulab-cli db migrate --db %1'")
                            .arg(path).arg(report.versionBefore).arg(target));
            return nullptr;
        }
        if (!migrate(db, path, steps, report.versionBefore, report, error))
            return nullptr;
    }
    schemaLock.reset();
    if (options.recover && !recover(db, path, report, error))
        return nullptr;
    if (report.created)
        qCDebug(lcStore) << "created a new lab database" << path;
    platform::OutputFile::protect(path);
    return c;
}

bool Connection::connect(const OpenOptions &options, bool immutable, QString *error)
{
    QSqlDatabase db = QSqlDatabase::database(m_name, false);
    if (!db.isValid())
        db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_name);
    if (!db.isValid())
        return fail(error, tr("the Qt SQLite driver is not installed (Debian package libqt6sql6-sqlite)"));
    db.close();
    QStringList connectOptions{QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs)};
    if (options.readOnly)
        connectOptions << QStringLiteral("QSQLITE_OPEN_READONLY");
    if (immutable) {
        // SQLite's URI form (path percent-encoded): immutable=1 takes no locks and looks for no WAL.
        QUrl uri = QUrl::fromLocalFile(m_path);
        uri.setQuery(QStringLiteral("immutable=1"));
        db.setDatabaseName(uri.toString(QUrl::FullyEncoded));
        connectOptions << QStringLiteral("QSQLITE_OPEN_URI");
    } else {
        db.setDatabaseName(m_path);
    }
    db.setConnectOptions(connectOptions.join(QLatin1Char(';')));
    if (!db.open())
        return fail(error, tr("%1: cannot open: %2").arg(m_path, sqlMessage(db.lastError())));
    setLockPatience(db, static_cast<int>(options.lockPatienceSeconds * 1000));
    return true;
}

Connection::~Connection()
{
    platform::OutputFile::unprotect(m_path);
    {
        QSqlDatabase db = QSqlDatabase::database(m_name, false);
        if (db.isOpen() && !m_readOnly) {
            // Fold the WAL back into the file when we are the last user; harmless when others remain.
            QSqlQuery q(db);
            q.exec(QStringLiteral("PRAGMA wal_checkpoint(PASSIVE)"));
            q.finish();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(m_name);
}

QSqlDatabase Connection::db() const { return QSqlDatabase::database(m_name, false); }

int Connection::schemaVersion() const
{
    QString e;
    const QVariant v = pragma(db(), QStringLiteral("PRAGMA user_version"), &e);
    return v.isValid() ? v.toInt() : -1;
}

QString Connection::integrityCheck() const
{
    Statement q(db(), QStringLiteral("PRAGMA integrity_check"));
    if (!q.exec())
        return q.error();
    QStringList lines;
    while (q.next())
        lines << q.value(0).toString();
    return lines.join(QLatin1Char('\n'));
}

QString defaultDatabasePath()
{
    // AppDataLocation is <data>/<org>/<app>; imulab-cli's own application name would give another folder.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    return data + QStringLiteral("/imulab/imulab/imulab.sqlite");
}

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
