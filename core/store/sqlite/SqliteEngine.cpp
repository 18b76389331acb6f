#include "store/sqlite/SqliteEngine.h"

#include "platform/OutputFile.h"
#include "store/Database.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QSqlDriver>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QUrl>

#include <sqlite3.h>

namespace imulab::store::sqlite {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::Connection", s); }

constexpr int kPageSize = 65536; // SQLite's largest

QVariant pragma(const QSqlDatabase &db, const QString &sql, QString *error)
{
    Statement q(db, sql);
    if (!q.exec() || !q.next()) {
        fail(error, q.error().isEmpty() ? tr("no answer to %1").arg(sql) : q.error());
        return {};
    }
    return q.value(0);
}

QString backupName(const QString &path, int version)
{
    const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString candidate = QStringLiteral("%1.v%2-%3.bak").arg(path).arg(version).arg(stamp);
    for (int i = 2; QFileInfo::exists(candidate); ++i)
        candidate = QStringLiteral("%1.v%2-%3-%4.bak").arg(path).arg(version).arg(stamp).arg(i);
    return candidate;
}

/// FILE.schema.lock beside the database; only a dead opener's lock is stale, however long a migration takes.
class FileLock final : public SchemaLock
{
public:
    explicit FileLock(const QString &databasePath)
        : m_name(QFileInfo(databasePath).absoluteFilePath() + QStringLiteral(".schema.lock")), m_lock(m_name)
    {
        m_lock.setStaleLockTime(0);
    }
    Attempt tryLock() override
    {
        if (m_lock.tryLock(0))
            return Attempt::Taken;
        return m_lock.error() == QLockFile::LockFailedError ? Attempt::Busy : Attempt::Failed;
    }
    [[nodiscard]] QString name() const override { return m_name; }

private:
    QString m_name;
    QLockFile m_lock;
};

} // namespace

QString SqliteEngine::driverName() const { return QStringLiteral("QSQLITE"); }

bool SqliteEngine::exists(const QString &location) const { return QFileInfo::exists(location); }

bool SqliteEngine::prepareLocation(const QString &location, QString *error) const
{
    const QString folder = QFileInfo(location).absolutePath();
    if (!QDir().mkpath(folder))
        return fail(error, tr("%1: cannot create the folder %2").arg(location, folder));
    return true;
}

void SqliteEngine::remove(const QString &location) const
{
    for (const char *suffix : {"", "-wal", "-shm"})
        QFile::remove(location + QLatin1String(suffix));
}

std::optional<SchemaState> SqliteEngine::connect(const QString &connectionName, const QString &path,
                                                 const OpenOptions &options, QString *error) const
{
    QSqlDatabase db = QSqlDatabase::addDatabase(driverName(), connectionName);
    if (!db.isValid()) {
        fail(error, tr("the Qt SQLite driver is not installed (Debian package libqt6sql6-sqlite)"));
        return std::nullopt;
    }
    if (!open(db, path, options, false, error))
        return std::nullopt;
    QString e;
    auto state = schemaState(db, &e);
    const bool walHasContent = QFileInfo(path + QStringLiteral("-wal")).size() > 0;
    if (!state && options.readOnly && walHasContent) {
        fail(error, tr("%1 cannot be read here: its -wal holds changes not yet folded into it (its writer did not "
                       "close it), and SQLite may not create the -shm it needs. Copy the file and its -wal to a "
                       "folder you can write (%2).").arg(path, e));
        return std::nullopt;
    }
    if (!state && options.readOnly) {
        // A WAL file in a folder we cannot write: SQLite cannot create the -shm it reads through.
        // With no -wal content to miss, an immutable open reads the file alone.
        qCInfo(lcStore).noquote() << path << "is in a folder this process cannot write; reading it as immutable";
        if (!open(db, path, options, true, error))
            return std::nullopt;
        state = schemaState(db, &e);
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
            fail(error, unreadable(path, e));
    }
    return state;
}

