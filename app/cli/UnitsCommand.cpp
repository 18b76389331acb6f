#include "cli/UnitsCommand.h"

#include "cli/StoreCli.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::UnitsCommand", s); }
} // namespace

QString UnitsCommand::summary() const { return tr("List the units under test"); }
QString UnitsCommand::synopsis() const { return tr("[--db FILE] [--serial TEXT] [--format csv|json]"); }
QString UnitsCommand::details() const
{
    return tr("Columns: id, serial, model, manufacturer, accel_range (m/s²), gyro_range (rad/s), notes, created, updated.\n"
              "--serial keeps the units whose serial number contains TEXT.\n\n"
              "Example: imulab-cli units --format json");
}

void UnitsCommand::addOptions(QCommandLineParser &p) const
{
    storecli::addDatabaseOption(p);
    storecli::addFormatOption(p);
    p.addOption({QStringLiteral("serial"), tr("Only units whose serial contains TEXT."), tr("TEXT")});
}

int UnitsCommand::run(const QCommandLineParser &p, QTextStream &err) const
{
    if (!p.positionalArguments().isEmpty())
        throw UsageError{tr("unexpected argument '%1'").arg(p.positionalArguments().first())};
    const QString format = storecli::format(p);
    auto c = storecli::open(p, name(), err);
    if (!c)
        return Failed;
    QString error;
    const auto units = store::UnitRepository(*c, store::defaultActor()).all(&error);
    if (!error.isEmpty()) {
        err << QStringLiteral("imulab-cli units: %1").arg(error) << '\n';
        return Failed;
    }
    std::vector<QJsonObject> rows;
    for (const auto &u : units) {
        if (p.isSet(QStringLiteral("serial")) && !u.serial.contains(p.value(QStringLiteral("serial")), Qt::CaseInsensitive))
            continue;
        QJsonObject o{{"id", u.id}, {"serial", u.serial}, {"model", u.model}, {"manufacturer", u.manufacturer},
                      {"notes", u.notes}, {"created", u.createdAt}, {"updated", u.updatedAt}};
        o.insert(QStringLiteral("accel_range"), u.accelRange ? QJsonValue(*u.accelRange) : QJsonValue());
        o.insert(QStringLiteral("gyro_range"), u.gyroRange ? QJsonValue(*u.gyroRange) : QJsonValue());
        rows.push_back(o);
    }
    storecli::printRows(format, {"id", "serial", "model", "manufacturer", "accel_range", "gyro_range", "notes", "created", "updated"},
                        rows);
    return Ok;
}

} // namespace imulab::cli
