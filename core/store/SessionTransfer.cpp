#include "store/SessionTransfer.h"

#include "platform/OutputFile.h"
#include "store/RecordingReader.h"

#include "store/AuditLog.h"
#include "store/Database.h"
#include "store/Engine.h"
#include "store/Sql.h"
#include "store/sqlite/SqliteEngine.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <map>
#include <set>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::SessionTransfer", s); }

using IdMap = std::map<qint64, qint64>;

/// Copies rows between two databases of the same schema, with foreign keys renumbered.
class RowCopier
{
public:
    RowCopier(const QSqlDatabase &from, const QSqlDatabase &to) : m_from(from), m_to(to) {}

    /// Copies the rows of `table` where `keyColumn` = `key`, mapping the columns named in `remap`
    /// through their maps (a NULL stays NULL; an unmapped optional reference becomes NULL).
    /// Returns old id → new id for tables with an `id` column.
    std::optional<IdMap> copy(const QString &table, const QString &keyColumn, qint64 key,
                              const std::map<QString, const IdMap *> &remap, QString *error)
    {
        const QStringList columns = columnsOf(table, error);
        if (columns.isEmpty())
            return std::nullopt;
        QStringList kept;
        for (const auto &c : columns)
            if (c != QLatin1String("id"))
                kept << c;
        const bool hasId = columns.contains(QStringLiteral("id"));
        // Table and column names come from the schema itself, never from input.
        Statement select(m_from, QStringLiteral("SELECT %1%2 FROM %3 WHERE %4 = ? ORDER BY %5")
                                     .arg(hasId ? QStringLiteral("id, ") : QString(), kept.join(QStringLiteral(", ")), table,
                                          keyColumn, hasId ? QStringLiteral("id") : engineOf(m_from).insertionOrder()));
        QStringList marks;
        for (int i = 0; i < kept.size(); ++i)
            marks << QStringLiteral("?");
        Statement insert(m_to, QStringLiteral("INSERT INTO %1(%2) VALUES(%3)").arg(table, kept.join(QStringLiteral(", ")),
                                                                                    marks.join(QStringLiteral(", "))));
        if (!select.exec({key})) {
            fail(error, select.error());
            return std::nullopt;
        }
        IdMap ids;
        const int offset = hasId ? 1 : 0;
        while (select.next()) {
            QSqlQuery &q = insert.query();
            for (int i = 0; i < kept.size(); ++i) {
                QVariant v = select.value(i + offset);
                const auto m = remap.find(kept[i]);
                if (m != remap.end() && !v.isNull()) {
                    const auto to = m->second->find(v.toLongLong());
                    v = to == m->second->end() ? QVariant() : QVariant(to->second);
                }
                q.bindValue(i, v);
            }
            if (!q.exec()) {
                fail(error, tr("copying %1: %2").arg(table, sqlMessage(q.lastError())));
                return std::nullopt;
            }
            if (hasId)
                ids[select.value(0).toLongLong()] = q.lastInsertId().toLongLong();
        }
        return ids;
    }

private:
    QStringList columnsOf(const QString &table, QString *error)
    {
        QString e;
        const QStringList out = engineOf(m_from).columns(m_from, table, &e);
        if (out.isEmpty())
            fail(error, e.isEmpty() ? tr("no table %1").arg(table) : e);
        return out;
    }

    QSqlDatabase m_from, m_to;
};

std::vector<qint64> ids(const QSqlDatabase &db, const QString &sql, qint64 key, QString *error)
{
    Statement q(db, sql);
    std::vector<qint64> out;
    if (!q.exec({key})) {
        fail(error, q.error());
        return out;
    }
    while (q.next())
        out.push_back(q.value(0).toLongLong());
    return out;
}

/// A recording of `recordings` that `to` already holds: the same unit, start and content hash (a chain
/// of the chunk digests, so the same samples). Empty when none; else "recording A is recording B of
/// session C there". Importing a session file twice would otherwise duplicate every sample silently.
QString alreadyThere(const QSqlDatabase &from, const QSqlDatabase &to, const std::vector<qint64> &recordings, QString *error)
{
    Statement mine(from, QStringLiteral("SELECT r.content_hash, r.started_at, u.serial FROM recordings r "
                                        "JOIN units u ON u.id = r.unit_id WHERE r.id = ? AND r.sample_count > 0"));
    Statement theirs(to, QStringLiteral("SELECT r.id, r.session_id FROM recordings r JOIN units u ON u.id = r.unit_id "
                                        "WHERE r.content_hash = ? AND r.started_at = ? AND u.serial = ? ORDER BY r.id"));
    for (qint64 id : recordings) {
        if (!mine.exec({id})) {
            fail(error, mine.error());
            return {};
        }
        if (!mine.next() || mine.value(0).toString().isEmpty())
            continue;
        const QString hash = mine.value(0).toString(), serial = mine.value(2).toString();
        if (!theirs.exec({hash, mine.value(1), serial})) {
            fail(error, theirs.error());
            return {};
        }
        if (theirs.next())
            return tr("its recording %1 (unit %2, content %3…) is already there as recording %4 of session %5")
                .arg(id)
                .arg(serial, hash.left(12))
                .arg(theirs.value(0).toLongLong())
                .arg(theirs.value(1).isNull() ? tr("none") : theirs.value(1).toString());
    }
    return {};
}

} // namespace

