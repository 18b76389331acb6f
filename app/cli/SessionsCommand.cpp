#include "cli/Commands.h"
#include "cli/Listing.h"
#include "cli/Options.h"
#include "store/Keywords.h"
#include "store/SessionRepository.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SessionsCommand", s); }

using Row = OfUnit<store::Session>;

/// CSV: kind:status;... in order; JSON: an array of step objects.
QJsonValue steps(const Row &s, storecli::Format format)
{
    QJsonArray steps;
    QStringList compact;
    for (const auto &st : s.steps) {
        steps.append(QJsonObject{{"id", st.id}, {"position", st.position}, {"kind", store::keyword(st.kind)},
                                 {"status", store::keyword(st.status)}, {"start", st.startedAt}, {"end", st.endedAt}});
        compact << store::keyword(st.kind) + QLatin1Char(':') + store::keyword(st.status);
    }
    return format == storecli::Format::Json ? QJsonValue(steps) : QJsonValue(compact.join(QLatin1Char(';')));
}

std::vector<Row> list(const QCommandLineParser &p, const Messages &messages)
{
    store::SessionFilter filter;
    if (!p.value(QStringLiteral("status")).isEmpty())
        filter.status = store::fromKeyword<store::SessionStatus>(
            choiceOption(p, QStringLiteral("status"), store::keywords<store::SessionStatus>()));
    return listOfUnits<store::SessionRepository>(p, messages, filter);
}
} // namespace

/// `imulab-cli sessions`: test sessions with their steps, as CSV or JSON.
std::unique_ptr<Command> sessionsCommand()
{
    return listing<Row>({QStringLiteral("sessions"), tr("List test sessions and their steps"),
                         tr("[--db FILE] [--unit SERIAL] [--status S] [--format csv|json]")},
                        {{{"id", {}, &Row::id},
                          {"unit", {}, &Row::unit},
                          {"operator", {}, &Row::operatorName},
                          {"procedure", {}, &Row::procedure},
                          {"status", {}, &Row::status},
                          {"start", {}, &Row::startedAt},
                          {"end", {}, &Row::endedAt},
                          {"steps", tr("CSV: kind:status;... in order; JSON: an array of step objects"), steps}},
                         tr("Statuses: planned, running, complete, aborted.\n\n"
                            "Example: imulab-cli sessions --unit AIS-0042 --status running"),
                         [](QCommandLineParser &p) {
                             p.addOption({QStringLiteral("unit"), tr("Only sessions of the unit with this serial."), tr("SERIAL")});
                             p.addOption({QStringLiteral("status"), tr("Only sessions in this status."), tr("S")});
                         },
                         list});
}

} // namespace imulab::cli
