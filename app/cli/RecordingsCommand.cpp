#include "cli/RecordingsCommand.h"

#include "cli/StoreCli.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>

#include <cmath>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::RecordingsCommand", s); }
} // namespace

QString RecordingsCommand::summary() const { return tr("List recordings: unit, start, rate, samples, status"); }
QString RecordingsCommand::synopsis() const
{
    return tr("[--db FILE] [--unit SERIAL] [--session ID] [--status S] [--format csv|json]");
}
QString RecordingsCommand::details() const
{
    return tr("Columns: id, unit, session, step, start, end, rate (Hz), samples, duration (s), status, source, "
              "missing_samples, gaps, content_hash, channels (the ones stored, space-separated: acc_x acc_y acc_z "
              "for an accelerometer-only unit).\n"
              "Statuses: recording (being written), complete, interrupted (cut short; the stored samples are usable).\n\n"
              "Example: imulab-cli recordings --unit AIS-0042 --format json");
}

void RecordingsCommand::addOptions(QCommandLineParser &p) const
{
    storecli::addDatabaseOption(p);
    storecli::addFormatOption(p);
    p.addOption({QStringLiteral("unit"), tr("Only recordings of the unit with this serial."), tr("SERIAL")});
    p.addOption({QStringLiteral("session"), tr("Only recordings of this session."), tr("ID")});
    p.addOption({QStringLiteral("status"), tr("Only recordings in this status."), tr("S")});
}

int RecordingsCommand::run(const QCommandLineParser &p, QTextStream &err) const
{
    if (!p.positionalArguments().isEmpty())
        throw UsageError{tr("unexpected argument '%1'").arg(p.positionalArguments().first())};
    const QString format = storecli::format(p);
    store::RecordingFilter filter;
    if (const QString status = p.value(QStringLiteral("status")); !status.isEmpty()) {
        filter.status = store::fromKeyword<store::RecordingStatus>(status);
        if (!filter.status)
            throw UsageError{tr("--status: '%1' is not recording, complete or interrupted").arg(status)};
    }
    if (p.isSet(QStringLiteral("session")))
        filter.sessionId = storecli::idOption(p, QStringLiteral("session"));
    auto c = storecli::open(p, name(), err);
    if (!c)
        return Failed;
    store::UnitRepository units(*c, store::defaultActor());
    if (p.isSet(QStringLiteral("unit"))) {
        const auto u = units.bySerial(p.value(QStringLiteral("unit")));
        if (!u) {
            err << tr("imulab-cli recordings: no unit with serial '%1'").arg(p.value(QStringLiteral("unit"))) << '\n';
            return Failed;
        }
        filter.unitId = u->id;
    }
    QString error;
    const auto list = store::RecordingRepository(*c, store::defaultActor()).list(filter, &error);
    if (!error.isEmpty()) {
        err << QStringLiteral("imulab-cli recordings: %1").arg(error) << '\n';
        return Failed;
    }
    std::vector<QJsonObject> rows;
    for (const auto &r : list) {
        const auto u = units.byId(r.unitId);
        // A difference of sample times carries binary noise (2.9699999999999998): to the microsecond.
        const double duration =
            r.tFirst && r.tLast ? std::round((*r.tLast - *r.tFirst + 1.0 / r.sampleRate) * 1e6) / 1e6 : 0.0;
        rows.push_back({{"id", r.id},
                        {"unit", u ? u->serial : QString()},
                        {"session", r.sessionId ? QJsonValue(*r.sessionId) : QJsonValue()},
                        {"step", r.stepId ? QJsonValue(*r.stepId) : QJsonValue()},
                        {"start", r.startedAt},
                        {"end", r.endedAt},
                        {"rate", r.sampleRate},
                        {"channels", r.channelList().remove(QLatin1Char(' ')).replace(QLatin1Char(','), QLatin1Char(' '))},
                        {"samples", r.sampleCount},
                        {"duration", r.sampleCount > 0 ? duration : 0.0},
                        {"status", store::keyword(r.status)},
                        {"source", store::keyword(r.sourceKind)},
                        {"missing_samples", r.counters.missingSamples},
                        {"gaps", r.counters.gaps},
                        {"content_hash", r.contentHash}});
    }
    storecli::printRows(format, {"id", "unit", "session", "step", "start", "end", "rate", "samples", "duration", "status",
                                 "source", "missing_samples", "gaps", "content_hash", "channels"},
                        rows);
    return Ok;
}

} // namespace imulab::cli
