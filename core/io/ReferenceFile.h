#pragma once

#include "model/TimeSeries.h"

#include <QString>

#include <optional>

namespace imulab::io {

/// How to read the reference accelerometer's file from a DAQ.
struct ReferenceFileOptions
{
    /// A text table's column (default: the first numeric one besides time), or a WAV file's channel
    /// number from 1 (default 1).
    QString column;
    /// The values are mV at this many mV/g; without it a table's values are m/s² already. A WAV
    /// file needs it, and `fullScaleV`: it holds fractions of full scale and says neither.
    std::optional<double> mvPerG;
    std::optional<double> fullScaleV; ///< a WAV file's volts at full scale
    double wavStartS = 0;             ///< a WAV file's first sample on the unit's clock (it has no time column)
    double tableOffsetS = 0;          ///< added to a table's times: where its t = 0 is on the unit's clock
};

/// The reference's record in m/s² on its own time base: a CSV or text table with a time column (t,
/// t_s or time, s), or a WAV file; `source` says what was read ("ref.wav, channel 1 (1000 Hz, 24-bit
/// PCM)"). Nullopt with why: no such column or channel, a missing scale, time that does not increase.
std::optional<TimeSeries> readReferenceFile(const QString &path, const ReferenceFileOptions &options, QString *source,
                                            QString *error);

} // namespace imulab::io
