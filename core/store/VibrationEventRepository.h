#pragma once

#include <QSqlDatabase>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// One row of the vibration tracker's log, as stored (schema version 4). The meaning of its words
/// (axis, section, type, reason) is the procedure's (procedure/vibration/Schedule.h).
struct VibrationEventRow
{
    qint64 id = 0;
    qint64 stepId = 0;
    QString utc; ///< ISO 8601 UTC
    QString operatorName;
    QString axis, section, type, reason;
    std::optional<double> levelDb;
    QString text;
    std::optional<qint64> corrects;
    QString loggedAt; ///< when the row was written (UTC)
};

/// The vibration log of a campaign's vibration step: appended to, never edited (the database refuses
/// both an update and a delete), every append audited.
class VibrationEventRepository
{
public:
    VibrationEventRepository(const Connection &connection, QString actor);
    VibrationEventRepository(QSqlDatabase db, QString actor) : m_db(std::move(db)), m_actor(std::move(actor)) {}

    /// Stores `row` (its id and logged_at are set); false with the database's reason.
    bool append(VibrationEventRow &row, QString *error) const;
    /// The step's events, in the order they were logged.
    [[nodiscard]] std::vector<VibrationEventRow> forStep(qint64 stepId, QString *error = nullptr) const;

private:
    QSqlDatabase m_db;
    QString m_actor;
};

} // namespace imulab::store
