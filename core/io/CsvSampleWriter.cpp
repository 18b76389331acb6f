#include "io/CsvSampleWriter.h"

#include "text/Numbers.h"

#include <QCoreApplication>

#include <cerrno>
#include <cstring>

namespace imulab::io {

namespace {
constexpr std::size_t kFlushAt = 1 << 20;
}

CsvSampleWriter::CsvSampleWriter(std::FILE *stream, bool withTemperature)
    : CsvSampleWriter(stream, kMotionChannels | (withTemperature ? kTemperatureChannel : 0u))
{
}

CsvSampleWriter::CsvSampleWriter(std::FILE *stream, ChannelMask channels) : m_stream(stream), m_channels(channels)
{
    m_buffer.reserve(kFlushAt + 4096);
    m_buffer += header(channels);
    m_buffer += '\n';
}

CsvSampleWriter::~CsvSampleWriter() { flush(); }

std::string CsvSampleWriter::header(ChannelMask channels)
{
    std::string h = "t";
    for (int c = 0; c < kValueChannels; ++c)
        if (channels & valueChannelBit(c))
            h += std::string(",") + valueChannelName(c);
    return h;
}

bool CsvSampleWriter::write(const SampleBlock &b)
{
    if (!ok())
        return false;
    for (int c = 0; c < kValueChannels; ++c)
        if ((m_channels & valueChannelBit(c)) && b.values(c).size() != b.size()) {
            drain(); // the rows written so far stay written
            m_error = QCoreApplication::translate("imulab::io::CsvSampleWriter", "the samples have no %1 channel")
                          .arg(QLatin1String(valueChannelName(c)));
            return false;
        }
    for (std::size_t i = 0; i < b.size(); ++i) {
        text::appendShortest(m_buffer, b.t[i]);
        for (int c = 0; c < kValueChannels; ++c)
            if (m_channels & valueChannelBit(c)) {
                m_buffer += ',';
                text::appendShortest(m_buffer, b.values(c)[i]);
            }
        m_buffer += '\n';
        ++m_rows;
        if (m_buffer.size() >= kFlushAt && !drain())
            return false;
    }
    return true;
}

bool CsvSampleWriter::drain()
{
    if (!m_buffer.empty() && std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_stream) != m_buffer.size()) {
        m_error = QCoreApplication::translate("imulab::io::CsvSampleWriter", "write failed: %1")
                      .arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    m_buffer.clear();
    return true;
}

bool CsvSampleWriter::flush()
{
    if (!ok())
        return false;
    if (!drain())
        return false;
    if (std::fflush(m_stream) != 0) {
        m_error = QCoreApplication::translate("imulab::io::CsvSampleWriter", "write failed: %1")
                      .arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    return true;
}

} // namespace imulab::io
