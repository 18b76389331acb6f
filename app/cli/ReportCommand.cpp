#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/ReportRun.h"
#include "cli/StoreCli.h"

#include <QCoreApplication>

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

} // namespace

/// `imulab-cli report`: a campaign's PDF report, recorded as issued.
std::unique_ptr<Command> reportCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("report"), tr("A campaign as a PDF report with its evidence, recorded as issued"),
                       tr("--session ID -o FILE.pdf [--paper a4|letter] [--lab NAME] [--bench NAME] [--operator NAME] [--db FILE] | "
                          "--verify FILE.pdf")},
        Command::Parts{details, addOptions, runReport});
}

} // namespace imulab::cli
