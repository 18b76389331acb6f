#pragma once

#include "store/AuditLog.h"
#include "store/Entities.h"

#include <QSqlDatabase>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// Calibration and Allan results with their parameters, inputs and software version. Rows are never
/// edited or deleted (the schema's triggers refuse it); a correction is a new row that supersedes one.
class ResultRepository
{
public:
    ResultRepository(const Connection &connection, QString actor);
    /// On a connection the store's own code holds (a transfer's other file, recovery during open).
    ResultRepository(QSqlDatabase db, QString actor) : m_db(db), m_audit(db, std::move(actor)) {}
    /// Stores `result`: each input's content hash is taken from its recording (which must be closed),
    /// inputs_hash, software version, creator and time are filled in.
    std::optional<qint64> add(Result &result, QString *error) const;
    /// Stores `replacement` as a correction of result `id`, with the reason.
    std::optional<qint64> correct(qint64 id, Result &replacement, const QString &reason, QString *error) const;
    [[nodiscard]] std::optional<Result> byId(qint64 id, QString *error = nullptr) const;
    /// The results of a unit, oldest first; `current` leaves out the superseded ones.
    [[nodiscard]] std::vector<Result> forUnit(qint64 unitId, bool current, QString *error = nullptr) const;

private:
    QSqlDatabase m_db;
    AuditLog m_audit;
};

} // namespace imulab::store
