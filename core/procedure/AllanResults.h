#pragma once

#include "procedure/AllanJob.h"
#include "procedure/StepResult.h"

#include <QString>
#include <QVector>

#include <optional>
#include <vector>

namespace imulab::procedure {

/// Allan results in the lab database: curves computed from a stored recording are kept as an `allan`
/// result (every row with its α, EDF and interval, the noise fit and the bias-instability region, the
/// parameters, the recording and its content hash), so they are reopened exactly, never recomputed
/// silently with other parameters.
struct StoredAllanResult
{
    qint64 id = 0;
    QString createdAt;
    QString summary; ///< channels and label, for a list
};

/// A redo's result supersedes the step's earlier one (`supersedes`).
std::optional<qint64> saveAllanResult(const QString &databasePath, qint64 recordingId, double t0, double t1,
                                      const AllanCurves &computed, QString *error,
                                      const std::optional<Supersedes> &supersedes = std::nullopt);
/// The current Allan results of the unit a recording belongs to, newest first.
std::vector<StoredAllanResult> allanResultsForRecording(const QString &databasePath, qint64 recordingId, QString *error);
std::optional<QVector<allan::AllanCurve>> loadAllanResult(const QString &databasePath, qint64 resultId, QString *error);

} // namespace imulab::procedure
