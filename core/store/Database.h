#pragma once

#include "store/Engine.h"
#include "store/Schema.h"

#include <QLockFile>
#include <QLoggingCategory>
#include <QSqlDatabase>
#include <QString>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

Q_DECLARE_LOGGING_CATEGORY(lcStore)

namespace imulab::store {

struct OpenOptions
{
    bool create = true;   ///< create a missing file (an empty file becomes the current schema)
    bool migrate = true;  ///< bring an older file to the current schema (after a backup copy)
    bool recover = true;  ///< mark recordings whose writer died `interrupted`
    /// synchronous=FULL: every commit is on the disk before it returns (a live acquisition, where a
    /// power cut must cost at most the last chunk). Off: NORMAL, which survives a crashed process
    /// but not a power cut — for re-creatable data (simulation, import) and for readers.
    bool durable = false;
    /// How long this connection's write transactions wait for another writer's lock before they fail
    /// (Transaction). Commands and the GUI wait this long; a recording's writer waits much longer.
    double lockPatienceSeconds = 30;
    /// Opens the file for reading only (SQLITE_OPEN_READONLY): nothing is created, migrated or recovered,
    /// and every write fails. In a folder where SQLite cannot create the WAL's -shm, it falls back to an
    /// immutable open (no locking, no WAL), which is only right when no -wal with content sits there.
    bool readOnly = false;
    /// The schema history to apply; tests pass their own, everyone else the real one (migrations()).
    const std::vector<Migration> *migrations = nullptr;
};

/// What opening did to the file.
struct OpenReport
{
    int versionBefore = 0;
    int versionAfter = 0;
    bool created = false;               ///< the file was missing or empty and is now a new lab database
    QString backupPath;                 ///< the copy made before migrating, or empty
    std::vector<qint64> recovered;      ///< recordings marked interrupted
};

/// One named QSqlDatabase connection to a lab database, owned by the thread that opened it
/// (Qt forbids using a connection from another thread), through the engine its location names
/// (engineFor(): SQLite for a file). SQLite: WAL journal, foreign keys on, the busy timeout and lock
/// patience of Sql.h. The schema is checked (and created or migrated, by one opener at a time: the
/// engine's schema lock) on open. Removes its connection when destroyed.
class Connection
{
public:
    static std::unique_ptr<Connection> open(const QString &path, const OpenOptions &options, QString *error,
                                            OpenReport *report = nullptr);
    ~Connection();
    Connection(const Connection &) = delete;
    Connection &operator=(const Connection &) = delete;

    /// The Qt SQL handle, for the store's own classes (the repositories take the Connection itself).
    [[nodiscard]] QSqlDatabase db() const;
    [[nodiscard]] const Engine &engine() const { return *m_engine; }
    [[nodiscard]] const QString &name() const { return m_name; }
    [[nodiscard]] const QString &path() const { return m_path; }
    [[nodiscard]] bool isReadOnly() const { return m_readOnly; }
    /// The schema version the database holds, or -1 when it cannot be read.
    [[nodiscard]] int schemaVersion() const;
    /// The engine's consistency check (SQLite: PRAGMA integrity_check): "ok", or the problems it lists.
    [[nodiscard]] QString integrityCheck() const;
    /// Rows whose reference points at no row (foreign keys).
    std::optional<std::vector<DanglingReference>> danglingReferences(QString *error) const;
    /// Bytes the database takes on disk (SQLite: the file and its -wal).
    [[nodiscard]] qint64 sizeOnDisk() const;
    /// Rows in each of the lab's main tables (units … audit_log), -1 for a table that cannot be counted.
    [[nodiscard]] std::vector<std::pair<QString, qint64>> rowCounts() const;

private:
    Connection(const Engine &engine, QString name, QString path)
        : m_engine(&engine), m_name(std::move(name)), m_path(std::move(path))
    {
    }
    const Engine *m_engine;
    QString m_name;
    QString m_path;
    bool m_readOnly = false;
};

/// The lab database the GUI uses, shared with imulab-cli: AppDataLocation of org "imulab", app
/// "imulab" (computed explicitly, since imulab-cli runs under another application name).
QString defaultDatabasePath();
/// Removes the lab database at `location` (with its journal files) once no connection is open on it:
/// a new one whose first import failed.
void removeDatabase(const QString &location);
/// Who is making a change, for the audit log: the login name, or "unknown".
QString defaultActor();
/// The lock file a live writer holds for a recording; recovery takes it to know the writer is gone.
QString recordingLockPath(const QString &databasePath, qint64 recordingId);
/// Takes a new recording's lock for this process before its row is committed (RecordingRepository::create),
/// so that no one recovers it as a dead writer's while its writer is still starting (or measuring the rate).
bool holdRecordingLock(const QString &databasePath, qint64 recordingId, QString *error);
/// The lock holdRecordingLock() took, handed over to the recording's writer; null when this process holds none.
std::unique_ptr<QLockFile> takeRecordingLock(const QString &databasePath, qint64 recordingId);
/// Drops a lock this process still holds for a recording closed without a writer (RecordingRepository::seal).
void releaseRecordingLock(const QString &databasePath, qint64 recordingId);

} // namespace imulab::store
