#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"
#include "platform/Sha256.h"
#include "report/IssueReport.h"
#include "store/Database.h"
#include "store/ReportRepository.h"

#include <QCoreApplication>
#include <QFile>

namespace imulab::cli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ReportCommand", s); }

QString details()
{
    return tr("The campaign as a PDF a reviewer signs: title page with the unit and the verdict, the procedure's steps, the "
              "static calibrations and Table 6, the Allan deviations before and after (vector plots with their confidence bands "
              "and regions), the vibration schedule as run with every interruption, the signal tests, the criteria, and an "
              "evidence appendix (every recording and result with its SHA-256, and the imulab-cli command that gives each number "
              "again). Everything comes from what the campaign stored; a step that has not run is named as missing.\n\n"
              "The report is recorded with the session (its SHA-256, when, by whom): --verify FILE.pdf says whether a file is "
              "a report that was issued, and of which session. Plots are drawn on Qt's offscreen platform: no display is needed.\n\n"
              "Example: imulab-cli report --session 3 -o AIS-0042.pdf --lab \"Vibration lab\" --bench B2");
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOptions({{QStringLiteral("session"), tr("The campaign to report."), tr("ID")},
                  {QStringLiteral("paper"), tr("a4 (default) or letter."), tr("SIZE")},
                  {QStringLiteral("lab"), tr("The test lab, for the title page."), tr("NAME")},
                  {QStringLiteral("bench"), tr("The bench, for the title page."), tr("NAME")},
                  {QStringLiteral("operator"), tr("Who makes the report (default: the login name)."), tr("NAME")},
                  {QStringLiteral("verify"), tr("Say whether FILE is a report issued from this lab database."), tr("FILE")},
                  outputOption()});
}

int verify(const QCommandLineParser &p, const Messages &messages)
{
    const QString path = p.value(QStringLiteral("verify"));
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw Failure{tr("%1: cannot read: %2").arg(path, f.errorString())};
    const QString hash = QString::fromLatin1(platform::sha256(f.readAll()).toHex());
    const auto db = storecli::open(p, messages);
    QString error;
    const auto issued = store::ReportRepository(*db, store::defaultActor()).withHash(hash, &error);
    if (!error.isEmpty())
        throw Failure{error};
    if (issued.empty())
        throw Failure{tr("%1 (SHA-256 %2) is not a report issued from %3").arg(path, hash, db->path())};
    for (const auto &r : issued)
        messages.say(tr("%1 is report %2 of session %3, made %4 by %5 (%6 pages, imulab %7)")
                         .arg(path)
                         .arg(r.id)
                         .arg(r.sessionId)
                         .arg(r.createdAt, r.createdBy)
                         .arg(r.pages)
                         .arg(r.softwareVersion));
    return Ok;
}

int run(const QCommandLineParser &p, Messages &messages)
{
    if (p.isSet(QStringLiteral("verify")))
        return verify(p, messages);
    if (!p.isSet(QStringLiteral("session")))
        throw Failure::usage(tr("say which campaign: --session ID"));
    const QString output = p.value(QStringLiteral("output"));
    if (output.isEmpty() || output == QLatin1String("-"))
        throw Failure::usage(tr("say where the PDF goes: -o FILE.pdf"));
    const auto paper = report::parsePaper(p.isSet(QStringLiteral("paper")) ? p.value(QStringLiteral("paper")) : QStringLiteral("a4"));
    if (!paper)
        throw Failure::usage(tr("--paper: a4 or letter, not '%1'").arg(p.value(QStringLiteral("paper"))));
    const qint64 session = storecli::idOption(p, QStringLiteral("session"));
    const auto db = storecli::open(p, messages);
    report::CampaignReportOptions options;
    options.lab = p.value(QStringLiteral("lab"));
    options.bench = p.value(QStringLiteral("bench"));
    options.preparedBy = p.isSet(QStringLiteral("operator")) ? p.value(QStringLiteral("operator")) : store::defaultActor();
    QString error;
    const auto issued = report::issueCampaignReport(*db, session, options, *paper, output, &error);
    if (!issued)
        throw Failure{error};
    messages.say(tr("%1: %2 pages, SHA-256 %3; recorded as report %4 of session %5")
                     .arg(output)
                     .arg(issued->pages)
                     .arg(issued->sha256)
                     .arg(issued->id)
                     .arg(session));
    return Ok;
}

} // namespace

/// `imulab-cli report`: a campaign's PDF report, recorded as issued.
std::unique_ptr<Command> reportCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("report"), tr("A campaign as a PDF report with its evidence, recorded as issued"),
                       tr("--session ID -o FILE.pdf [--paper a4|letter] [--lab NAME] [--bench NAME] [--operator NAME] [--db FILE] | "
                          "--verify FILE.pdf")},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
