#pragma once

#include <QMetaType>

#include <cstdint>

namespace imulab {

/// What an acquisition has seen, from the bytes on the link to the rows in a recording. One type for
/// every layer: a decoder fills the stream part, a source adds the link part and the rate (and sends
/// them about once a second and at the end), a recording row keeps the part it stores (frames,
/// checksum errors, missing samples, gaps, reconnections).
struct AcquisitionCounters
{
    // The stream, as a decoder saw it.
    std::uint64_t bytes = 0;           ///< bytes fed
    std::uint64_t frames = 0;          ///< frames/lines with a valid checksum (or, for text, well-formed lines)
    std::uint64_t samples = 0;         ///< IMU samples emitted
    std::uint64_t checksumErrors = 0;  ///< candidate frames rejected by their checksum
    std::uint64_t unknownMessages = 0; ///< valid frames that carry no IMU sample we decode (or unknown ids)
    std::uint64_t malformed = 0;       ///< frames/lines whose content did not parse (bad length, bad number)
    std::uint64_t missingSamples = 0;  ///< counter values that never arrived: sequence gaps, plus link gaps
    std::uint64_t discardedBytes = 0;  ///< bytes skipped while searching for a frame start
    std::uint64_t filtered = 0;        ///< valid IMU frames ignored by a filter (other system, other message)
    std::uint64_t clippedSamples = 0;  ///< samples the device flagged as clipped (Xsens status word)
    // The link and the recording.
    std::uint64_t gaps = 0;            ///< runs of missing samples (a recording's count)
    std::uint64_t linkLosses = 0;
    std::uint64_t reconnections = 0;
    double rateHz = 0;        ///< measured sample rate
    bool rateSettled = false; ///< rateHz is measured over enough samples to name the device's rate
    double jitterS = 0;       ///< standard deviation of the sample interval

    /// Adds the counts (not the rate): a decoder's totals across resets, a source's across reconnections.
    AcquisitionCounters &operator+=(const AcquisitionCounters &o)
    {
        bytes += o.bytes;
        frames += o.frames;
        samples += o.samples;
        checksumErrors += o.checksumErrors;
        unknownMessages += o.unknownMessages;
        malformed += o.malformed;
        missingSamples += o.missingSamples;
        discardedBytes += o.discardedBytes;
        filtered += o.filtered;
        clippedSamples += o.clippedSamples;
        gaps += o.gaps;
        linkLosses += o.linkLosses;
        reconnections += o.reconnections;
        return *this;
    }
};

} // namespace imulab

Q_DECLARE_METATYPE(imulab::AcquisitionCounters)