bool SqliteEngine::open(QSqlDatabase &db, const QString &path, const OpenOptions &options, bool immutable,
                        QString *error) const
{
    db.close();
    QStringList connectOptions{QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs)};
    if (options.readOnly)
        connectOptions << QStringLiteral("QSQLITE_OPEN_READONLY");
    if (immutable) {
        // SQLite's URI form (path percent-encoded): immutable=1 takes no locks and looks for no WAL.
        QUrl uri = QUrl::fromLocalFile(path);
        uri.setQuery(QStringLiteral("immutable=1"));
        db.setDatabaseName(uri.toString(QUrl::FullyEncoded));
        connectOptions << QStringLiteral("QSQLITE_OPEN_URI");
    } else {
        db.setDatabaseName(path);
    }
    db.setConnectOptions(connectOptions.join(QLatin1Char(';')));
    if (!db.open())
        return fail(error, tr("%1: cannot open: %2").arg(path, sqlMessage(db.lastError())));
    return true;
}

std::optional<SchemaState> SqliteEngine::schemaState(const QSqlDatabase &db, QString *error) const
{
    Statement q(db, QStringLiteral("SELECT (SELECT user_version FROM pragma_user_version), "
                                   "(SELECT count(*) FROM sqlite_master WHERE type = 'table')"));
    if (!q.exec() || !q.next()) {
        fail(error, q.error());
        return std::nullopt;
    }
    return SchemaState{q.value(0).toInt(), q.value(1).toInt()};
}

QString SqliteEngine::unreadable(const QString &location, const QString &why) const
{
    return tr("%1: not a readable SQLite database: %2").arg(location, why);
}

QString SqliteEngine::notALabDatabase(const QString &location) const
{
    return tr("%1 is a SQLite file but not an imulab database (no schema version); it is left untouched.").arg(location);
}

std::unique_ptr<SchemaLock> SqliteEngine::schemaLock(const QString &location) const
{
    return std::make_unique<FileLock>(location);
}

bool SqliteEngine::prepareEmpty(const QSqlDatabase &db, const QString &location, QString *error) const
{
    // 64 KiB pages, so a chunk of samples sits in one page instead of a chain of 4 KiB overflow pages;
    // reading a 12 h recording back then touches a sixteenth of the pages (bench_stored_allan). It only
    // takes before the first table; older files keep theirs.
    Statement pageSize(db, QStringLiteral("PRAGMA page_size = %1").arg(kPageSize));
    if (!pageSize.exec())
        return fail(error, tr("%1: %2").arg(location, pageSize.error()));
    return true;
}

bool SqliteEngine::configure(const QSqlDatabase &db, const QString &location, const OpenOptions &options,
                             QString *error) const
{
    QString e;
    const QVariant mode = pragma(db, QStringLiteral("PRAGMA journal_mode = WAL"), &e);
    if (mode.toString().compare(QLatin1String("wal"), Qt::CaseInsensitive) != 0)
        return fail(error, tr("%1: cannot switch to the WAL journal: %2").arg(location, e.isEmpty() ? mode.toString() : e));
    for (const QString &sql : {QStringLiteral("PRAGMA foreign_keys = ON"),
                               options.durable ? QStringLiteral("PRAGMA synchronous = FULL")
                                               : QStringLiteral("PRAGMA synchronous = NORMAL")}) {
        Statement s(db, sql);
        if (!s.exec())
            return fail(error, tr("%1: %2").arg(location, s.error()));
    }
    return true;
}

std::optional<QString> SqliteEngine::backup(const QSqlDatabase &db, const QString &location, int version,
                                            QString *error) const
{
    // One consistent snapshot of the file as it is, before anything changes.
    const QString copy = backupName(location, version);
    Statement vacuum(db, QStringLiteral("VACUUM INTO ?"));
    if (!vacuum.exec({copy})) {
        fail(error, tr("%1: cannot write the backup copy %2 before migrating: %3").arg(location, copy, vacuum.error()));
        return std::nullopt;
    }
    return copy;
}

bool SqliteEngine::setSchemaVersion(const QSqlDatabase &db, int version, QString *error) const
{
    // PRAGMA takes no bound values; the version is our own integer, never outside input.
    Statement q(db, QStringLiteral("PRAGMA user_version = %1").arg(version));
    return q.exec() || fail(error, q.error());
}

void SqliteEngine::opened(const QString &location) const { platform::OutputFile::protect(location); }

