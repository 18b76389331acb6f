#include "store/RecordingRepository.h"

#include "store/Database.h"
#include "store/Deletion.h"
#include "store/Keywords.h"
#include "store/Sql.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>

#include <cmath>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::RecordingRepository", s); }

const QString kColumns = QStringLiteral(
    "id, unit_id, session_id, step_id, source_kind, source, sample_rate, has_temperature, started_at, ended_at, "
    "t_first, t_last, sample_count, chunk_count, frames, checksum_errors, missing_samples, gaps, reconnects, status, "
    "error, content_hash, notes");

std::optional<Recording> fromRow(const Statement &q, QString *error)
{
    Recording r;
    r.id = q.value(0).toLongLong();
    r.unitId = q.value(1).toLongLong();
    r.sessionId = optionalId(q.value(2));
    r.stepId = optionalId(q.value(3));
    const auto source = keywordFromDatabase<SourceKind>(q.value(4).toString(), tr("the source of recording %1").arg(r.id), error);
    const auto status = source ? keywordFromDatabase<RecordingStatus>(q.value(19).toString(),
                                                                     tr("the status of recording %1").arg(r.id), error)
                               : std::nullopt;
    if (!status)
        return std::nullopt;
    r.sourceKind = *source;
    r.status = *status;
    r.source = fromJson(q.value(5).toString());
    r.sampleRate = q.value(6).toDouble();
    r.hasTemperature = q.value(7).toBool();
    r.startedAt = q.value(8).toString();
    r.endedAt = q.value(9).toString();
    r.tFirst = optionalReal(q.value(10));
    r.tLast = optionalReal(q.value(11));
    r.sampleCount = q.value(12).toLongLong();
    r.chunkCount = q.value(13).toLongLong();
    r.counters.frames = q.value(14).toULongLong();
    r.counters.checksumErrors = q.value(15).toULongLong();
    r.counters.missingSamples = q.value(16).toULongLong();
    r.counters.gaps = q.value(17).toULongLong();
    r.counters.reconnections = q.value(18).toULongLong();
    r.error = q.value(20).toString();
    r.contentHash = q.value(21).toString();
    r.notes = q.value(22).toString();
    return r;
}

/// A RecordingFilter as SQL: execFiltered() binds its values.
const QString kFilter = QStringLiteral("WHERE (? IS NULL OR unit_id = ?) AND (? IS NULL OR session_id = ?) AND "
                                       "(? IS NULL OR status = ?)");

bool execFiltered(Statement &q, const RecordingFilter &f)
{
    const QVariant status = f.status ? QVariant(keyword(*f.status)) : QVariant();
    return q.exec({nullable(f.unitId), nullable(f.unitId), nullable(f.sessionId), nullable(f.sessionId), status, status});
}

} // namespace

RecordingRepository::RecordingRepository(const Connection &connection, QString actor)
    : RecordingRepository(connection.db(), std::move(actor))
{
}

std::optional<qint64> RecordingRepository::create(Recording &r, QString *error) const
{
    if (!(r.sampleRate > 0) || !std::isfinite(r.sampleRate)) {
        fail(error, tr("a recording needs a positive sample rate"));
        return std::nullopt;
    }
    // The blob layout follows these rows: always t, then the value channels in their fixed order.
    const ChannelMask channels = r.valueChannels();
    if (!(channels & kMotionChannels)) {
        fail(error, tr("a recording needs at least one of the channels acc_x … gyro_z"));
        return std::nullopt;
    }
    r.channels = Recording::channelsFor(channels);
    r.hasTemperature = channels & kTemperatureChannel;
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    if (r.startedAt.isEmpty())
        r.startedAt = nowUtc();
    r.status = RecordingStatus::Recording;
    Statement q(m_db, QStringLiteral("INSERT INTO recordings(unit_id, session_id, step_id, source_kind, source, sample_rate, "
                                     "has_temperature, started_at, notes) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({r.unitId, nullable(r.sessionId), nullable(r.stepId), keyword(r.sourceKind), toJson(r.source), r.sampleRate,
                 r.hasTemperature, r.startedAt, r.notes})) {
        fail(error, q.error().contains(QLatin1String("FOREIGN KEY"))
                        ? tr("the recording's unit, session or step does not exist")
                        : q.error());
        return std::nullopt;
    }
    r.id = q.lastInsertId();
    Statement ch(m_db, QStringLiteral("INSERT INTO recording_channels(recording_id, position, name, unit) VALUES(?, ?, ?, ?)"));
    for (std::size_t i = 0; i < r.channels.size(); ++i)
        if (!ch.exec({r.id, static_cast<qint64>(i), r.channels[i].name, r.channels[i].unit})) {
            fail(error, ch.error());
            return std::nullopt;
        }
    const QJsonObject details{{QStringLiteral("unit_id"), r.unitId},
                              {QStringLiteral("source_kind"), keyword(r.sourceKind)},
                              {QStringLiteral("source"), r.source},
                              {QStringLiteral("sample_rate"), r.sampleRate}};
    if (!m_audit.append(QStringLiteral("create"), QStringLiteral("recording"), r.id, details, error) ||
        !holdRecordingLock(m_db.databaseName(), r.id, error))
        return std::nullopt;
    if (!tx.commit(error)) {
        releaseRecordingLock(m_db.databaseName(), r.id);
        return std::nullopt;
    }
    return r.id;
}

