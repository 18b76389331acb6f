#pragma once
// Tests that export a session need one: the CLI has no command that makes it.

#include "store/Database.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

namespace imulab::test {

/// Opens the lab at `path`, adds a session for the unit `serial` and puts every recording in it.
/// False with the reason.
inline bool putRecordingsInNewSession(const QString &path, const QString &serial, QString *error)
{
    auto c = store::Connection::open(path, {}, error);
    if (!c)
        return false;
    const auto unit = store::UnitRepository(c->db(), QStringLiteral("test")).bySerial(serial);
    if (!unit) {
        *error = QStringLiteral("no unit %1").arg(serial);
        return false;
    }
    store::Session s;
    s.unitId = unit->id;
    if (!store::SessionRepository(c->db(), QStringLiteral("test")).add(s, error))
        return false;
    store::Statement attach(c->db(), QStringLiteral("UPDATE recordings SET session_id = ?"));
    if (!attach.exec({s.id})) {
        *error = attach.error();
        return false;
    }
    return true;
}

} // namespace imulab::test