void SqliteEngine::closing(const QSqlDatabase &db, const QString &location, bool readOnly) const
{
    platform::OutputFile::unprotect(location);
    if (db.isOpen() && !readOnly) {
        // Fold the WAL back into the file when we are the last user; harmless when others remain.
        Statement q(db, QStringLiteral("PRAGMA wal_checkpoint(PASSIVE)"));
        q.exec();
    }
}

QString SqliteEngine::beginWrite() const { return QStringLiteral("BEGIN IMMEDIATE"); }

namespace {

/// The connection's own SQLite handle, or nullptr when Qt does not give one.
sqlite3 *handleOf(const QSqlDatabase &db)
{
    const QVariant h = db.driver() ? db.driver()->handle() : QVariant();
    return h.isValid() && qstrcmp(h.typeName(), "sqlite3*") == 0 ? *static_cast<sqlite3 *const *>(h.constData()) : nullptr;
}

} // namespace

bool SqliteEngine::scanChunks(const QSqlDatabase &db, qint64 recordingId, qint64 fromSeq, bool columnDigests,
                              const std::function<bool(const ChunkRow &)> &visit, QString *error) const
{
    sqlite3 *handle = handleOf(db);
    if (!handle)
        return Engine::scanChunks(db, recordingId, fromSeq, columnDigests, visit, error);
    // The same statement the generic scan runs, on the connection's own handle: sqlite3_column_blob
    // points into SQLite's page cache, where Qt would copy each 6 KB row into a QByteArray first.
    const QByteArray sql = QStringLiteral("SELECT seq, t0, t1, n, data, sha256, %1 FROM chunks WHERE recording_id = ?1 AND "
                                          "seq >= ?2 ORDER BY seq")
                               .arg(columnDigests ? QStringLiteral("column_sha256") : QStringLiteral("NULL"))
                               .toUtf8();
    sqlite3_stmt *raw = nullptr;
    if (sqlite3_prepare_v2(handle, sql.constData(), int(sql.size()), &raw, nullptr) != SQLITE_OK) {
        if (error)
            *error = QString::fromUtf8(sqlite3_errmsg(handle));
        sqlite3_finalize(raw);
        return false;
    }
    const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt *)> statement(raw, sqlite3_finalize);
    sqlite3_bind_int64(raw, 1, recordingId);
    sqlite3_bind_int64(raw, 2, fromSeq);
    auto blob = [raw](int column) {
        const auto *p = static_cast<const char *>(sqlite3_column_blob(raw, column));
        return QByteArrayView(p, p ? sqlite3_column_bytes(raw, column) : 0);
    };
    int rc;
    while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
        if (!visit({sqlite3_column_int64(raw, 0), sqlite3_column_double(raw, 1), sqlite3_column_double(raw, 2),
                    sqlite3_column_int64(raw, 3), blob(4), blob(5), blob(6)}))
            return true;
    }
    if (rc != SQLITE_DONE) {
        if (error)
            *error = QString::fromUtf8(sqlite3_errmsg(handle));
        return false;
    }
    return true;
}

bool SqliteEngine::isLockError(const QSqlError &e) const
{
    // SQLITE_BUSY (5) and SQLITE_LOCKED (6); extended codes keep the primary one in the low byte.
    bool ok = false;
    const int code = e.nativeErrorCode().toInt(&ok) & 0xff;
    return ok && (code == 5 || code == 6);
}

QString SqliteEngine::columnType(Column type) const
{
    switch (type) {
    case Column::Key: return QStringLiteral("INTEGER PRIMARY KEY"); // the rowid itself
    case Column::Integer: return QStringLiteral("INTEGER");
    case Column::Real: return QStringLiteral("REAL");
    case Column::Boolean: return QStringLiteral("INTEGER");
    case Column::Blob: return QStringLiteral("BLOB");
    }
    return {};
}

QStringList SqliteEngine::refusal(const QString &name, const QString &table, Change change, const QString &message) const
{
    QString quoted = message;
    quoted.replace(QLatin1Char('\''), QStringLiteral("''"));
    return {QStringLiteral("CREATE TRIGGER %1 BEFORE %2 ON %3 BEGIN SELECT RAISE(ABORT, '%4'); END")
                .arg(name, change == Change::Update ? QStringLiteral("UPDATE") : QStringLiteral("DELETE"), table, quoted)};
}

