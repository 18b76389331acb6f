#include "cli/Commands.h"
#include "cli/DecoderOptions.h"
#include "cli/Options.h"
#include "io/CsvSampleWriter.h"
#include "platform/OutputFile.h"

#include <QCoreApplication>
#include <QFile>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ConvertCommand", s); }
constexpr qint64 kChunk = 1 << 20;

QString details()
{
    return tr("Output: the columns and units of simulate: t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z (plus temp when "
              "the device sends it), in s, m/s², rad/s and °C. t is the device's time from its first sample; a "
              "protocol without a clock (VectorNav ASCII, text without a t column) gets t = sample counter / --rate. "
              "Missing samples (counter gaps) leave a gap in t. Counters go to standard error.\n\n") +
           decoderOptionsDetails() +
           tr("\n\nExample: imulab-cli convert --protocol xsens capture.bin -o capture.csv");
}

void addOptions(QCommandLineParser &p)
{
    addDecoderOptions(p);
    p.addOptions({
        {QStringLiteral("rate"), tr("Sample rate for t when the protocol carries no time (default 100)."), tr("HZ"), QStringLiteral("100")},
        outputOption(),
    });
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const auto args = p.positionalArguments();
    auto decoder = decoderFromOptions(p);
    const double rate = numberOption(p, QStringLiteral("rate"), 1e-3, 1e6);

    QFile in(args.first());
    if (!in.open(QIODevice::ReadOnly))
        throw Failure{tr("cannot read '%1': %2").arg(args.first(), in.errorString())};
    // The temperature column is decided from the first megabyte, decoded once on its own.
    bool withTemp = false;
    {
        auto probe = decoderFromOptions(p);
        const QByteArray head = in.peek(kChunk);
        SampleBlock b;
        probe->feed(head.constData(), std::size_t(head.size()), b);
        if (head.size() == in.size())
            probe->finish(b);
        for (double t : b.temp)
            withTemp = withTemp || std::isfinite(t);
    }

    QString error;
    const auto output = platform::OutputFile::open(p.value(QStringLiteral("output")), &error);
    if (!output)
        throw Failure{error};
    QString writeError;
    {
        io::CsvSampleWriter writer(output->stream(), withTemp);
        bool haveT0 = false;
        double t0 = 0;
        SampleBlock b;
        for (bool end = false; writer.ok() && !end;) {
            const QByteArray chunk = in.read(kChunk);
            b.clear();
            end = chunk.isEmpty();
            if (end)
                decoder->finish(b); // the frames a header cut off by the end of the file held back
            else
                decoder->feed(chunk.constData(), std::size_t(chunk.size()), b);
            for (std::size_t i = 0; i < b.size(); ++i) {
                if (!std::isfinite(b.t[i]))
                    b.t[i] = double(b.counter[i]) / rate;
                if (!haveT0)
                    t0 = b.t[i], haveT0 = true;
                b.t[i] -= t0;
            }
            if (!withTemp)
                b.temp.clear();
            writer.write(b);
        }
        writer.flush();
        if (!writer.ok())
            writeError = tr("cannot write %1: %2").arg(output->displayName(), writer.errorString());
    } // gone before commit() closes the stream: its destructor flushes
    if (in.error() != QFileDevice::NoError)
        throw Failure{tr("cannot read %1: %2%3").arg(args.first(), in.errorString(), output->failureNote())};
    if (!writeError.isEmpty() || !output->commit(&error))
        throw Failure{(writeError.isEmpty() ? error : writeError) + output->failureNote()};
    const auto &c = decoder->counters();
    messages.say(tr("%1 bytes, %2 frames, %3 samples, %4 missing, %5 checksum errors, %6 unknown "
                    "messages, %7 malformed, %8 bytes skipped, %9 clipped")
                     .arg(c.bytes)
                     .arg(c.frames)
                     .arg(c.samples)
                     .arg(c.missingSamples)
                     .arg(c.checksumErrors)
                     .arg(c.unknownMessages)
                     .arg(c.malformed)
                     .arg(c.discardedBytes)
                     .arg(c.clippedSamples));
    return Ok;
}

} // namespace

/// `imulab-cli convert`: a raw capture of a serial IMU decoded to the simulate CSV.
std::unique_ptr<Command> convertCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("convert"), tr("Decode a raw capture of a serial IMU to CSV"),
                       tr("--protocol P [--rate HZ] [--sysid N] [--compid N] [--columns LIST] [--acc-unit U] [--gyro-unit U] "
                          "[--time-unit U] [--prefix P] [--acc-scale X] [--gyro-scale X] CAPTURE [-o FILE]"),
                       {{QStringLiteral("CAPTURE"), {}, tr("convert needs one CAPTURE file")}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