std::optional<Recording> RecordingRepository::byId(qint64 id, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM recordings WHERE id = ?").arg(kColumns));
    if (!q.exec({id})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next())
        return std::nullopt;
    auto r = fromRow(q, error);
    if (!r || !loadChannels(*r, error))
        return std::nullopt;
    return r;
}

std::vector<Recording> RecordingRepository::list(const RecordingFilter &f, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM recordings %2 ORDER BY id").arg(kColumns, kFilter));
    std::vector<Recording> out;
    if (!execFiltered(q, f)) {
        fail(error, q.error());
        return out;
    }
    while (q.next()) {
        auto r = fromRow(q, error);
        if (!r)
            return {};
        out.push_back(std::move(*r));
    }
    for (auto &r : out) // so a listing can say which channels each one has
        if (!loadChannels(r, error))
            return {};
    return out;
}

std::vector<qint64> RecordingRepository::ids(const RecordingFilter &f, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id FROM recordings %1 ORDER BY id").arg(kFilter));
    std::vector<qint64> out;
    if (!execFiltered(q, f)) {
        fail(error, q.error());
        return out;
    }
    while (q.next())
        out.push_back(q.value(0).toLongLong());
    return out;
}

bool RecordingRepository::loadChannels(Recording &r, QString *error) const
{
    Statement ch(m_db, QStringLiteral("SELECT name, unit FROM recording_channels WHERE recording_id = ? ORDER BY position"));
    if (!ch.exec({r.id}))
        return fail(error, ch.error());
    while (ch.next())
        r.channels.push_back({ch.value(0).toString(), ch.value(1).toString()});
    return true;
}

bool RecordingRepository::seal(qint64 id, RecordingStatus status, const QString &message, const QString &action,
                               QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    const auto r = byId(id, error);
    if (!r)
        return fail(error, tr("no recording with id %1").arg(id));
    Statement totals(m_db, QStringLiteral("SELECT count(*), coalesce(sum(n), 0), min(t0), max(t1) FROM chunks WHERE recording_id = ?"));
    if (!totals.exec({id}) || !totals.next())
        return fail(error, totals.error());
    const qint64 chunks = totals.value(0).toLongLong(), samples = totals.value(1).toLongLong();
    const QVariant tFirst = totals.value(2), tLast = totals.value(3);

    // The content hash chains the per-chunk digests, so sealing a 12-hour recording reads 32 bytes a chunk.
    QCryptographicHash hash(QCryptographicHash::Sha256);
    Statement digests(m_db, QStringLiteral("SELECT sha256 FROM chunks WHERE recording_id = ? ORDER BY seq"));
    if (!digests.exec({id}))
        return fail(error, digests.error());
    while (digests.next())
        hash.addData(digests.value(0).toByteArray());

    QString started = r->startedAt;
    QString ended = nowUtc();
    const QDateTime start = QDateTime::fromString(r->startedAt, Qt::ISODateWithMs);
    if (!tLast.isNull() && start.isValid()) {
        const QDateTime now = QDateTime::fromString(ended, Qt::ISODateWithMs);
        const qint64 spanMs = std::llround((tLast.toDouble() - tFirst.toDouble()) * 1000.0);
        const QDateTime dataEnd = start.addMSecs(spanMs);
        if (dataEnd > now) {
            // Made faster than real time (the virtual IMU, a replay): the times describe the data,
            // which cannot have ended after it was stored, so it ends now and starts its span before.
            started = now.addMSecs(-spanMs).toString(Qt::ISODateWithMs);
        } else if (status != RecordingStatus::Complete) {
            // After a crash the end is where the stored samples end, not when someone reopened the file.
            ended = dataEnd.toString(Qt::ISODateWithMs);
        }
    }
    Statement q(m_db, QStringLiteral("UPDATE recordings SET status = ?, error = ?, started_at = ?, ended_at = ?, t_first = ?, "
                                     "t_last = ?, sample_count = ?, chunk_count = ?, content_hash = ? WHERE id = ?"));
    const QString hex = QString::fromLatin1(hash.result().toHex());
    if (!q.exec({keyword(status), message, started, ended, tFirst, tLast, samples, chunks, hex, id}))
        return fail(error, q.error());
    const QJsonObject details{{QStringLiteral("status"), keyword(status)},
                              {QStringLiteral("samples"), samples},
                              {QStringLiteral("content_hash"), hex},
                              {QStringLiteral("message"), message}};
    if (!m_audit.append(action, QStringLiteral("recording"), id, details, error) || !tx.commit(error))
        return false;
    releaseRecordingLock(m_db.databaseName(), id);
    return true;
}

