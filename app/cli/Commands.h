#pragma once

#include "cli/Command.h"

#include <memory>

namespace imulab::cli {

// The commands, each made in its own file (SimulateCommand.cpp, ...); allCommands() lists them.
std::unique_ptr<Command> simulateCommand();
std::unique_ptr<Command> allanCommand();
std::unique_ptr<Command> calibrateCommand();
std::unique_ptr<Command> dbCommand();
std::unique_ptr<Command> unitsCommand();
std::unique_ptr<Command> sessionsCommand();
std::unique_ptr<Command> recordingsCommand();
std::unique_ptr<Command> exportCommand();
std::unique_ptr<Command> importCommand();
std::unique_ptr<Command> convertCommand();
std::unique_ptr<Command> emulateCommand();
std::unique_ptr<Command> recordCommand();
std::unique_ptr<Command> campaignCommand();
std::unique_ptr<Command> vibrationCommand();
std::unique_ptr<Command> sinefitCommand();
std::unique_ptr<Command> compareCommand();
std::unique_ptr<Command> reportCommand();

} // namespace imulab::cli
