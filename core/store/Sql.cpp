#include "store/Sql.h"

#include "store/Database.h"
#include "store/Engine.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QSqlDriver>

namespace imulab::store {

Statement::Statement(const QSqlDatabase &db, const QString &sql) : m_query(db), m_sql(sql)
{
    // Forward-only: the store reads result sets once, and SQLite then does not cache rows.
    m_query.setForwardOnly(true);
    m_prepared = m_query.prepare(sql);
    if (!m_prepared)
        m_error = sqlMessage(m_query.lastError());
}

bool Statement::exec(std::initializer_list<QVariant> values)
{
    if (!m_prepared)
        return false;
    int i = 0;
    for (const auto &v : values) {
        // A null QString is an empty text here, not NULL: NULL is spelled QVariant() (see nullable()).
        if (v.typeId() == QMetaType::QString && v.toString().isNull())
            m_query.bindValue(i++, QString(QLatin1String("")));
        else
            m_query.bindValue(i++, v);
    }
    if (!m_query.exec()) {
        m_error = sqlMessage(m_query.lastError());
        return false;
    }
    return true;
}

namespace {

// Per-connection state, on the connection's own driver object (one per connection, used by one thread).
constexpr char kDepthProperty[] = "imulab.transactionDepth";
constexpr char kPatienceProperty[] = "imulab.lockPatienceMs";

int driverInt(const QSqlDatabase &db, const char *property)
{
    const QSqlDriver *driver = db.driver();
    return driver ? driver->property(property).toInt() : 0;
}

void setDriverInt(const QSqlDatabase &db, const char *property, int value)
{
    if (QSqlDriver *driver = db.driver())
        driver->setProperty(property, value);
}

} // namespace

Transaction::Transaction(const Connection &connection) : Transaction(connection.db()) {}

Transaction::Transaction(const QSqlDatabase &db) : m_db(db)
{
    const Engine &engine = engineOf(m_db);
    const int depth = driverInt(m_db, kDepthProperty);
    m_outermost = depth == 0;
    QSqlQuery q(m_db);
    QElapsedTimer waited;
    waited.start();
    if (!m_outermost) {
        m_active = q.exec(QStringLiteral("SAVEPOINT imulab"));
    } else {
        const int patience = driverInt(m_db, kPatienceProperty);
        bool waiting = false;
        // Each failed BEGIN has already waited the busy timeout inside SQLite.
        while (!(m_active = q.exec(engine.beginWrite())) && engine.isLockError(q.lastError()) &&
               waited.elapsed() < patience) {
            if (!waiting)
                qCWarning(lcStore).noquote() << m_db.databaseName() << "is locked by another writer; waiting for it";
            waiting = true;
        }
        if (m_active && waiting)
            qCInfo(lcStore).noquote() << m_db.databaseName() << "write lock taken after" << waited.elapsed() << "ms";
    }
    if (m_active) {
        setDriverInt(m_db, kDepthProperty, depth + 1);
        return;
    }
    m_locked = engine.isLockError(q.lastError());
    m_error = m_locked ? QCoreApplication::translate("imulab::store::Transaction", "%1 stayed locked by another writer for %2 s")
                             .arg(m_db.databaseName())
                             .arg(waited.elapsed() / 1000)
                       : sqlMessage(q.lastError());
}

Transaction::~Transaction()
{
    if (!m_active)
        return;
    QSqlQuery q(m_db);
    if (m_outermost) {
        q.exec(QStringLiteral("ROLLBACK"));
    } else {
        q.exec(QStringLiteral("ROLLBACK TO imulab"));
        q.exec(QStringLiteral("RELEASE imulab"));
    }
    end();
}

bool Transaction::commit(QString *error)
{
    if (!m_active)
        return fail(error, m_error);
    QSqlQuery q(m_db);
    if (!q.exec(m_outermost ? QStringLiteral("COMMIT") : QStringLiteral("RELEASE imulab"))) {
        // The destructor rolls back what a failed commit (a full disk, an I/O error) left open.
        m_locked = engineOf(m_db).isLockError(q.lastError());
        return fail(error, sqlMessage(q.lastError()));
    }
    m_active = false;
    end();
    return true;
}

void Transaction::end() { setDriverInt(m_db, kDepthProperty, driverInt(m_db, kDepthProperty) - 1); }

void setLockPatience(const QSqlDatabase &db, int milliseconds) { setDriverInt(db, kPatienceProperty, milliseconds); }

QString sqlMessage(const QSqlError &e)
{
    const QString driver = e.driverText().trimmed(), db = e.databaseText().trimmed();
    if (db.isEmpty())
        return driver;
    return db;
}

QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs); }

// An invalid QVariant is what the SQLite driver binds as NULL (a typed "null" qint64 would bind 0).
QVariant nullable(const std::optional<qint64> &v) { return v ? QVariant(*v) : QVariant(); }
QVariant nullable(const std::optional<double> &v) { return v ? QVariant(*v) : QVariant(); }
QVariant nullableText(const QString &v) { return v.isEmpty() ? QVariant() : QVariant(v); }

std::optional<qint64> optionalId(const QVariant &v)
{
    if (v.isNull())
        return std::nullopt;
    return v.toLongLong();
}

std::optional<double> optionalReal(const QVariant &v)
{
    if (v.isNull())
        return std::nullopt;
    return v.toDouble();
}

QString toJson(const QJsonObject &o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); }
QJsonObject fromJson(const QString &s) { return QJsonDocument::fromJson(s.toUtf8()).object(); }

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace imulab::store