bool SqliteEngine::replaceCheck(const QSqlDatabase &db, const QString &table, const QString &from, const QString &to,
                                QString *error) const
{
    // SQLite cannot alter a constraint; its documented way for a CHECK that only relaxes (no stored
    // row can fail it) is to edit the table's CREATE statement in sqlite_schema and bump
    // schema_version, so every connection re-reads it (sqlite.org/lang_altertable.html, §7).
    QString e;
    const QVariant version = pragma(db, QStringLiteral("PRAGMA schema_version"), &e);
    if (!version.isValid())
        return fail(error, e);
    Statement sql(db, QStringLiteral("SELECT sql FROM sqlite_schema WHERE type = 'table' AND name = ?"));
    if (!sql.exec({table}) || !sql.next())
        return fail(error, sql.error().isEmpty() ? tr("no table %1").arg(table) : sql.error());
    QString create = sql.value(0).toString();
    if (create.count(from) != 1)
        return fail(error, tr("table %1: its CHECK clause '%2' is not there once").arg(table, from));
    create.replace(from, to);
    const auto run = [&](const QString &statement) {
        Statement s(db, statement);
        return s.exec() || fail(error, s.error());
    };
    // A connection in defensive mode (a build may make it the default) may not write sqlite_schema: the
    // defence is lifted for this edit only, on this connection, and put back whatever happens.
    sqlite3 *handle = handleOf(db);
    int defensive = 0;
    if (handle)
        sqlite3_db_config(handle, SQLITE_DBCONFIG_DEFENSIVE, -1, &defensive);
    if (handle && defensive)
        sqlite3_db_config(handle, SQLITE_DBCONFIG_DEFENSIVE, 0, nullptr);
    const auto edit = [&] { // prepared once writable_schema is on, or SQLite refuses it then
        Statement s(db, QStringLiteral("UPDATE sqlite_schema SET sql = ? WHERE type = 'table' AND name = ?"));
        return s.exec({create, table}) || fail(error, s.error());
    };
    const bool ok = run(QStringLiteral("PRAGMA writable_schema = ON")) && edit() &&
                    run(QStringLiteral("PRAGMA schema_version = %1").arg(version.toLongLong() + 1));
    run(QStringLiteral("PRAGMA writable_schema = OFF"));
    if (handle && defensive)
        sqlite3_db_config(handle, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
    return ok;
}

QString SqliteEngine::integrityCheck(const QSqlDatabase &db) const
{
    Statement q(db, QStringLiteral("PRAGMA integrity_check"));
    if (!q.exec())
        return q.error();
    QStringList lines;
    while (q.next())
        lines << q.value(0).toString();
    return lines.join(QLatin1Char('\n'));
}

std::optional<std::vector<DanglingReference>> SqliteEngine::danglingReferences(const QSqlDatabase &db,
                                                                               QString *error) const
{
    Statement q(db, QStringLiteral("SELECT \"table\", rowid, parent FROM pragma_foreign_key_check"));
    if (!q.exec()) {
        fail(error, q.error());
        return std::nullopt;
    }
    std::vector<DanglingReference> out;
    while (q.next())
        out.push_back({q.value(0).toString(), q.value(1).toLongLong(), q.value(2).toString()});
    return out;
}

qint64 SqliteEngine::sizeOnDisk(const QString &location) const
{
    return QFileInfo(location).size() + QFileInfo(location + QStringLiteral("-wal")).size();
}

QStringList SqliteEngine::columns(const QSqlDatabase &db, const QString &table, QString *error) const
{
    Statement q(db, QStringLiteral("SELECT name FROM pragma_table_info(?) ORDER BY cid"));
    QStringList out;
    if (!q.exec({table})) {
        fail(error, q.error());
        return out;
    }
    while (q.next())
        out << q.value(0).toString();
    return out;
}

QString SqliteEngine::insertionOrder() const { return QStringLiteral("rowid"); }

void SqliteEngine::makeSelfContained(const QSqlDatabase &db) const
{
    Statement checkpoint(db, QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    checkpoint.exec();
}

const SqliteEngine &engine()
{
    static const SqliteEngine instance;
    return instance;
}

bool isDatabaseFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(16) == QByteArray("SQLite format 3\0", 16);
}

} // namespace imulab::store::sqlite