bool RecordingRepository::setNominalRate(qint64 id, double rate, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    Statement q(m_db, QStringLiteral("UPDATE recordings SET sample_rate = ? WHERE id = ? AND chunk_count = 0 AND status = 'recording'"));
    if (!q.exec({rate, id}))
        return fail(error, q.error());
    if (q.rowsAffected() != 1)
        return fail(error, QCoreApplication::translate("imulab::store::RecordingRepository",
                                                       "recording %1 already has samples; its rate cannot change").arg(id));
    return m_audit.append(QStringLiteral("update"), QStringLiteral("recording"), id, {{QStringLiteral("sample_rate"), rate}}, error) &&
           tx.commit(error);
}

bool RecordingRepository::setNotes(qint64 id, const QString &notes, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    return m_audit.replaceNotes(QStringLiteral("recordings"), QStringLiteral("recording"), id, notes, error) && tx.commit(error);
}

bool RecordingRepository::remove(qint64 id, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active())
        return fail(error, tx.error());
    QString e;
    if (!byId(id, &e))
        return fail(error, e.isEmpty() ? tr("no recording with id %1").arg(id) : e);
    const Deletion deletion(m_db, Deletion::Root::Recording, id);
    if (!deletion.error().isEmpty())
        return fail(error, deletion.error());
    if (!deletion.writing().empty())
        return fail(error, tr("recording %1 is still being written").arg(id));
    if (!deletion.results().empty())
        return fail(error, QCoreApplication::translate("imulab::store::RecordingRepository",
                                                       "recording %1 is an input of %n stored result(s) (%2); results "
                                                       "and their inputs are kept",
                                                       nullptr, int(deletion.results().size()))
                               .arg(id)
                               .arg(Deletion::idList(deletion.results())));
    return deletion.execute(m_audit, {}, error) && tx.commit(error);
}

std::optional<qint64> RecordingRepository::addSegment(Segment &s, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    Statement q(m_db, QStringLiteral("INSERT INTO segments(recording_id, t_start, t_end, label, kind) VALUES(?, ?, ?, ?, ?)"));
    if (!q.exec({s.recordingId, s.tStart, s.tEnd, s.label, keyword(s.kind)})) {
        fail(error, q.error());
        return std::nullopt;
    }
    s.id = q.lastInsertId();
    const QJsonObject details{{QStringLiteral("recording_id"), s.recordingId}, {QStringLiteral("label"), s.label},
                              {QStringLiteral("t_start"), s.tStart}, {QStringLiteral("t_end"), s.tEnd}};
    if (!m_audit.append(QStringLiteral("create"), QStringLiteral("segment"), s.id, details, error) || !tx.commit(error))
        return std::nullopt;
    return s.id;
}

std::vector<Segment> RecordingRepository::segments(qint64 recordingId, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id, recording_id, t_start, t_end, label, kind FROM segments "
                                     "WHERE recording_id = ? ORDER BY t_start, id"));
    std::vector<Segment> out;
    if (!q.exec({recordingId})) {
        fail(error, q.error());
        return out;
    }
    while (q.next()) {
        const qint64 id = q.value(0).toLongLong();
        const auto kind = keywordFromDatabase<SegmentKind>(q.value(5).toString(), tr("the kind of segment %1").arg(id), error);
        if (!kind)
            return {};
        out.push_back({id, q.value(1).toLongLong(), q.value(2).toDouble(), q.value(3).toDouble(), q.value(4).toString(), *kind});
    }
    return out;
}

} // namespace imulab::store
