#pragma once

#include "report/CampaignReport.h"
#include "report/PdfReport.h"
#include "store/ReportRepository.h"

#include <optional>

namespace imulab::report {

/// Makes the campaign's report, writes it to `path` (platform::OutputFile: whole or not at all,
/// never onto the lab database) and records it as issued with its SHA-256. nullopt with why; when
/// the file was written but could not be recorded, `*written` says so.
std::optional<store::IssuedReport> issueCampaignReport(const store::Connection &db, qint64 sessionId, const CampaignReportOptions &options,
                                                       Paper paper, const QString &path, QString *error, bool *written = nullptr);

/// "a4", "letter".
QString paperName(Paper paper);

} // namespace imulab::report
