#pragma once

#include "procedure/vibration/Schedule.h"

#include <QByteArray>
#include <QStringList>

#include <vector>

/// A shaker controller's log as the lab exports it: CSV, one event per row, read onto the same events
/// an operator logs (docs/vibration.md, "Importing a controller's log").
///
///     utc,event,section,level_db,reason,text
///     2026-12-21T08:00:00Z,start,x functional-1,0,,
///     2026-12-21T08:12:30Z,abort,x,,control-loss,accelerometer cable
///
/// The header names the columns (any order; `axis` may stand for `section`, `operator` is optional).
/// `section` is "AXIS SECTION" (x functional-1, y endurance, …) or an axis alone, which means that
/// axis's open run, else its first section not yet complete. Times without an offset are UTC (the
/// column's name). Lines starting with # and empty lines are skipped; fields may be quoted ("a, b").
namespace imulab::procedure::vibration {

struct EventLogImport
{
    std::vector<Event> events; ///< in file order, each checked against the schedule after the ones before it
    QStringList errors;        ///< "line N: why"; the file is refused as a whole when there is any
};

/// Reads `csv` against `plan` and the events already logged; `operatorName` for rows without one.
EventLogImport readEventLog(const QByteArray &csv, const Plan &plan, const std::vector<Event> &logged, const QString &operatorName);

} // namespace imulab::procedure::vibration
