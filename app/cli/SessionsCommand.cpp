#include "cli/SessionsCommand.h"

#include "cli/StoreCli.h"
#include "store/Keywords.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SessionsCommand", s); }
} // namespace

QString SessionsCommand::summary() const { return tr("List test sessions and their steps"); }
QString SessionsCommand::synopsis() const { return tr("[--db FILE] [--unit SERIAL] [--status S] [--format csv|json]"); }
QString SessionsCommand::details() const
{
    return tr("Columns: id, unit, operator, procedure, status, start, end, steps (CSV: kind:status;... in order; "
              "JSON: an array of step objects).\n"
              "Statuses: planned, running, complete, aborted.\n\n"
              "Example: imulab-cli sessions --unit AIS-0042 --status running");
}

void SessionsCommand::addOptions(QCommandLineParser &p) const
{
    storecli::addDatabaseOption(p);
    storecli::addFormatOption(p);
    p.addOption({QStringLiteral("unit"), tr("Only sessions of the unit with this serial."), tr("SERIAL")});
    p.addOption({QStringLiteral("status"), tr("Only sessions in this status."), tr("S")});
}

int SessionsCommand::run(const QCommandLineParser &p, QTextStream &err) const
{
    if (!p.positionalArguments().isEmpty())
        throw UsageError{tr("unexpected argument '%1'").arg(p.positionalArguments().first())};
    const QString format = storecli::format(p);
    store::SessionFilter filter;
    if (const QString status = p.value(QStringLiteral("status")); !status.isEmpty()) {
        filter.status = store::fromKeyword<store::SessionStatus>(status);
        if (!filter.status)
            throw UsageError{tr("--status: '%1' is not planned, running, complete or aborted").arg(status)};
    }
    auto c = storecli::open(p, name(), err);
    if (!c)
        return Failed;
    store::UnitRepository units(*c, store::defaultActor());
    if (p.isSet(QStringLiteral("unit"))) {
        const auto u = units.bySerial(p.value(QStringLiteral("unit")));
        if (!u) {
            err << tr("imulab-cli sessions: no unit with serial '%1'").arg(p.value(QStringLiteral("unit"))) << '\n';
            return Failed;
        }
        filter.unitId = u->id;
    }
    QString error;
    const auto sessions = store::SessionRepository(*c, store::defaultActor()).list(filter, &error);
    if (!error.isEmpty()) {
        err << QStringLiteral("imulab-cli sessions: %1").arg(error) << '\n';
        return Failed;
    }
    std::vector<QJsonObject> rows;
    for (const auto &s : sessions) {
        const auto u = units.byId(s.unitId);
        QJsonObject o{{"id", s.id}, {"unit", u ? u->serial : QString()}, {"operator", s.operatorName},
                      {"procedure", s.procedure}, {"status", store::keyword(s.status)}, {"start", s.startedAt},
                      {"end", s.endedAt}};
        QJsonArray steps;
        QStringList compact;
        for (const auto &st : s.steps) {
            steps.append(QJsonObject{{"id", st.id}, {"position", st.position}, {"kind", store::keyword(st.kind)},
                                     {"status", store::keyword(st.status)}, {"start", st.startedAt}, {"end", st.endedAt}});
            compact << store::keyword(st.kind) + QLatin1Char(':') + store::keyword(st.status);
        }
        o.insert(QStringLiteral("steps"), format == QLatin1String("json") ? QJsonValue(steps) : QJsonValue(compact.join(QLatin1Char(';'))));
        rows.push_back(o);
    }
    storecli::printRows(format, {"id", "unit", "operator", "procedure", "status", "start", "end", "steps"}, rows);
    return Ok;
}

} // namespace imulab::cli
