#include "report/IssueReport.h"

#include "imulab/version.h"
#include "platform/OutputFile.h"
#include "platform/Sha256.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace imulab::report {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::report::IssueReport", s); }
} // namespace

QString paperName(Paper paper) { return paper == Paper::Letter ? QStringLiteral("letter") : QStringLiteral("a4"); }

std::optional<store::IssuedReport> issueCampaignReport(const store::Connection &db, qint64 sessionId, const CampaignReportOptions &options,
                                                       Paper paper, const QString &path, QString *error, bool *written)
{
    if (written)
        *written = false;
    const auto doc = campaignReport(db, sessionId, options, error);
    if (!doc)
        return std::nullopt;
    const auto pdf = renderPdf(*doc, paper, error);
    if (!pdf)
        return std::nullopt;
    if (!platform::OutputFile::writeAll(path, pdf->pdf, error))
        return std::nullopt;
    if (written)
        *written = true;
    store::IssuedReport r;
    r.sessionId = sessionId;
    r.sha256 = QString::fromLatin1(platform::sha256(pdf->pdf).toHex());
    r.bytes = pdf->pdf.size();
    r.pages = pdf->pages;
    r.paper = paperName(paper);
    r.fileName = QFileInfo(path).absoluteFilePath();
    r.softwareVersion = QLatin1String(kVersion);
    QString why;
    if (!store::ReportRepository(db, options.preparedBy).add(r, &why)) {
        if (error)
            *error = tr("%1 was written, but it could not be recorded as issued: %2").arg(path, why);
        return std::nullopt;
    }
    return r;
}

} // namespace imulab::report
