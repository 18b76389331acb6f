#pragma once

#include <QJsonObject>
#include <QString>

#include <optional>

namespace imulab::store {

class Connection;

/// How to read a CSV recording whose header does not say everything.
struct CsvImportOptions
{
    std::optional<double> sampleRate; ///< Hz; required without a time column, else estimated from t
    /// Declared units, overriding the header: s|ms|us for t, m/s^2|g|mg for acceleration,
    /// rad/s|deg/s for angular rate, degC for temperature. Empty: from the header, else SI.
    QString timeUnit, accelUnit, gyroUnit;
    std::optional<qint64> sessionId;
    std::optional<qint64> stepId;
};

/// Whether `unit` is one importRecordingCsv reads for `quantity` ("t", "acc", "gyro", "temp"), so a
/// command can refuse a wrong --*-unit before it opens anything.
bool isKnownCsvUnit(const QString &quantity, const QString &unit);

/// Writes a recording as CSV (RFC 4180: CRLF line ends, C locale): one header line with units,
/// `t [s],acc_x [m/s^2],acc_y [m/s^2],acc_z [m/s^2],gyro_x [rad/s],gyro_y [rad/s],gyro_z [rad/s][,temp [degC]],counter`,
/// every value in the shortest text that reads back to the same double. Streams chunk by chunk;
/// the file appears complete or not at all.
bool exportRecordingCsv(const Connection &db, qint64 recordingId, const QString &csvPath, QString *error);

/// Imports a CSV recording (the export format, `imulab-cli simulate` output, or any table with
/// recognisable columns) into `db` for unit `unitId`, through the recording writer. Converts to SI.
/// Returns the new recording's id, or nullopt and "FILE:LINE: what".
std::optional<qint64> importRecordingCsv(const Connection &db, qint64 unitId, const QString &csvPath,
                                         const CsvImportOptions &options, QString *error);

} // namespace imulab::store
