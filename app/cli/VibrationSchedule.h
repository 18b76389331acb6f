#pragma once

#include "analysis/vibration/Profile.h"
#include "cli/Command.h"

#include <optional>
#include <vector>

namespace imulab::cli {

/// `vibration event`, `vibration import` and `vibration status`: the vibration step's log of what happened at the
/// shaker, and the schedule it makes (procedure/vibration/Tracker).
void addScheduleOptions(QCommandLineParser &p);
int runScheduleEvent(const QCommandLineParser &p, const Messages &messages);
int runScheduleImport(const QCommandLineParser &p, const Messages &messages);
int runScheduleStatus(const QCommandLineParser &p, const Messages &messages);
/// `vibration profile --session ID`: the profiles the step runs (functional, endurance), after
/// keeping `toStore` as the step's profile for --section when it is given.
std::vector<::imulab::vibration::Profile> sessionProfiles(const QCommandLineParser &p, const Messages &messages,
                                                         const std::optional<::imulab::vibration::Profile> &toStore);
/// The lines of `vibration help` about them.
QString scheduleDetails();

} // namespace imulab::cli