std::optional<TransferReport> SessionTransfer::copy(const QSqlDatabase &from, const QSqlDatabase &to, qint64 sessionId,
                                                    const QString &action, QString *error)
{
    Statement session(from, QStringLiteral("SELECT s.unit_id, u.serial FROM sessions s JOIN units u ON u.id = s.unit_id WHERE s.id = ?"));
    if (!session.exec({sessionId}) || !session.next()) {
        fail(error, session.error().isEmpty() ? tr("no session with id %1").arg(sessionId) : session.error());
        return std::nullopt;
    }
    const qint64 unitId = session.value(0).toLongLong();
    const QString serial = session.value(1).toString();

    // The session's recordings, and any other recording one of its results was computed from.
    QString e;
    std::vector<qint64> recordings = ids(from, QStringLiteral(
        "WITH k(session) AS (SELECT ?) SELECT id FROM recordings, k WHERE session_id = k.session UNION "
        "SELECT i.recording_id FROM result_inputs i JOIN results r ON r.id = i.result_id, k WHERE r.session_id = k.session "
        "ORDER BY 1"), sessionId, &e);
    if (!e.isEmpty()) {
        fail(error, e);
        return std::nullopt;
    }
    Statement open(from, QStringLiteral("SELECT count(*) FROM recordings WHERE id = ? AND status = 'recording'"));
    for (qint64 r : recordings)
        if (!open.exec({r}) || !open.next() || open.value(0).toInt() != 0) {
            fail(error, tr("recording %1 of session %2 is still being written; transfer it once it is closed").arg(r).arg(sessionId));
            return std::nullopt;
        }

    // Damaged samples never travel: every chunk is checked against its digest, the chain against the
    // content hash, before anything is copied.
    for (qint64 r : recordings)
        if (!RecordingReader(from).verify(r, &e)) {
            fail(error, tr("session %1 cannot be transferred: %2").arg(sessionId).arg(e));
            return std::nullopt;
        }

    QString checkError;
    if (const QString there = alreadyThere(from, to, recordings, &checkError); !there.isEmpty() || !checkError.isEmpty()) {
        fail(error, checkError.isEmpty() ? tr("session %1 of unit %2 is already in this lab database: %3; nothing was copied")
                                               .arg(sessionId).arg(serial, there)
                                         : checkError);
        return std::nullopt;
    }

    Transaction tx(to);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    RowCopier copier(from, to);
    IdMap units;
    Statement known(to, QStringLiteral("SELECT id FROM units WHERE serial = ?"));
    if (!known.exec({serial})) {
        fail(error, known.error());
        return std::nullopt;
    }
    if (known.next()) {
        units[unitId] = known.value(0).toLongLong();
    } else {
        const auto copied = copier.copy(QStringLiteral("units"), QStringLiteral("id"), unitId, {}, error);
        if (!copied)
            return std::nullopt;
        units = *copied;
    }
    const auto sessions = copier.copy(QStringLiteral("sessions"), QStringLiteral("id"), sessionId,
                                      {{QStringLiteral("unit_id"), &units}}, error);
    if (!sessions)
        return std::nullopt;
    const auto steps = copier.copy(QStringLiteral("steps"), QStringLiteral("session_id"), sessionId,
                                   {{QStringLiteral("session_id"), &*sessions}}, error);
    if (!steps)
        return std::nullopt;
    // The vibration log of its steps, one event at a time in id order, so that a correction finds
    // the event it corrects already copied. A file from before schema version 4 has none.
    QString noTable;
    if (!engineOf(from).columns(from, QStringLiteral("vibration_events"), &noTable).isEmpty()) {
        QString listError;
        const std::vector<qint64> events =
            ids(from, QStringLiteral("SELECT e.id FROM vibration_events e JOIN steps s ON s.id = e.step_id WHERE s.session_id = ? "
                                     "ORDER BY e.id"),
                sessionId, &listError);
        if (!listError.isEmpty()) {
            fail(error, listError);
            return std::nullopt;
        }
        IdMap copiedEvents;
        for (qint64 ev : events) {
            const auto one = copier.copy(QStringLiteral("vibration_events"), QStringLiteral("id"), ev,
                                         {{QStringLiteral("step_id"), &*steps}, {QStringLiteral("corrects"), &copiedEvents}}, error);
            if (!one)
                return std::nullopt;
            copiedEvents.insert(one->begin(), one->end());
        }
    }

    TransferReport report;
    report.sessionId = sessions->at(sessionId);
    IdMap recs;
    for (qint64 r : recordings) {
        const auto one = copier.copy(QStringLiteral("recordings"), QStringLiteral("id"), r,
                                     {{QStringLiteral("unit_id"), &units},
                                      {QStringLiteral("session_id"), &*sessions},
                                      {QStringLiteral("step_id"), &*steps}},
                                     error);
        if (!one)
            return std::nullopt;
        recs.insert(one->begin(), one->end());
        report.recordingIds.push_back(one->at(r));
        for (const char *child : {"recording_channels", "chunks", "overview", "segments"})
            if (!copier.copy(QLatin1String(child), QStringLiteral("recording_id"), r, {{QStringLiteral("recording_id"), &recs}},
                             error))
                return std::nullopt;
    }
    const std::vector<qint64> results =
        ids(from, QStringLiteral("SELECT id FROM results WHERE session_id = ? ORDER BY id"), sessionId, &e);
    IdMap res;
    for (qint64 r : results) {
        // In id order, so a correction finds the result it supersedes already copied.
        const auto one = copier.copy(QStringLiteral("results"), QStringLiteral("id"), r,
                                     {{QStringLiteral("unit_id"), &units},
                                      {QStringLiteral("session_id"), &*sessions},
                                      {QStringLiteral("step_id"), &*steps},
                                      {QStringLiteral("supersedes"), &res}},
                                     error);
        if (!one)
            return std::nullopt;
        res.insert(one->begin(), one->end());
        for (const char *child : {"result_inputs", "allan_points"})
            if (!copier.copy(QLatin1String(child), QStringLiteral("result_id"), r,
                             {{QStringLiteral("result_id"), &res}, {QStringLiteral("recording_id"), &recs}}, error))
                return std::nullopt;
        ++report.results;
    }
    const QJsonObject details{{QStringLiteral("source_session_id"), sessionId},
                              {QStringLiteral("unit_serial"), serial},
                              {QStringLiteral("recordings"), static_cast<qint64>(recordings.size())},
                              {QStringLiteral("results"), report.results}};
    if (!AuditLog(to, defaultActor()).append(action, QStringLiteral("session"), report.sessionId, details, error) ||
        !tx.commit(error))
        return std::nullopt;
    return report;
}

