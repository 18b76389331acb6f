#pragma once

#include "model/AcquisitionCounters.h"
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

/// The consumer end of an acquisition: the store's recording writer, the live view, a test's memory
/// buffer. Sources never call it directly; connectSink() (ImuSource.h) delivers a source's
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
