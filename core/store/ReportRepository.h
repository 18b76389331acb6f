#pragma once

#include <QSqlDatabase>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::store {

class Connection;

/// A report made of a session (schema version 7): the PDF itself lives where it was written; the
/// store keeps its SHA-256 so that a file can be checked against what was issued.
struct IssuedReport
{
    qint64 id = 0;
    qint64 sessionId = 0;
    QString sha256; ///< hex, of the PDF's bytes
    qint64 bytes = 0;
    int pages = 0;
    QString paper;  ///< a4, letter
    QString fileName;
    QString softwareVersion;
    QString createdAt;
    QString createdBy;
};

/// The reports issued: appended (and audited), never edited or deleted (the database refuses both).
class ReportRepository
{
public:
    ReportRepository(const Connection &connection, QString actor);
    /// Stores `report` (its id, created_at and created_by are set); false with why.
    bool add(IssuedReport &report, QString *error) const;
    [[nodiscard]] std::vector<IssuedReport> forSession(qint64 sessionId, QString *error = nullptr) const;
    /// The issued reports whose SHA-256 is `sha256` (any session).
    [[nodiscard]] std::vector<IssuedReport> withHash(const QString &sha256, QString *error = nullptr) const;

private:
    [[nodiscard]] std::vector<IssuedReport> select(const QString &where, const QVariant &value, QString *error) const;
    QSqlDatabase m_db;
    QString m_actor;
};

} // namespace imulab::store
