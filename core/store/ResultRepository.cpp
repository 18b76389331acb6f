#include "store/ResultRepository.h"

#include "store/Database.h"

#include "store/Keywords.h"
#include "store/Sql.h"

#include "imulab/version.h"

#include <QCoreApplication>
#include <QCryptographicHash>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::ResultRepository", s); }

const QString kColumns = QStringLiteral("id, kind, unit_id, session_id, step_id, parameters, coefficients, inputs_hash, "
                                        "software_version, created_at, created_by, supersedes, reason");

} // namespace

ResultRepository::ResultRepository(const Connection &connection, QString actor)
    : ResultRepository(connection.db(), std::move(actor))
{
}

std::optional<qint64> ResultRepository::add(Result &r, QString *error) const
{
    Transaction tx(m_db);
    if (!tx.active()) {
        fail(error, tx.error());
        return std::nullopt;
    }
    QCryptographicHash inputsHash(QCryptographicHash::Sha256);
    Statement hashOf(m_db, QStringLiteral("SELECT content_hash, status FROM recordings WHERE id = ?"));
    for (auto &in : r.inputs) {
        if (!hashOf.exec({in.recordingId}) || !hashOf.next()) {
            fail(error, hashOf.error().isEmpty() ? tr("no recording with id %1").arg(in.recordingId) : hashOf.error());
            return std::nullopt;
        }
        if (hashOf.value(1).toString() == keyword(RecordingStatus::Recording)) {
            fail(error, tr("recording %1 is still being written; results need closed recordings").arg(in.recordingId));
            return std::nullopt;
        }
        in.contentHash = hashOf.value(0).toString();
        inputsHash.addData(in.contentHash.toLatin1());
        hashOf.query().finish();
    }
    r.inputsHash = QString::fromLatin1(inputsHash.result().toHex());
    r.softwareVersion = QLatin1String(kVersion);
    r.createdAt = nowUtc();
    r.createdBy = m_audit.actor();
    Statement q(m_db, QStringLiteral("INSERT INTO results(kind, unit_id, session_id, step_id, parameters, coefficients, "
                                     "inputs_hash, software_version, created_at, created_by, supersedes, reason) "
                                     "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    if (!q.exec({keyword(r.kind), r.unitId, nullable(r.sessionId), nullable(r.stepId), toJson(r.parameters),
                 toJson(r.coefficients),
                 r.inputsHash, r.softwareVersion, r.createdAt, r.createdBy, nullable(r.supersedes), r.reason})) {
        fail(error, q.error());
        return std::nullopt;
    }
    r.id = q.lastInsertId();
    Statement input(m_db, QStringLiteral("INSERT INTO result_inputs(result_id, position, recording_id, content_hash) "
                                         "VALUES(?, ?, ?, ?)"));
    for (std::size_t i = 0; i < r.inputs.size(); ++i)
        if (!input.exec({r.id, static_cast<qint64>(i), r.inputs[i].recordingId, r.inputs[i].contentHash})) {
            fail(error, input.error());
            return std::nullopt;
        }
    Statement point(m_db, QStringLiteral("INSERT INTO allan_points(result_id, channel, tau, adev, adev_error, clusters) "
                                         "VALUES(?, ?, ?, ?, ?, ?)"));
    for (const auto &p : r.allanCurve)
        if (!point.exec({r.id, p.channel, p.tau, p.adev, nullable(p.adevError), nullable(p.clusters)})) {
            fail(error, point.error());
            return std::nullopt;
        }
    QJsonObject details{{QStringLiteral("kind"), keyword(r.kind)}, {QStringLiteral("unit_id"), r.unitId},
                        {QStringLiteral("inputs_hash"), r.inputsHash}};
    if (r.supersedes) {
        details.insert(QStringLiteral("supersedes"), *r.supersedes);
        details.insert(QStringLiteral("reason"), r.reason);
    }
    if (!m_audit.append(r.supersedes ? QStringLiteral("correct") : QStringLiteral("create"), QStringLiteral("result"),
                        r.id, details, error) ||
        !tx.commit(error))
        return std::nullopt;
    return r.id;
}

std::optional<qint64> ResultRepository::correct(qint64 id, Result &replacement, const QString &reason, QString *error) const
{
    const auto old = byId(id, error);
    if (!old) {
        fail(error, tr("no result with id %1 to correct").arg(id));
        return std::nullopt;
    }
    if (reason.trimmed().isEmpty()) {
        fail(error, tr("a correction needs a reason"));
        return std::nullopt;
    }
    replacement.supersedes = id;
    replacement.reason = reason;
    return add(replacement, error);
}

std::optional<Result> ResultRepository::byId(qint64 id, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT %1 FROM results WHERE id = ?").arg(kColumns));
    if (!q.exec({id})) {
        fail(error, q.error());
        return std::nullopt;
    }
    if (!q.next())
        return std::nullopt;
    Result r;
    r.id = q.value(0).toLongLong();
    const auto kind = keywordFromDatabase<ResultKind>(q.value(1).toString(), tr("the kind of result %1").arg(r.id), error);
    if (!kind)
        return std::nullopt;
    r.kind = *kind;
    r.unitId = q.value(2).toLongLong();
    r.sessionId = optionalId(q.value(3));
    r.stepId = optionalId(q.value(4));
    r.parameters = fromJson(q.value(5).toString());
    r.coefficients = fromJson(q.value(6).toString());
    r.inputsHash = q.value(7).toString();
    r.softwareVersion = q.value(8).toString();
    r.createdAt = q.value(9).toString();
    r.createdBy = q.value(10).toString();
    r.supersedes = optionalId(q.value(11));
    r.reason = q.value(12).toString();

    Statement in(m_db, QStringLiteral("SELECT recording_id, content_hash FROM result_inputs WHERE result_id = ? ORDER BY position"));
    if (!in.exec({id})) {
        fail(error, in.error());
        return std::nullopt;
    }
    while (in.next())
        r.inputs.push_back({in.value(0).toLongLong(), in.value(1).toString()});
    Statement pts(m_db, QStringLiteral("SELECT channel, tau, adev, adev_error, clusters FROM allan_points "
                                       "WHERE result_id = ? ORDER BY channel, tau"));
    if (!pts.exec({id})) {
        fail(error, pts.error());
        return std::nullopt;
    }
    while (pts.next())
        r.allanCurve.push_back({pts.value(0).toString(), pts.value(1).toDouble(), pts.value(2).toDouble(),
                                optionalReal(pts.value(3)), optionalId(pts.value(4))});
    return r;
}

std::vector<Result> ResultRepository::forUnit(qint64 unitId, bool current, QString *error) const
{
    Statement q(m_db, QStringLiteral("SELECT id FROM results r WHERE unit_id = ? AND (NOT ? OR NOT EXISTS "
                                     "(SELECT 1 FROM results c WHERE c.supersedes = r.id)) ORDER BY id"));
    std::vector<Result> out;
    if (!q.exec({unitId, current})) {
        fail(error, q.error());
        return out;
    }
    std::vector<qint64> ids;
    while (q.next())
        ids.push_back(q.value(0).toLongLong());
    for (qint64 id : ids) {
        auto r = byId(id, error);
        if (!r)
            return {};
        out.push_back(std::move(*r));
    }
    return out;
}

} // namespace imulab::store
