#pragma once

namespace imulab::ui {

/// Routes Qt's messages to stderr as "imulab: category: message", and drops the capability notices
/// of headless platform plugins ("This plugin does not support raise()" and the like), which say
/// nothing about the program. Debug output stays off unless QT_LOGGING_RULES enables it.
void installMessageHandler();


} // namespace imulab::ui
