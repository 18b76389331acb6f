#pragma once

#include <QSqlDatabase>
#include <QSqlError>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace imulab::store {

struct OpenOptions;

/// What a database holds before anything is changed: its schema version and how many tables it has,
/// read in one snapshot (a creator elsewhere commits its tables and its version together).
struct SchemaState
{
    int version = 0;
    int tables = 0;
};

/// A row whose reference points at no row (db check).
struct DanglingReference
{
    QString table;
    qint64 row = 0;
    QString parent;
};

/// One stored chunk as a scan hands it over. The buffers are valid only while it is visited.
struct ChunkRow
{
    qint64 seq = 0;
    double t0 = 0, t1 = 0;
    qint64 n = 0;
    QByteArrayView data, digest;
    QByteArrayView columnDigests; ///< empty in a chunk written before schema version 3
};

/// A lock between processes that open one database, held while its schema is created or migrated.
class SchemaLock
{
public:
    enum class Attempt { Taken, Busy, Failed };
    virtual ~SchemaLock() = default;
    virtual Attempt tryLock() = 0;
    /// Where the lock lives, for messages.
    [[nodiscard]] virtual QString name() const = 0;
};

/// What differs between database engines, behind one seam: how a connection is opened and set up, how
/// the schema version is kept, the engine's column types and its way of refusing a change (triggers),
/// transactions that take the write lock first, and the whole-database checks and copies. Everything
/// else in the store (the schema's tables, the repositories) is written once, in SQL both engines read.
/// The SQLite engine (store/sqlite/) is the only one so far; a server engine sits beside it.
class Engine
{
public:
    /// The column types the generic schema asks for.
    enum class Column {
        Key,     ///< the table's own integer id, assigned on insert
        Integer, ///< a 64-bit integer (ids of other rows, counts)
        Real,    ///< an IEEE double
        Boolean,
        Blob,
    };
    /// What a refusal refuses.
    enum class Change { Update, Delete };

    virtual ~Engine() = default;
    /// The Qt SQL driver ("QSQLITE"): engineOf() recognises a connection by it.
    [[nodiscard]] virtual QString driverName() const = 0;

    // ---- opening, in the order Connection::open asks

    /// Whether the database at `location` exists; a missing one is made on connect() when allowed.
    [[nodiscard]] virtual bool exists(const QString &location) const = 0;
    /// Makes room for a new database at `location` (its folder).
    virtual bool prepareLocation(const QString &location, QString *error) const = 0;
    /// Removes the database at `location` again, once no connection is open on it (a new lab database
    /// whose first import failed).
    virtual void remove(const QString &location) const = 0;
    /// Adds the Qt SQL connection `connectionName`, opens it on `location` and reads the schema state;
    /// nullopt with a message naming the location when it cannot be opened or read.
    virtual std::optional<SchemaState> connect(const QString &connectionName, const QString &location,
                                               const OpenOptions &options, QString *error) const = 0;
    [[nodiscard]] virtual std::optional<SchemaState> schemaState(const QSqlDatabase &db, QString *error) const = 0;
    /// The message for a database at `location` whose schema state cannot be read (`why`).
    [[nodiscard]] virtual QString unreadable(const QString &location, const QString &why) const = 0;
    /// The message for a database at `location` that holds tables but no schema version: not the lab's.
    [[nodiscard]] virtual QString notALabDatabase(const QString &location) const = 0;
    [[nodiscard]] virtual std::unique_ptr<SchemaLock> schemaLock(const QString &location) const = 0;
    /// Settings a new, empty database takes before its first table.
    virtual bool prepareEmpty(const QSqlDatabase &db, const QString &location, QString *error) const = 0;
    /// The settings of a connection that may write (journal, foreign keys, durability of commits).
    virtual bool configure(const QSqlDatabase &db, const QString &location, const OpenOptions &options,
                           QString *error) const = 0;
    /// A consistent copy of the database at schema `version`, made before migrating it; its name, or nullopt.
    virtual std::optional<QString> backup(const QSqlDatabase &db, const QString &location, int version,
                                          QString *error) const = 0;
    /// Records the schema version, inside the migration step's transaction.
    virtual bool setSchemaVersion(const QSqlDatabase &db, int version, QString *error) const = 0;
    /// Called once a connection is ready for use.
    virtual void opened(const QString &location) const = 0;
    /// Called before a connection closes (SQLite folds its journal back when it may write).
    virtual void closing(const QSqlDatabase &db, const QString &location, bool readOnly) const = 0;

    // ---- transactions

    /// The statement that starts an outermost write transaction holding the write lock from the start.
    [[nodiscard]] virtual QString beginWrite() const = 0;
    /// Another connection holds the lock this call needed.
    [[nodiscard]] virtual bool isLockError(const QSqlError &e) const = 0;

    // ---- reading

    /// Visits the chunks of `recordingId` from sequence number `fromSeq` on, in sequence order, until
    /// `visit` returns false; `columnDigests`: the schema has them (version 3). False with the
    /// engine's message when the database cannot be read. This one copies each row; the SQLite
    /// engine hands out its own page buffers instead, which a 12 h read needs (bench_stored_allan).
    virtual bool scanChunks(const QSqlDatabase &db, qint64 recordingId, qint64 fromSeq, bool columnDigests,
                            const std::function<bool(const ChunkRow &)> &visit, QString *error) const;

    // ---- schema pieces

    [[nodiscard]] virtual QString columnType(Column type) const = 0;
    /// The statements that make the database itself refuse `change` on `table` with `message`;
    /// `name` names what they create.
    [[nodiscard]] virtual QStringList refusal(const QString &name, const QString &table, Change change,
                                              const QString &message) const = 0;
    /// Replaces the CHECK clause `from` of `table` with `to`, one that every stored row meets (a list
    /// of allowed values grown), inside the migration's transaction; false with why.
    virtual bool replaceCheck(const QSqlDatabase &db, const QString &table, const QString &from, const QString &to,
                              QString *error) const = 0;

    // ---- the whole database

    /// The engine's own consistency check: "ok", or the problems it lists, one a line.
    [[nodiscard]] virtual QString integrityCheck(const QSqlDatabase &db) const = 0;
    virtual std::optional<std::vector<DanglingReference>> danglingReferences(const QSqlDatabase &db,
                                                                             QString *error) const = 0;
    /// Bytes the database takes (its files), or -1 where the engine cannot say.
    [[nodiscard]] virtual qint64 sizeOnDisk(const QString &location) const = 0;
    /// The columns of `table`, in their order.
    virtual QStringList columns(const QSqlDatabase &db, const QString &table, QString *error) const = 0;
    /// A column that orders a table's rows as they were inserted, for tables without an id.
    [[nodiscard]] virtual QString insertionOrder() const = 0;
    /// Folds everything written into the database proper, so that it can be handed on alone (an export).
    virtual void makeSelfContained(const QSqlDatabase &db) const = 0;
};

/// The engine for a database location (a file path: SQLite).
const Engine &engineFor(const QString &location);
/// The engine of an open connection, by its driver.
const Engine &engineOf(const QSqlDatabase &db);

} // namespace imulab::store
