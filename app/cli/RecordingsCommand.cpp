#include "cli/Commands.h"
#include "cli/Listing.h"
#include "cli/Options.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"

#include <QCoreApplication>

#include <cmath>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::RecordingsCommand", s); }

using Row = OfUnit<store::Recording>;

QJsonValue duration(const Row &r)
{
    if (r.sampleCount <= 0 || !r.tFirst || !r.tLast)
        return 0.0;
    // A difference of sample times carries binary noise (2.9699999999999998): to the microsecond.
    return std::round((*r.tLast - *r.tFirst + 1.0 / r.sampleRate) * 1e6) / 1e6;
}

QJsonValue channels(const Row &r)
{
    return r.channelList().remove(QLatin1Char(' ')).replace(QLatin1Char(','), QLatin1Char(' '));
}

std::vector<Row> list(const QCommandLineParser &p, const Messages &messages)
{
    store::RecordingFilter filter;
    if (!p.value(QStringLiteral("status")).isEmpty())
        filter.status = store::fromKeyword<store::RecordingStatus>(
            choiceOption(p, QStringLiteral("status"), store::keywords<store::RecordingStatus>()));
    if (p.isSet(QStringLiteral("session")))
        filter.sessionId = storecli::idOption(p, QStringLiteral("session"));
    return listOfUnits<store::RecordingRepository>(p, messages, filter);
}
} // namespace

/// `imulab-cli recordings`: recordings with their rate, samples and status, as CSV or JSON.
std::unique_ptr<Command> recordingsCommand()
{
    return listing<Row>(
        {QStringLiteral("recordings"), tr("List recordings: unit, start, rate, samples, status"),
         tr("[--db FILE] [--unit SERIAL] [--session ID] [--status S] [--format csv|json]")},
        {{{"id", {}, &Row::id},
          {"unit", {}, &Row::unit},
          {"session", {}, &Row::sessionId},
          {"step", {}, &Row::stepId},
          {"start", {}, &Row::startedAt},
          {"end", {}, &Row::endedAt},
          {"rate", QStringLiteral("Hz"), &Row::sampleRate},
          {"samples", {}, &Row::sampleCount},
          {"duration", QStringLiteral("s"), duration},
          {"status", {}, &Row::status},
          {"source", {}, &Row::sourceKind},
          {"missing_samples", {}, [](const Row &r) { return QJsonValue(qint64(r.counters.missingSamples)); }},
          {"gaps", {}, [](const Row &r) { return QJsonValue(qint64(r.counters.gaps)); }},
          {"content_hash", {}, &Row::contentHash},
          {"channels", tr("the ones stored, space-separated: acc_x acc_y acc_z for an accelerometer-only unit"), channels}},
         tr("Statuses: recording (being written), complete, interrupted (cut short; the stored samples are usable).\n\n"
            "Example: imulab-cli recordings --unit AIS-0042 --format json"),
         [](QCommandLineParser &p) {
             p.addOption({QStringLiteral("unit"), tr("Only recordings of the unit with this serial."), tr("SERIAL")});
             p.addOption({QStringLiteral("session"), tr("Only recordings of this session."), tr("ID")});
             p.addOption({QStringLiteral("status"), tr("Only recordings in this status."), tr("S")});
         },
         list});
}

} // namespace imulab::cli
