// `report` as imulab-report runs it: the campaign's PDF drawn here (Widgets, QCustomPlot on the
// offscreen platform), recorded as issued; or --verify.
#include "cli/ReportRun.h"

#include "cli/StoreCli.h"
#include "platform/RuntimeDir.h"
#include "platform/Sha256.h"
#include "report/IssueReport.h"
#include "store/Database.h"
#include "store/ReportRepository.h"

#include <QApplication>
#include <QFile>

namespace imulab::cli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ReportCommand", s); }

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

} // namespace

int runReport(const QCommandLineParser &p, Messages &messages)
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

bool reportDrawsHere() { return true; }

std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv, bool drawing)
{
    if (!drawing)
        return std::make_unique<QCoreApplication>(argc, argv);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    platform::ensureRuntimeDir();
    static int none = 1; // QApplication keeps a reference to it
    return std::make_unique<QApplication>(none, argv);
}

int execReport(const QStringList &, QTextStream &err)
{
    err << tr("imulab-report: report is run here, not handed on") << '\n';
    return Failed;
}

} // namespace imulab::cli
