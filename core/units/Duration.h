#pragma once

#include <QString>

#include <optional>

namespace imulab::units {

/// Parses a duration such as "90s", "20min", "12h", "1.5h", "250ms", "2d" or a bare number of
/// seconds, or a sum of such parts each with its unit ("1 h 30 min", "2 min 25 s"). Returns
/// std::nullopt for anything else (negative, NaN, unknown suffix, trailing text).
std::optional<double> parseDuration(const QString &text);

/// Writes seconds so that parseDuration() reads them back exactly: "20 min", "1 h 0 min 30 s" is
/// "1 h 30 s", "2.5 s", "250 ms" (for an editor, where formatDuration's rounding would lose time).
QString formatDurationExact(double seconds);

/// Formats seconds for people: "90 s", "20 min", "12 h", "1 h 30 min", "250 ms".
QString formatDuration(double seconds);

} // namespace imulab::units
