#pragma once

#include <QString>

#include <optional>

namespace imulab::units {

/// The quantities a recording's columns, a device's text lines and the command-line options carry.
enum class Quantity { Time, Acceleration, AngularRate, Temperature };

/// The SI factor of a unit as people write it in a file header, a column suffix or an option:
/// value × factor is the value in SI (s, m/s², rad/s, °C). Case and spaces do not matter, nor the
/// spellings of a square ("m/s^2", "m/s2", "m/s²", "ms2", "mps2") or of a degree ("°/s", "deg/s",
/// "dps", "degs"). nullopt: not a unit of that quantity (an empty text is not one either).
/// The one place where imulab reads unit names.
std::optional<double> parseUnit(Quantity quantity, const QString &spelling);

/// The unit at the end of a column name ("ax_g", "gyro_x_dps", "t_us", "temp_c"): the name without
/// it and the unit's text, when the part after the last '_' is a unit of some quantity; else nullopt.
std::optional<std::pair<QString, QString>> splitUnitSuffix(const QString &name);

} // namespace imulab::units
