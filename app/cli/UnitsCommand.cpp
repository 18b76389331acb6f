#include "cli/Commands.h"
#include "cli/Listing.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>

#include <algorithm>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::UnitsCommand", s); }

std::vector<store::Unit> list(const QCommandLineParser &p, const Messages &messages)
{
    const auto c = storecli::open(p, messages);
    QString error;
    auto units = store::UnitRepository(*c, store::defaultActor()).all(&error);
    if (!error.isEmpty())
        throw Failure{error};
    if (p.isSet(QStringLiteral("serial"))) {
        const QString part = p.value(QStringLiteral("serial"));
        units.erase(std::remove_if(units.begin(), units.end(),
                                   [&](const store::Unit &u) { return !u.serial.contains(part, Qt::CaseInsensitive); }),
                    units.end());
    }
    return units;
}
} // namespace

/// `imulab-cli units`: the units under test, as CSV or JSON.
std::unique_ptr<Command> unitsCommand()
{
    using U = store::Unit;
    return listing<U>({QStringLiteral("units"), tr("List the units under test"), tr("[--db FILE] [--serial TEXT] [--format csv|json]")},
                      {{{"id", {}, &U::id},
                        {"serial", {}, &U::serial},
                        {"model", {}, &U::model},
                        {"manufacturer", {}, &U::manufacturer},
                        {"accel_range", QStringLiteral("m/s²"), &U::accelRange},
                        {"gyro_range", QStringLiteral("rad/s"), &U::gyroRange},
                        {"notes", {}, &U::notes},
                        {"created", {}, &U::createdAt},
                        {"updated", {}, &U::updatedAt}},
                       tr("--serial keeps the units whose serial number contains TEXT.\n\n"
                          "Example: imulab-cli units --format json"),
                       [](QCommandLineParser &p) {
                           p.addOption({QStringLiteral("serial"), tr("Only units whose serial contains TEXT."), tr("TEXT")});
                       },
                       list});
}

} // namespace imulab::cli
