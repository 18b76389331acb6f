#pragma once

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::io {

/// A RIFF/WAVE file as a DAQ writes it (the reference accelerometer's record): integer PCM of 8,
/// 16, 24 or 32 bits or IEEE float of 32 or 64 bits, plain or WAVE_FORMAT_EXTENSIBLE. Values are
/// fractions of full scale (an integer sample over 2^(bits−1); a float sample as stored), so the
/// caller states what full scale is in volts: a WAV file does not say.
struct WavRecord
{
    double sampleRate = 0; ///< Hz
    int bitsPerSample = 0;
    bool floatingPoint = false;
    std::vector<std::vector<double>> channels; ///< per channel, in full-scale fractions
    [[nodiscard]] std::size_t frames() const { return channels.empty() ? 0 : channels.front().size(); }
};

/// Reads `path`; nullopt with why for what is not a WAVE file, an unsupported encoding, or a data
/// chunk the file does not hold in full (a truncated recording is named, not read short).
std::optional<WavRecord> readWav(const QString &path, QString *error);

/// `record` as the bytes of a 32-bit float WAV file (the simulator's reference channel, as a DAQ
/// would write it).
QByteArray encodeWavFloat(const WavRecord &record);

} // namespace imulab::io
