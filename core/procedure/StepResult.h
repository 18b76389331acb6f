#pragma once

#include "store/Entities.h"

#include <QString>

#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

/// The earlier result of a step that a redo replaces: it stays in the store, superseded, with the reason.
struct Supersedes
{
    qint64 resultId = 0;
    QString reason;
};

/// Stores a step's result: as new, or as the correction of `supersedes` when there is one.
std::optional<qint64> storeStepResult(const store::Connection &db, store::Result &result,
                                      const std::optional<Supersedes> &supersedes, QString *error);

} // namespace imulab::procedure
