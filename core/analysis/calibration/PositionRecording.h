#pragma once

#include "analysis/calibration/Position.h"
#include "units/Unit.h"

#include <QString>

#include <optional>

namespace imulab::calibration {

/// The unit a file's channels are in: an SI factor (g, mg and °/s are converted to SI on reading),
/// or raw counts, which stay as they are (the calibration then maps counts to m/s²).
struct InputUnit
{
    std::optional<double> toSi = 1.0; ///< nullopt: raw counts
    [[nodiscard]] bool counts() const { return !toSi; }
    static InputUnit rawCounts() { return {std::nullopt}; }
};
/// Any unit of the quantity (units::parseUnit), or "counts", "a.u.", "raw".
std::optional<InputUnit> parseInputUnit(units::Quantity quantity, const QString &text);
/// The unit of the channels after reading: the SI one ("m/s^2", "rad/s") or "counts".
QString inputUnitName(units::Quantity quantity, InputUnit unit);

/// A recording of a unit in its positions, read from a file: accelerometer (and, when present, gyroscope, time and temperature)
/// columns, and the static sections named by a label column or a section file.
struct PositionRecording
{
    Channels acc, gyro; ///< gyro empty when the file has no gyroscope columns
    std::vector<double> t, temperature;
    std::vector<Section> sections;
    InputUnit accUnit, gyroUnit;
    [[nodiscard]] std::size_t rows() const { return acc[0].size(); }
};

struct PositionRecordingOptions
{
    QString labelsColumn; ///< empty: a text column named label, labels, position or part, if any
    QString sectionsFile; ///< JSON {label: {"start": i, "end": j[, "up": [x, y, z]]}}, rows [i, j)
    InputUnit accUnit, gyroUnit;
};

/// Reads a recording. Accelerometer columns acc_x, acc_y, acc_z (also acc_x_counts, ax…), gyroscope
/// gyro_* or gyr_*, time t / t_s / time, temperature temp. A label column is cut into runs of equal
/// labels, one section per run. On failure returns nullopt and a one-line reason.
std::optional<PositionRecording> readPositionRecording(const QString &path, const PositionRecordingOptions &options, QString *error);

/// Parses a section file's JSON (imucal's format, plus an optional "up" vector per section).
std::optional<std::vector<Section>> parseSections(const QByteArray &json, std::size_t rows, QString *error);

} // namespace imulab::calibration
