#include "cli/Commands.h"
#include "cli/StoreCli.h"
#include "store/RecordingCsv.h"
#include "store/SessionTransfer.h"

#include <QCoreApplication>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ExportCommand", s); }

QString details()
{
    return tr("--recording writes RFC 4180 CSV (CRLF, C locale), the simulate columns with units in the one header line:\n"
              "  t [s],acc_x [m/s^2],acc_y [m/s^2],acc_z [m/s^2],gyro_x [rad/s],gyro_y [rad/s],gyro_z [rad/s][,temp [degC]],counter\n"
              "every value in the shortest form that reads back to the same double, so an import gives the same bits.\n"
              "--session writes the session's unit, steps, recordings (raw, with their content hashes), segments and "
              "results into a new standalone lab database file, for 'imulab-cli import' in another lab.\n\n"
              "Examples: imulab-cli export --recording 12 -o static_12h.csv\n"
              "          imulab-cli export --session 3 -o AIS-0042-campaign.imulab");
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOptions({{QStringLiteral("recording"), tr("The recording to write as CSV."), tr("ID")},
                  {QStringLiteral("session"), tr("The session to write as a standalone lab file."), tr("ID")},
                  {{QStringLiteral("o"), QStringLiteral("output")}, tr("The file to write ('-': standard output, for --recording)."), tr("FILE")}});
}

int run(const QCommandLineParser &p, Messages &messages)
{
    if (p.isSet(QStringLiteral("recording")) == p.isSet(QStringLiteral("session")))
        throw Failure::usage(tr("give one of --recording ID or --session ID"));
    const QString out = p.value(QStringLiteral("output"));
    if (out.isEmpty())
        throw Failure::usage(tr("-o FILE is required"));
    const bool recording = p.isSet(QStringLiteral("recording"));
    if (!recording && out == QLatin1String("-"))
        throw Failure::usage(tr("a session export is a lab database file: -o FILE, not standard output"));
    const qint64 id = storecli::idOption(p, recording ? QStringLiteral("recording") : QStringLiteral("session"));
    auto c = storecli::open(p, messages);
    QString error;
    if (recording) {
        if (!store::exportRecordingCsv(*c, id, out, &error))
            throw Failure{error};
        messages.say(tr("recording %1 written to %2").arg(id).arg(out == QLatin1String("-") ? tr("standard output") : out));
        return Ok;
    }
    const auto report = store::SessionTransfer::exportSession(*c, id, out, &error);
    if (!report)
        throw Failure{error};
    messages.say(tr("session %1 with %2 recordings and %3 results written to %4")
                     .arg(id).arg(report->recordingIds.size()).arg(report->results).arg(out));
    return Ok;
}

} // namespace

/// `imulab-cli export`: a recording as CSV, or a whole session as a standalone lab file.
std::unique_ptr<Command> exportCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("export"), tr("Export a recording as CSV, or a session as a standalone file"),
                       tr("(--recording ID | --session ID) -o FILE [--db FILE]")},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
