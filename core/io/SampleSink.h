#pragma once

#include "model/SampleBlock.h"

#include <QMetaType>
#include <QString>

#include <cstdint>

namespace imulab::io {

/// A hole in an acquisition: the link was lost (unplug, hang-up) from `start` to `end` (host time, s
/// since the source started) and `missingSamples` samples never arrived. `fromCounter` says whether
/// the count comes from the device's sequence counter/clock (exact) or from the measured rate.
struct GapEvent
{
    double start = 0;
    double end = 0;
    std::uint64_t missingSamples = 0;
    bool fromCounter = false;
    /// The link was still lost when the source stopped: the gap runs to the stop, its count estimated
    /// from the rate, and nothing follows it.
    bool untilStop = false;
    QString reason; ///< the error that ended the link, for the log
    [[nodiscard]] double duration() const { return end - start; }
};

/// Running totals of an acquisition, sent by a source about once a second and at the end.
struct AcquisitionCounters
{
    std::uint64_t bytes = 0;
    std::uint64_t frames = 0;
    std::uint64_t samples = 0;
    std::uint64_t checksumErrors = 0;
    std::uint64_t unknownMessages = 0;
    std::uint64_t malformed = 0;
    std::uint64_t missingSamples = 0;   ///< inside the stream (counter gaps) plus in link gaps
    std::uint64_t discardedBytes = 0;
    std::uint64_t clippedSamples = 0;
    std::uint64_t linkLosses = 0;
    std::uint64_t reconnections = 0;
    double rateHz = 0;   ///< measured sample rate
    double jitterS = 0;  ///< standard deviation of the sample interval
};

/// The consumer end of an acquisition: the store's recording writer, the live view, a test's memory
/// buffer. Sources never call it directly; connectSink() (SinkConnection.h) delivers a source's
/// signals to it on the sink's thread, in order.
class SampleSink
{
public:
    virtual ~SampleSink() = default;
    virtual void consume(const SampleBlock &block) = 0;
    virtual void gap(const GapEvent &gap) = 0;
    virtual void counters(const AcquisitionCounters &c) { (void)c; }
    /// The source stopped (stop(), end of a replay, a fatal error); no more calls follow.
    virtual void finish() {}
};

} // namespace imulab::io

Q_DECLARE_METATYPE(imulab::io::GapEvent)
Q_DECLARE_METATYPE(imulab::io::AcquisitionCounters)
