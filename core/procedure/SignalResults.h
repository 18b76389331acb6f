#pragma once

#include "procedure/SignalRun.h"
#include "store/Entities.h"

#include <QJsonObject>

#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

class Campaign;

/// A signal-test run's figures as the step's result (kind `signal_test`): the run's plan and how it
/// was measured in `parameters`, the figures (SignalRunFigures::toJson) in `coefficients`, its
/// recording as the input, then the reference accelerometer's when there was one. One current
/// result per run of a step: a run recorded again supersedes its earlier result, which stays in the
/// store.
std::optional<qint64> saveSignalTestResult(const store::Connection &db, const Campaign &campaign, int position,
                                           qint64 recordingId, const QJsonObject &plan, const SignalRun &run,
                                           const SignalRunFigures &figures, QString *error,
                                           std::optional<qint64> referenceId = std::nullopt, const QString &reason = {});
/// The current (not superseded) result of the run named `runName` in step `position`.
std::optional<store::Result> currentSignalTestResult(const Campaign &campaign, int position, const QString &runName);

} // namespace imulab::procedure
