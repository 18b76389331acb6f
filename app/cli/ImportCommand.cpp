#include "cli/Commands.h"
#include "cli/StoreCli.h"
#include "store/Database.h"
#include "store/RecordingCsv.h"
#include "store/SessionTransfer.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QFile>

#include <cmath>
#include <cstdio>

namespace imulab::cli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ImportCommand", s); }

QString details()
{
    return tr("A CSV file becomes a new recording of the unit (created when the lab does not know the serial). Columns "
              "are found by name: t|time, acc_x|ax, acc_y|ay, acc_z|az, gyro_x|gx, gyro_y|gy, gyro_z|gz, temp, counter; "
              "units from a bracket after the name ('acc_x [g]', 'gyro_x (deg/s)') or from --*-unit, else SI. "
              "Time units s, ms, us; acceleration m/s^2, g, mg; rate rad/s, deg/s, deg/h. Without a time column give --rate.\n"
              "A session file (from 'imulab-cli export --session') adds its sessions, recordings and results; the unit is "
              "matched by serial.\n"
              "The last line on standard output is the id of the (last) recording created.\n\n"
              "Examples: imulab-cli import --unit AIS-0042 static.csv\n"
              "          imulab-cli import AIS-0042-campaign.imulab");
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOptions({{QStringLiteral("unit"), tr("Serial number of the unit a CSV recording belongs to."), tr("SERIAL")},
                  {QStringLiteral("rate"), tr("Sample rate in Hz (required without a time column)."), tr("HZ")},
                  {QStringLiteral("time-unit"), tr("Unit of the time column: s, ms, us."), tr("U")},
                  {QStringLiteral("acc-unit"), tr("Unit of the acceleration columns: m/s^2, g, mg."), tr("U")},
                  {QStringLiteral("gyro-unit"), tr("Unit of the angular-rate columns: rad/s, deg/s, deg/h."), tr("U")}});
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString file = p.positionalArguments().first();
    if (!QFile::exists(file))
        throw Failure{tr("%1: no such file").arg(file)};
    const bool session = store::SessionTransfer::isSessionFile(file);
    if (!session && !p.isSet(QStringLiteral("unit")))
        throw Failure::usage(tr("--unit SERIAL is required to import a CSV recording"));
    store::CsvImportOptions options;
    if (p.isSet(QStringLiteral("rate"))) {
        bool ok = false;
        const double rate = p.value(QStringLiteral("rate")).toDouble(&ok);
        if (!ok || !(rate > 0) || !std::isfinite(rate))
            throw Failure::usage(tr("--rate: '%1' is not a positive number").arg(p.value(QStringLiteral("rate"))));
        options.sampleRate = rate;
    }
    options.timeUnit = p.value(QStringLiteral("time-unit"));
    options.accelUnit = p.value(QStringLiteral("acc-unit"));
    options.gyroUnit = p.value(QStringLiteral("gyro-unit"));
    const struct
    {
        const char *option, *quantity, *known;
        QString value;
    } units[] = {{"time-unit", "t", "s, ms, us", options.timeUnit},
                 {"acc-unit", "acc", "m/s^2, g, mg", options.accelUnit},
                 {"gyro-unit", "gyro", "rad/s, deg/s, deg/h", options.gyroUnit}};
    for (const auto &u : units)
        if (p.isSet(QLatin1String(u.option)) && !store::isKnownCsvUnit(QLatin1String(u.quantity), u.value))
            throw Failure::usage(tr("--%1: '%2' is not %3").arg(QLatin1String(u.option), u.value, QLatin1String(u.known)));

    store::OpenOptions creating;
    creating.create = true;
    store::OpenReport opened;
    auto c = storecli::open(p, messages, creating, &opened);
    // A failed import leaves nothing: its one transaction rolls back, and a file it created goes.
    auto failed = [&](const QString &error) {
        if (opened.created) {
            const QString path = c->path();
            c.reset();
            store::removeDatabase(path);
        }
        return Failure{error};
    };
    auto created = [&] {
        if (opened.created)
            messages.say(tr("created new lab database %1").arg(c->path()));
    };
    QString error;
    if (session) {
        const auto reports = store::SessionTransfer::importSessions(*c, file, &error);
        if (!reports)
            throw failed(error);
        created();
        for (const auto &r : *reports) {
            messages.say(tr("session %1 with %2 recordings and %3 results").arg(r.sessionId).arg(r.recordingIds.size()).arg(r.results));
            for (qint64 id : r.recordingIds)
                std::printf("%lld\n", static_cast<long long>(id));
        }
        return Ok;
    }
    std::optional<qint64> id;
    bool ok = false;
    {
        store::Transaction tx(c->db());
        if (!tx.active()) {
            error = tx.error();
        } else if (const auto unit = store::UnitRepository(c->db(), store::defaultActor()).findOrAdd(p.value(QStringLiteral("unit")), &error)) {
            id = store::importRecordingCsv(*c, unit->id, file, options, &error);
            ok = id && tx.commit(&error);
        }
    } // rolled back here unless committed
    if (!ok)
        throw failed(error);
    created();
    std::printf("%lld\n", static_cast<long long>(*id));
    return Ok;
}

} // namespace

/// `imulab-cli import`: a CSV recording or a session file into the lab database.
std::unique_ptr<Command> importCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("import"), tr("Import a CSV recording or a session file"),
                       tr("--unit SERIAL FILE.csv [--rate HZ] [--time-unit U] [--acc-unit U] [--gyro-unit U] [--db FILE] | "
                          "SESSION-FILE [--db FILE]"),
                       {{QStringLiteral("FILE"), {}, tr("give one file to import")}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
