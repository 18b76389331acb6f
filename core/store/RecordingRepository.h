#pragma once

#include "store/AuditLog.h"
#include "store/Entities.h"

#include <QSqlDatabase>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

struct RecordingFilter
{
    std::optional<qint64> unitId;
    std::optional<qint64> sessionId;
    std::optional<RecordingStatus> status; ///< none: any
};

/// Recordings' descriptions, channels and position segments. The samples themselves are written by
/// RecordingWriter and read by RecordingReader.
class RecordingRepository
{
public:
    RecordingRepository(const Connection &connection, QString actor);
    /// On a connection the store's own code holds (a transfer's other file, recovery during open).
    RecordingRepository(QSqlDatabase db, QString actor) : m_db(db), m_audit(db, std::move(actor)) {}
    /// Inserts a recording in status `recording` with its channels (standard ones when empty), and takes
    /// its lock for this process until its writer takes it over or it is sealed (holdRecordingLock).
    std::optional<qint64> create(Recording &recording, QString *error) const;
    [[nodiscard]] std::optional<Recording> byId(qint64 id, QString *error = nullptr) const;
    [[nodiscard]] std::vector<Recording> list(const RecordingFilter &filter, QString *error = nullptr) const;
    /// The ids list() would give, without reading the rows.
    [[nodiscard]] std::vector<qint64> ids(const RecordingFilter &filter, QString *error = nullptr) const;
    /// Sets the nominal rate of a recording that has no chunks yet: a serial device's rate is only
    /// known once it has been measured, and the writer sizes its chunks from it when it starts.
    bool setNominalRate(qint64 id, double rate, QString *error) const;
    /// Replaces the notes; audited with the text before and after (an unchanged text writes nothing).
    bool setNotes(qint64 id, const QString &notes, QString *error) const;
    /// Closes a recording: counts, times and the content hash from its chunks, then `status`
    /// (complete or interrupted) and `message`. Audited as `action`.
    bool seal(qint64 id, RecordingStatus status, const QString &message, const QString &action, QString *error) const;

    /// Deletes the recording with its samples, overview, channels and segments in one transaction, audited
    /// with what it held. Refused while it is being written and when a stored result was computed from it
    /// (results are never deleted, so their inputs stay).
    bool remove(qint64 id, QString *error) const;

    std::optional<qint64> addSegment(Segment &segment, QString *error) const;
    [[nodiscard]] std::vector<Segment> segments(qint64 recordingId, QString *error = nullptr) const;

private:
    bool loadChannels(Recording &r, QString *error) const;
    QSqlDatabase m_db;
    AuditLog m_audit;
};

} // namespace imulab::store
