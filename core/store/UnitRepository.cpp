#include "store/UnitRepository.h"

#include "store/Database.h"

#include "store/Deletion.h"
#include "store/Sql.h"

#include <QCoreApplication>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::UnitRepository", s); }

const QString kColumns = QStringLiteral("id, serial, model, manufacturer, accel_range, gyro_range, notes, created_at, updated_at");

Unit fromRow(const Statement &q)
{
    Unit u;
    u.id = q.value(0).toLongLong();
    u.serial = q.value(1).toString();
    u.model = q.value(2).toString();
    u.manufacturer = q.value(3).toString();
    u.accelRange = optionalReal(q.value(4));
    u.gyroRange = optionalReal(q.value(5));
    u.notes = q.value(6).toString();
    u.createdAt = q.value(7).toString();
    u.updatedAt = q.value(8).toString();
    return u;
}

QJsonObject describe(const Unit &u)
{
    QJsonObject o{{QStringLiteral("serial"), u.serial},
                  {QStringLiteral("model"), u.model},
                  {QStringLiteral("manufacturer"), u.manufacturer},
                  {QStringLiteral("notes"), u.notes}};
    if (u.accelRange)
        o.insert(QStringLiteral("accel_range"), *u.accelRange);
    if (u.gyroRange)
        o.insert(QStringLiteral("gyro_range"), *u.gyroRange);
    return o;
}

} // namespace

UnitRepository::UnitRepository(const Connection &connection, QString actor)
    : UnitRepository(connection.db(), std::move(actor))
{
}

std::optional<qint64> UnitRepository::add(Unit &unit, QString *error) const
{
    if (unit.serial.trimmed().isEmpty()) {
        fail(error, tr("a unit needs a serial number"));
        return std::nullopt;
    }
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    unit.createdAt = unit.updatedAt = nowUtc();
    Statement q(m_db, QStringLiteral("INSERT INTO units(serial, model, manufacturer, accel_range, gyro_range, notes, "
                                     "created_at, updated_at) VALUES(?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({unit.serial, unit.model, unit.manufacturer, nullable(unit.accelRange), nullable(unit.gyroRange),
                 unit.notes, unit.createdAt, unit.updatedAt})) {
        fail(error, q.error().contains(QLatin1String("UNIQUE")) ? tr("a unit with serial '%1' already exists").arg(unit.serial)
                                                                : q.error());
        return std::nullopt;
    }
    unit.id = q.lastInsertId();
    if (!m_audit.append(QStringLiteral("create"), QStringLiteral("unit"), unit.id, describe(unit), error) ||
        !tx.commit(error))
        return std::nullopt;
    return unit.id;
}

bool UnitRepository::update(const Unit &unit, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    const auto before = byId(unit.id, error);
    if (!before)
        return fail(error, tr("no unit with id %1").arg(unit.id));
    Statement q(m_db, QStringLiteral("UPDATE units SET serial = ?, model = ?, manufacturer = ?, accel_range = ?, "
                                     "gyro_range = ?, notes = ?, updated_at = ? WHERE id = ?"));
    if (!q.exec({unit.serial, unit.model, unit.manufacturer, nullable(unit.accelRange), nullable(unit.gyroRange),
                 unit.notes, nowUtc(), unit.id}))
        return fail(error, q.error());
    const QJsonObject details{{QStringLiteral("before"), describe(*before)}, {QStringLiteral("after"), describe(unit)}};
    return m_audit.append(QStringLiteral("update"), QStringLiteral("unit"), unit.id, details, error) && tx.commit(error);
}

bool UnitRepository::remove(qint64 unitId, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    QString e;
    const auto unit = byId(unitId, &e);
    if (!unit)
        return fail(error, e.isEmpty() ? tr("no unit with id %1").arg(unitId) : e);
    const Deletion deletion(m_db, Deletion::Root::Unit, unitId);
    if (!deletion.error().isEmpty())
        return fail(error, deletion.error());
    Statement reports(m_db, QStringLiteral("SELECT COUNT(*) FROM reports WHERE session_id IN (SELECT id FROM sessions WHERE unit_id = ?)"));
    if (!reports.exec({unitId}) || !reports.next())
        return fail(error, reports.error());
    if (reports.value(0).toLongLong() > 0)
        return fail(error, tr("unit %1 has sessions with issued reports; an issued report and what it shows are kept, so the unit stays")
                               .arg(unit->serial));
    if (!deletion.results().empty())
        return fail(error, QCoreApplication::translate("imulab::store::UnitRepository",
                                                       "unit %1 has %n stored result(s) (%2); results are never "
                                                       "deleted, so the unit and its sessions stay",
                                                       nullptr, int(deletion.results().size()))
                               .arg(unit->serial)
                               .arg(Deletion::idList(deletion.results())));
    if (!deletion.writing().empty())
        return fail(error, tr("unit %1 has a recording still being written (%2); stop it first")
                               .arg(unit->serial)
                               .arg(Deletion::idList(deletion.writing())));
    return deletion.execute(m_audit, describe(*unit), error) && tx.commit(error);
}

std::optional<Unit> UnitRepository::one(const QString &where, const QVariant &key, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM units WHERE %2 = ?").arg(kColumns, where));
    if (!q.exec({key})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next())
        return std::nullopt;
    return fromRow(q);
}

std::optional<Unit> UnitRepository::byId(qint64 id, QString *error) const { return one(QStringLiteral("id"), id, error); }

std::optional<Unit> UnitRepository::bySerial(const QString &serial, QString *error) const
{
    return one(QStringLiteral("serial"), serial, error);
}

std::optional<Unit> UnitRepository::findOrAdd(const QString &serial, QString *error) const
{
    // Looked up under the write lock, so two recorders of a new unit do not both add it.
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    QString e;
    if (auto u = bySerial(serial, &e))
        return u;
    if (!e.isEmpty()) {
        fail(error, e);
        return std::nullopt;
    }
    Unit u;
    u.serial = serial;
    if (!add(u, error) || !tx.commit(error))
        return std::nullopt;
    return u;
}

std::vector<Unit> UnitRepository::all(QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM units ORDER BY serial").arg(kColumns));
    std::vector<Unit> out;
    if (!q.exec()) {
        fail(error, q.error());
        return out;
    }
    while (q.next())
        out.push_back(fromRow(q));
    return out;
}

qint64 UnitRepository::count(QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT count(*) FROM units"));
    if (!q.exec() || !q.next()) {
        fail(error, q.error());
        return -1;
    }
    return q.value(0).toLongLong();
}

} // namespace imulab::store