bool SessionTransfer::isSessionFile(const QString &path) { return sqlite::isDatabaseFile(path); }

std::optional<TransferReport> SessionTransfer::exportSession(const Connection &source, qint64 sessionId,
                                                             const QString &path, QString *error)
{
    // Built in a temporary file beside the target and put in place only when complete.
    platform::OutputFile::Options o;
    o.regularFileOnly = true;
    o.mustBeNew = true;
    auto file = platform::OutputFile::open(path, o, error);
    if (!file)
        return std::nullopt;
    std::optional<TransferReport> report;
    const QString working = file->workingPath();
    auto failed = [&] {
        if (const QString cause = platform::OutputFile::likelyCause(working); !cause.isEmpty() && error)
            *error = tr("cannot write %1: %2 (%3); nothing is left there").arg(path, cause, *error);
        return std::nullopt;
    };
    {
        auto target = Connection::open(working, {}, error);
        if (!target)
            return failed();
        report = copy(source.db(), target->db(), sessionId, QStringLiteral("export"), error);
        if (!report)
            return failed();
        // One self-contained file (SQLite: the WAL folded in).
        target->engine().makeSelfContained(target->db());
    }
    if (!file->commit(error))
        return std::nullopt;
    return report;
}

std::optional<std::vector<TransferReport>> SessionTransfer::importSessions(const Connection &destination,
                                                                           const QString &path, QString *error)
{
    OpenOptions o;
    o.create = false;
    o.recover = false; // a carrier file is read, not repaired; open recordings in it are refused
    auto source = Connection::open(path, o, error);
    if (!source)
        return std::nullopt;
    QString e;
    const auto sessions = ids(source->db(), QStringLiteral("SELECT id FROM sessions WHERE id > ? ORDER BY id"), 0, &e);
    if (!e.isEmpty() || sessions.empty()) {
        fail(error, e.isEmpty() ? tr("%1 holds no session").arg(path) : e);
        return std::nullopt;
    }
    Transaction tx(destination);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    std::vector<TransferReport> out;
    for (qint64 s : sessions) {
        auto r = copy(source->db(), destination.db(), s, QStringLiteral("import"), error);
        if (!r)
            return std::nullopt;
        out.push_back(*r);
    }
    if (!tx.commit(error))
        return std::nullopt;
    return out;
}

} // namespace imulab::store
