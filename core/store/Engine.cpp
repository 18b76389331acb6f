#include "store/Engine.h"

#include "store/sqlite/SqliteEngine.h"

namespace imulab::store {

const Engine &engineFor(const QString &)
{
    // Every location is a file so far; a server's URL will pick its engine here.
    return sqlite::engine();
}

const Engine &engineOf(const QSqlDatabase &)
{
    // One engine so far; with a second, the connection's driverName() tells them apart.
    return sqlite::engine();
}

} // namespace imulab::store
