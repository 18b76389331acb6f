#pragma once

#include "report/ReportDocument.h"

#include <QDateTime>
#include <QString>

#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::report {

struct CampaignReportOptions
{
    QString lab;        ///< the test lab, for the title page ("—" when not given)
    QString bench;
    QString preparedBy; ///< who makes the report
    QDateTime madeAt = QDateTime::currentDateTimeUtc();
};

/// The campaign as a report a reviewer signs: title page with the verdict, the procedure's steps,
/// the static calibrations and Table 6, the Allan deviations before and after, the vibration
/// schedule as run, the signal tests, the criteria, and an evidence appendix (every recording and
/// result with its hash, and the imulab-cli commands that give each number again). Everything comes
/// from what the campaign stored; a step that has not run is said to be missing, not an error.
/// nullopt with why only when the campaign cannot be read.
std::optional<ReportDocument> campaignReport(const store::Connection &db, qint64 sessionId, const CampaignReportOptions &options,
                                             QString *error);

} // namespace imulab::report
