#include "store/Engine.h"

#include "store/Sql.h"
#include "store/sqlite/SqliteEngine.h"

namespace imulab::store {

bool Engine::scanChunks(const QSqlDatabase &db, qint64 recordingId, qint64 fromSeq, bool columnDigests,
                        const std::function<bool(const ChunkRow &)> &visit, QString *error) const
{
    Statement q(db, QStringLiteral("SELECT seq, t0, t1, n, data, sha256, %1 FROM chunks WHERE recording_id = ? AND seq >= ? "
                                   "ORDER BY seq")
                        .arg(columnDigests ? QStringLiteral("column_sha256") : QStringLiteral("NULL")));
    if (!q.exec({recordingId, fromSeq})) {
        if (error)
            *error = q.error();
        return false;
    }
    while (q.next()) {
        const QByteArray data = q.value(4).toByteArray(), digest = q.value(5).toByteArray(), columns = q.value(6).toByteArray();
        if (!visit({q.value(0).toLongLong(), q.value(1).toDouble(), q.value(2).toDouble(), q.value(3).toLongLong(), data, digest,
                    columns}))
            return true;
    }
    if (q.query().lastError().isValid()) {
        if (error)
            *error = sqlMessage(q.query().lastError());
        return false;
    }
    return true;
}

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
