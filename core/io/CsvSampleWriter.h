#pragma once

#include "model/SampleBlock.h"

#include <QString>

#include <cstdio>
#include <string>

namespace imulab::io {

/// Writes sample blocks as CSV: header `t` and the channels written (all of
/// `acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z[,temp]`, or the ones a recording has), SI units
/// (s, m/s², rad/s, °C), every value in the shortest text that reads back to the same double.
/// Errors (a full disk, a closed pipe) are kept as a message; nothing already flushed is lost.
class CsvSampleWriter
{
public:
    /// Writes to `stream`, which stays owned by the caller (stdout, or a file the caller opened).
    CsvSampleWriter(std::FILE *stream, bool withTemperature);
    /// Only the value channels of `channels` (an accelerometer-only recording: kAccChannels).
    CsvSampleWriter(std::FILE *stream, ChannelMask channels);
    ~CsvSampleWriter();
    CsvSampleWriter(const CsvSampleWriter &) = delete;
    CsvSampleWriter &operator=(const CsvSampleWriter &) = delete;

    bool write(const SampleBlock &block);
    bool flush();
    [[nodiscard]] bool ok() const { return m_error.isEmpty(); }
    [[nodiscard]] QString errorString() const { return m_error; }
    [[nodiscard]] std::uint64_t rowsWritten() const { return m_rows; }

    static std::string header(ChannelMask channels);

private:
    bool drain();

    std::FILE *m_stream;
    ChannelMask m_channels;
    std::string m_buffer;
    std::uint64_t m_rows = 0;
    QString m_error;
};

} // namespace imulab::io
