#pragma once

#include "model/TimeSeries.h"
#include "procedure/SignalRun.h"
#include "store/Entities.h"

#include <QJsonObject>

#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

class Campaign;

/// The reference accelerometer's record of signal-test run `runIndex` of step `position`, stored as
/// a recording of its own: one channel, the acceleration along the run's axis (m/s²), in the step,
/// its source naming the run (`reference_for`) and where the record came from (`origin`: the virtual
/// reference, or a DAQ file with its sensitivity). The run's result lists it as an input beside the
/// unit's recording. All of it or nothing; the new recording's id.
std::optional<qint64> storeReferenceRecording(const store::Connection &db, const Campaign &campaign, int position, int runIndex,
                                              const SignalRun &run, const TimeSeries &series, store::SourceKind kind,
                                              const QJsonObject &origin, QString *error);

/// A stored reference record, back as a time series (its one channel, along `axis`).
std::optional<TimeSeries> readReferenceRecording(const store::Connection &db, qint64 recordingId, int axis, QString *error);

} // namespace imulab::procedure
