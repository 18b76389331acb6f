#include "io/WavFile.h"

#include <QCoreApplication>
#include <QFile>

#include <cstdint>
#include <cstring>

namespace imulab::io {

namespace {

QString tr(const char *text) { return QCoreApplication::translate("WavFile", text); }

std::optional<WavRecord> fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return std::nullopt;
}

std::uint32_t le32(const char *p)
{
    const auto *u = reinterpret_cast<const unsigned char *>(p);
    return std::uint32_t(u[0]) | std::uint32_t(u[1]) << 8 | std::uint32_t(u[2]) << 16 | std::uint32_t(u[3]) << 24;
}
std::uint16_t le16(const char *p)
{
    const auto *u = reinterpret_cast<const unsigned char *>(p);
    return std::uint16_t(u[0] | u[1] << 8);
}

/// One sample at `p` as a fraction of full scale.
double sampleAt(const char *p, int bits, bool floating)
{
    if (floating) {
        if (bits == 32) {
            float f;
            const std::uint32_t u = le32(p);
            std::memcpy(&f, &u, 4);
            return f;
        }
        const std::uint64_t u = std::uint64_t(le32(p)) | std::uint64_t(le32(p + 4)) << 32;
        double d;
        std::memcpy(&d, &u, 8);
        return d;
    }
    const auto *u = reinterpret_cast<const unsigned char *>(p);
    switch (bits) {
    case 8: return (double(u[0]) - 128.0) / 128.0; // 8-bit PCM is unsigned
    case 16: return double(std::int16_t(le16(p))) / 32768.0;
    case 24: {
        std::int32_t v = std::int32_t(u[0] | u[1] << 8 | u[2] << 16);
        if (v & 0x800000)
            v -= 0x1000000;
        return double(v) / 8388608.0;
    }
    default: return double(std::int32_t(le32(p))) / 2147483648.0;
    }
}

} // namespace

std::optional<WavRecord> readWav(const QString &path, QString *error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(error, tr("%1: cannot open: %2").arg(path, f.errorString()));
    const QByteArray bytes = f.readAll();
    if (bytes.size() < 12 || std::memcmp(bytes.constData(), "RIFF", 4) != 0 || std::memcmp(bytes.constData() + 8, "WAVE", 4) != 0)
        return fail(error, tr("%1: not a WAV file (no RIFF/WAVE header)").arg(path));
    WavRecord r;
    int channels = 0, format = 0, blockAlign = 0;
    bool haveFormat = false;
    qsizetype at = 12;
    while (at + 8 <= bytes.size()) {
        const char *head = bytes.constData() + at;
        const qsizetype size = qsizetype(le32(head + 4));
        const qsizetype body = at + 8;
        if (std::memcmp(head, "fmt ", 4) == 0) {
            if (size < 16 || body + size > bytes.size())
                return fail(error, tr("%1: the format chunk is cut short").arg(path));
            const char *fmt = bytes.constData() + body;
            format = le16(fmt);
            channels = le16(fmt + 2);
            r.sampleRate = le32(fmt + 4);
            blockAlign = le16(fmt + 12);
            r.bitsPerSample = le16(fmt + 14);
            if (format == 0xFFFE && size >= 26)
                format = le16(fmt + 24); // WAVE_FORMAT_EXTENSIBLE: the sub-format's first two bytes
            haveFormat = true;
        } else if (std::memcmp(head, "data", 4) == 0) {
            if (!haveFormat)
                return fail(error, tr("%1: the data chunk comes before the format chunk").arg(path));
            r.floatingPoint = format == 3;
            const bool supported = (format == 1 && (r.bitsPerSample == 8 || r.bitsPerSample == 16 || r.bitsPerSample == 24 ||
                                                    r.bitsPerSample == 32)) ||
                                   (format == 3 && (r.bitsPerSample == 32 || r.bitsPerSample == 64));
            if (!supported)
                return fail(error, tr("%1: format %2 with %3 bits per sample is not read (integer PCM of 8, 16, 24 or 32 bits, "
                                      "float of 32 or 64)")
                                       .arg(path)
                                       .arg(format)
                                       .arg(r.bitsPerSample));
            if (channels < 1 || !(r.sampleRate > 0) || blockAlign != channels * r.bitsPerSample / 8)
                return fail(error, tr("%1: an inconsistent format chunk (%2 channels, %3 Hz, %4 bytes per frame)")
                                       .arg(path)
                                       .arg(channels)
                                       .arg(r.sampleRate)
                                       .arg(blockAlign));
            if (body + size > bytes.size())
                return fail(error, tr("%1: truncated: the data chunk says %2 bytes, the file holds %3 (was the recording stopped "
                                      "before the file was closed?)")
                                       .arg(path)
                                       .arg(size)
                                       .arg(bytes.size() - body));
            const qsizetype frames = size / blockAlign;
            r.channels.assign(std::size_t(channels), std::vector<double>(std::size_t(frames)));
            const int width = r.bitsPerSample / 8;
            for (qsizetype i = 0; i < frames; ++i)
                for (int c = 0; c < channels; ++c)
                    r.channels[std::size_t(c)][std::size_t(i)] =
                        sampleAt(bytes.constData() + body + i * blockAlign + c * width, r.bitsPerSample, r.floatingPoint);
            return r;
        }
        at = body + size + (size & 1); // chunks are padded to an even size
    }
    return fail(error, haveFormat ? tr("%1: no data chunk").arg(path) : tr("%1: no format chunk").arg(path));
}

QByteArray encodeWavFloat(const WavRecord &record)
{
    const auto channels = std::uint16_t(record.channels.size());
    const auto frames = std::uint32_t(record.frames());
    const std::uint32_t dataBytes = frames * channels * 4;
    QByteArray out;
    const auto put32 = [&](std::uint32_t v) {
        for (int k = 0; k < 4; ++k)
            out.append(char((v >> (8 * k)) & 0xff));
    };
    const auto put16 = [&](std::uint16_t v) {
        out.append(char(v & 0xff));
        out.append(char(v >> 8));
    };
    out.append("RIFF");
    put32(36 + dataBytes);
    out.append("WAVEfmt ");
    put32(16);
    put16(3);
    put16(channels);
    put32(std::uint32_t(record.sampleRate));
    put32(std::uint32_t(record.sampleRate) * channels * 4);
    put16(std::uint16_t(channels * 4));
    put16(32);
    out.append("data");
    put32(dataBytes);
    for (std::uint32_t i = 0; i < frames; ++i)
        for (const auto &c : record.channels) {
            const float v = float(c[i]);
            std::uint32_t u;
            std::memcpy(&u, &v, 4);
            put32(u);
        }
    return out;
}

} // namespace imulab::io
