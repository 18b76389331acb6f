#include "cli/Commands.h"
#include "cli/StoreCli.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/Schema.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::DbCommand", s); }

QString sayAnAction() { return tr("say info, check or migrate"); }

QString details()
{
    return tr("info     schema version, size on disk, rows per table (the file is not changed)\n"
              "check    PRAGMA integrity_check and foreign_key_check, then every recording's chunks against "
              "their digests and content hash; exit 1 when anything is wrong\n"
              "migrate  bring an older file to this version's schema (schema %1), after a backup copy "
              "next to it (FILE.vN-DATE.bak); a file from a newer imulab is refused\n\n"
              "Example: imulab-cli db check --db lab.sqlite")
        .arg(store::currentSchemaVersion());
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    storecli::addFormatOption(p);
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString action = p.positionalArguments().first();
    if (!QStringList{"info", "check", "migrate"}.contains(action))
        throw Failure::usage(sayAnAction());
    const auto format = storecli::format(p);
    messages.speakAs(QStringLiteral("db ") + action); // what follows is the action's
    store::OpenOptions o;
    o.create = false;
    o.migrate = action == QLatin1String("migrate");
    o.recover = action == QLatin1String("migrate"); // info and check only look
    store::OpenReport report;
    QString error;
    auto c = store::Connection::open(storecli::databasePath(p), o, &error, &report);
    if (!c)
        throw Failure{error};
    const QString path = c->path();

    if (action == QLatin1String("migrate")) {
        storecli::printRows(format, {"path", "version_before", "version_after", "backup"},
                            {QJsonObject{{"path", path},
                                         {"version_before", report.versionBefore},
                                         {"version_after", report.versionAfter},
                                         {"backup", report.backupPath}}});
        // An empty file is refused by Connection::open (only recording and importing create a lab).
        messages.say(report.versionBefore == report.versionAfter
                         ? tr("%1 is already at schema version %2").arg(path).arg(report.versionAfter)
                         : tr("%1 migrated from schema version %2 to %3; the old file is kept as %4")
                               .arg(path).arg(report.versionBefore).arg(report.versionAfter).arg(report.backupPath));
        return Ok;
    }

    if (action == QLatin1String("info")) {
        QJsonObject info{{"path", QFileInfo(path).absoluteFilePath()},
                         {"schema_version", c->schemaVersion()},
                         {"supported_version", store::currentSchemaVersion()},
                         {"bytes", c->sizeOnDisk()}};
        for (const auto &[table, rows] : c->rowCounts())
            info.insert(table, rows);
        store::RecordingFilter writing;
        writing.status = store::RecordingStatus::Recording;
        QString openError;
        const auto open = store::RecordingRepository(*c, store::defaultActor()).ids(writing, &openError);
        info.insert(QStringLiteral("recordings_open"), openError.isEmpty() ? qint64(open.size()) : qint64(-1));
        std::vector<QJsonObject> rows;
        if (format == storecli::Format::Json) {
            rows.push_back(info);
            storecli::printRows(format, {}, rows);
        } else {
            for (auto it = info.begin(); it != info.end(); ++it)
                rows.push_back({{"key", it.key()}, {"value", it.value()}});
            storecli::printRows(format, {"key", "value"}, rows);
        }
        return Ok;
    }

    // check
    std::vector<QJsonObject> problems;
    const QString integrity = c->integrityCheck();
    if (integrity != QLatin1String("ok"))
        for (const auto &line : integrity.split(QLatin1Char('\n')))
            problems.push_back({{"what", "integrity"}, {"detail", line}});
    if (const auto dangling = c->danglingReferences(nullptr))
        for (const auto &d : *dangling)
            problems.push_back({{"what", "foreign_key"},
                                {"detail", tr("%1 row %2 refers to a missing %3 row").arg(d.table).arg(d.row).arg(d.parent)}});
    qint64 recordings = 0;
    for (const qint64 id : store::RecordingRepository(*c, store::defaultActor()).ids({})) {
        ++recordings;
        QString e;
        if (!store::RecordingReader(*c).verify(id, &e))
            problems.push_back({{"what", "recording"}, {"detail", e}});
    }
    if (problems.empty()) {
        storecli::printRows(format, {"what", "detail"},
                            {QJsonObject{{"what", "ok"}, {"detail", tr("integrity ok, foreign keys ok, %1 recordings verified").arg(recordings)}}});
        return Ok;
    }
    storecli::printRows(format, {"what", "detail"}, problems);
    throw Failure{tr("%1: %2 problems, the first: %3")
                      .arg(path).arg(problems.size()).arg(problems.front().value(QStringLiteral("detail")).toString())};
}

} // namespace

/// `imulab-cli db info|check|migrate`: the lab database's schema version, counts, size and integrity.
std::unique_ptr<Command> dbCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("db"), tr("Lab database: info, check or migrate"),
                       tr("info|check|migrate [--db FILE] [--format csv|json]"), {{QStringLiteral("ACTION"), {}, sayAnAction()}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
