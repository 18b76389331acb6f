#pragma once

#include "store/AuditLog.h"
#include "store/Entities.h"

#include <QSqlDatabase>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// The units under test. Edits are allowed (a unit's notes grow) and each one is audited with the
/// values before and after; so is a deletion, with what the unit held.
class UnitRepository
{
public:
    UnitRepository(const Connection &connection, QString actor);
    /// On a connection the store's own code holds (a transfer's other file, recovery during open).
    UnitRepository(QSqlDatabase db, QString actor) : m_db(db), m_audit(db, std::move(actor)) {}
    /// Inserts `unit` (serial unique); fills id and times. Returns the id, or nullopt with a reason.
    std::optional<qint64> add(Unit &unit, QString *error) const;
    bool update(const Unit &unit, QString *error) const;
    /// Deletes the unit with its sessions, steps and recordings (samples included), in one transaction.
    /// Refused while one of its recordings is being written, and when any stored result refers to the
    /// unit or to anything it holds: results are never deleted.
    bool remove(qint64 unitId, QString *error) const;
    [[nodiscard]] std::optional<Unit> byId(qint64 id, QString *error = nullptr) const;
    [[nodiscard]] std::optional<Unit> bySerial(const QString &serial, QString *error = nullptr) const;
    /// The unit with this serial, created (with nothing but the serial) when the lab has none yet.
    std::optional<Unit> findOrAdd(const QString &serial, QString *error) const;
    [[nodiscard]] std::vector<Unit> all(QString *error = nullptr) const;
    /// How many units the lab holds, or -1 when that cannot be read.
    [[nodiscard]] qint64 count(QString *error = nullptr) const;

private:
    std::optional<Unit> one(const QString &where, const QVariant &key, QString *error) const;
    QSqlDatabase m_db;
    AuditLog m_audit;
};

} // namespace imulab::store
