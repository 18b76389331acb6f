#pragma once

#include <QString>

namespace imulab::ui {

/// What the store's keywords mean to a reader, translated: the store keeps `static_allan_after`
/// and `complete`; a technician reads "Static recording (Allan), after vibration" and "complete".
/// An unknown keyword (a newer database) is shown as it is.
QString stepKindName(const QString &kind);
QString statusName(const QString &status);

} // namespace imulab::ui
