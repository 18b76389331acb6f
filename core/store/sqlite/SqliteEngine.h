#pragma once

#include "store/Engine.h"

namespace imulab::store::sqlite {

/// The lab database as one SQLite file (Qt's QSQLITE driver): WAL journal so readers never wait,
/// foreign keys on, the busy timeout of Sql.h, 64 KiB pages for new files, a lock file beside the
/// database while its schema changes, triggers with RAISE(ABORT) for what may not change, and
/// VACUUM INTO for the copy made before a migration.
class SqliteEngine : public Engine
{
public:
    [[nodiscard]] QString driverName() const override;

    [[nodiscard]] bool exists(const QString &location) const override;
    bool prepareLocation(const QString &location, QString *error) const override;
    void remove(const QString &location) const override;
    std::optional<SchemaState> connect(const QString &connectionName, const QString &location,
                                       const OpenOptions &options, QString *error) const override;
    [[nodiscard]] std::optional<SchemaState> schemaState(const QSqlDatabase &db, QString *error) const override;
    [[nodiscard]] QString unreadable(const QString &location, const QString &why) const override;
    [[nodiscard]] QString notALabDatabase(const QString &location) const override;
    [[nodiscard]] std::unique_ptr<SchemaLock> schemaLock(const QString &location) const override;
    bool prepareEmpty(const QSqlDatabase &db, const QString &location, QString *error) const override;
    bool configure(const QSqlDatabase &db, const QString &location, const OpenOptions &options,
                   QString *error) const override;
    std::optional<QString> backup(const QSqlDatabase &db, const QString &location, int version,
                                  QString *error) const override;
    bool setSchemaVersion(const QSqlDatabase &db, int version, QString *error) const override;
    void opened(const QString &location) const override;
    void closing(const QSqlDatabase &db, const QString &location, bool readOnly) const override;

    [[nodiscard]] QString beginWrite() const override;
    [[nodiscard]] bool isLockError(const QSqlError &e) const override;

    bool scanChunks(const QSqlDatabase &db, qint64 recordingId, qint64 fromSeq, bool columnDigests,
                    const std::function<bool(const ChunkRow &)> &visit, QString *error) const override;

    [[nodiscard]] QString columnType(Column type) const override;
    bool replaceCheck(const QSqlDatabase &db, const QString &table, const QString &from, const QString &to,
                      QString *error) const override;
    [[nodiscard]] QStringList refusal(const QString &name, const QString &table, Change change,
                                      const QString &message) const override;

    [[nodiscard]] QString integrityCheck(const QSqlDatabase &db) const override;
    std::optional<std::vector<DanglingReference>> danglingReferences(const QSqlDatabase &db,
                                                                     QString *error) const override;
    [[nodiscard]] qint64 sizeOnDisk(const QString &location) const override;
    QStringList columns(const QSqlDatabase &db, const QString &table, QString *error) const override;
    [[nodiscard]] QString insertionOrder() const override;
    void makeSelfContained(const QSqlDatabase &db) const override;

private:
    /// Opens `db` on the file, or (`immutable`) on the file alone, without locks or WAL.
    bool open(QSqlDatabase &db, const QString &path, const OpenOptions &options, bool immutable, QString *error) const;
};

/// The one SQLite engine.
const SqliteEngine &engine();
/// Whether the file at `path` starts as an SQLite database does (a session file, whatever the lab's engine).
bool isDatabaseFile(const QString &path);

} // namespace imulab::store::sqlite
