#pragma once

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <QJsonObject>

#include <initializer_list>
#include <optional>

namespace imulab::store {

class Connection;

/// Prepared statements with bound values, and a one-line message when they fail. Every SQL in the
/// store goes through here: no value is ever spliced into SQL text.
class Statement
{
public:
    Statement(const QSqlDatabase &db, const QString &sql);
    /// Binds `values` in order and executes; false sets error().
    bool exec(std::initializer_list<QVariant> values = {});
    bool next() { return m_query.next(); }
    [[nodiscard]] QVariant value(int i) const { return m_query.value(i); }
    [[nodiscard]] qint64 lastInsertId() const { return m_query.lastInsertId().toLongLong(); }
    [[nodiscard]] int rowsAffected() const { return m_query.numRowsAffected(); }
    [[nodiscard]] QString error() const { return m_error; }
    QSqlQuery &query() { return m_query; }

private:
    QSqlQuery m_query;
    QString m_sql;
    bool m_prepared = false;
    QString m_error;
};

/// A write transaction that rolls back unless commit() succeeds, so an early return never leaves one open.
/// The outermost one is the engine's beginWrite() (SQLite: BEGIN IMMEDIATE): it takes the database's
/// write lock before reading anything, so another writer committing meanwhile cannot invalidate what it
/// read (a deferred transaction would get SQLITE_BUSY on its first write, which no waiting resolves).
/// While another connection holds the lock, BEGIN is retried past the busy timeout until the
/// connection's lock patience (setLockPatience) is spent; then active() is false and locked() true.
/// Inner ones are SAVEPOINTs, so repositories nest inside a caller's larger transaction (a session import).
class Transaction
{
public:
    explicit Transaction(const Connection &connection);
    explicit Transaction(const QSqlDatabase &db);
    ~Transaction();
    Transaction(const Transaction &) = delete;
    Transaction &operator=(const Transaction &) = delete;
    [[nodiscard]] bool active() const { return m_active; }
    /// The write lock could not be had within the connection's lock patience.
    [[nodiscard]] bool locked() const { return m_locked; }
    /// Why BEGIN failed (or the last commit).
    [[nodiscard]] const QString &error() const { return m_error; }
    bool commit(QString *error);

private:
    void end();

    QSqlDatabase m_db;
    bool m_outermost = false;
    bool m_active = false;
    bool m_locked = false;
    QString m_error;
};

/// How long one call waits for another connection's lock (SQLite: QSQLITE_BUSY_TIMEOUT). Writers hold
/// the lock for one chunk commit at a time (milliseconds, an fsync), so this is rarely reached; a
/// transaction's BEGIN is retried beyond it (see Transaction).
constexpr int kBusyTimeoutMs = 2000;
/// How long a connection's write transactions keep retrying for the write lock (0: only the busy timeout).
void setLockPatience(const QSqlDatabase &db, int milliseconds);

/// The driver's message for a failed SQL call, without Qt's "Unable to fetch row" noise.
QString sqlMessage(const QSqlError &e);
/// UTC time as stored in the database: ISO 8601 with milliseconds and a Z.
QString nowUtc();
/// NULL for an empty optional, so optional columns stay NULL rather than 0.
QVariant nullable(const std::optional<qint64> &v);
QVariant nullable(const std::optional<double> &v);
/// NULL for an empty string (times not reached yet).
QVariant nullableText(const QString &v);
std::optional<qint64> optionalId(const QVariant &v);
std::optional<double> optionalReal(const QVariant &v);
QString toJson(const QJsonObject &o);
QJsonObject fromJson(const QString &s);

/// Sets *error (when given) and returns false, so error paths stay one line.
bool fail(QString *error, const QString &message);

} // namespace imulab::store
