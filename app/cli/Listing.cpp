#include "cli/Listing.h"

#include <QCoreApplication>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::Listing", s); }
} // namespace

QString columnsLine(const std::vector<std::pair<QString, QString>> &namesAndNotes)
{
    QStringList named;
    for (const auto &[name, note] : namesAndNotes)
        named << (note.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, note));
    return tr("Columns: %1.").arg(named.join(QStringLiteral(", ")));
}

std::optional<qint64> unitOption(const QCommandLineParser &p, const store::UnitRepository &units)
{
    if (!p.isSet(QStringLiteral("unit")))
        return std::nullopt;
    const auto u = units.bySerial(p.value(QStringLiteral("unit")));
    if (!u)
        throw Failure{tr("no unit with serial '%1'").arg(p.value(QStringLiteral("unit")))};
    return u->id;
}

} // namespace imulab::cli
