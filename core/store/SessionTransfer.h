#pragma once

#include <QSqlDatabase>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

struct TransferReport
{
    qint64 sessionId = 0;             ///< in the destination
    std::vector<qint64> recordingIds; ///< in the destination, in source order
    qint64 results = 0;
};

/// Moves a whole test session between lab databases: its unit, steps, recordings (raw chunks,
/// overview, channels, segments), results and their Allan curves. The carrier is a standalone lab
/// database file holding just that session, so it opens with every tool that opens a lab database.
/// Raw chunks are copied as they are, so content hashes and result input hashes still prove the data.
class SessionTransfer
{
public:
    /// Whether `path` looks like such a session file (rather than, say, a CSV recording).
    static bool isSessionFile(const QString &path);
    /// Writes session `sessionId` of `source` into a new file at `path` (which must not exist).
    static std::optional<TransferReport> exportSession(const Connection &source, qint64 sessionId, const QString &path,
                                                       QString *error);
    /// Imports every session of the standalone file at `path` into `destination`, in one transaction.
    /// The unit is matched by serial number (created when the lab does not know it).
    static std::optional<std::vector<TransferReport>> importSessions(const Connection &destination, const QString &path,
                                                                     QString *error);
    /// Copies one session between two open lab databases of the same schema, in one transaction.
    static std::optional<TransferReport> copy(const QSqlDatabase &from, const QSqlDatabase &to, qint64 sessionId,
                                              const QString &action, QString *error);
};

} // namespace imulab::store
