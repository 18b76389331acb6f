#pragma once

#include "store/Entities.h"

#include <QString>

namespace imulab::ui {

/// What the store's statuses and kinds mean to a reader, translated: the store keeps
/// `static_allan_after` and `complete`; a technician reads "Static recording (Allan), after vibration"
/// and "complete".
QString stepKindName(store::StepKind kind);
QString statusName(store::SessionStatus status);
QString statusName(store::StepStatus status);
QString statusName(store::RecordingStatus status);

} // namespace imulab::ui
