#pragma once

#include "cli/Command.h"

namespace imulab::cli {

/// `vibration event`, `vibration import` and `vibration status`: the vibration step's log of what happened at the
/// shaker, and the schedule it makes (procedure/vibration/Tracker).
void addScheduleOptions(QCommandLineParser &p);
int runScheduleEvent(const QCommandLineParser &p, const Messages &messages);
int runScheduleImport(const QCommandLineParser &p, const Messages &messages);
int runScheduleStatus(const QCommandLineParser &p, const Messages &messages);
/// The lines of `vibration help` about them.
QString scheduleDetails();

} // namespace imulab::cli
