#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/SimOptions.h"
#include "cli/StoreCli.h"

#include "io/CsvSampleWriter.h"
#include "io/WavFile.h"
#include "platform/OutputFile.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"
#include "sim/ModelOverrides.h"
#include "sim/PoseSequence.h"
#include "sim/ReferenceAccelerometer.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "text/Numbers.h"
#include "units/Duration.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>

#include <cmath>
#include <cstdio>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SimulateCommand", s); }

/// "1 sample", "600 samples".
QString samplesText(qint64 n) { return n == 1 ? tr("1 sample") : tr("%1 samples").arg(n); }

/// Bytes of CSV a simulation writes, a little under what it takes (rows of shortest round-trip
/// doubles: about 19 characters a value), so that only an output that surely cannot fit is refused.
qint64 csvBytesEstimate(const sim::ImuModel &model, double seconds)
{
    const double columns = 1 + 6 + (model.temperature.enabled ? 1 : 0);
    return qint64(std::floor(seconds * model.sampleRate) * (columns * 17 + 4));
}

/// The same recording into the lab database instead of CSV; prints the new recording's id.
int simulateIntoStore(const QCommandLineParser &p, const sim::ImuModel &model, sim::VirtualImu &imu,
                      const sim::PoseSequence &seq, std::uint64_t seed, const Messages &messages)
{
    store::OpenOptions creating;
    creating.create = true;
    auto c = storecli::open(p, messages, creating);
    QString error;
    const auto unit = store::UnitRepository(*c, store::defaultActor()).findOrAdd(p.value(QStringLiteral("unit")), &error);
    store::Recording r;
    r.unitId = unit ? unit->id : 0;
    r.sourceKind = store::SourceKind::Virtual;
    r.sampleRate = model.sampleRate;
    r.hasTemperature = model.temperature.enabled;
    r.source = {{QStringLiteral("preset"), model.name},
                {QStringLiteral("seed"), QString::number(seed)},
                {QStringLiteral("damaged"), p.isSet(QStringLiteral("damaged"))},
                {QStringLiteral("sequence"), p.isSet(QStringLiteral("sequence")) ? p.value(QStringLiteral("sequence"))
                                                                                 : p.value(QStringLiteral("position")) + QLatin1Char(':') +
                                                                                       p.value(QStringLiteral("duration"))},
                {QStringLiteral("tilt_deg"), p.value(QStringLiteral("tilt")).toDouble()},
                {QStringLiteral("overrides"), p.values(QStringLiteral("set")).join(QLatin1Char(' '))},
                {QStringLiteral("excite"), p.values(QStringLiteral("excite")).join(QLatin1Char(' '))}};
    store::RecordingRepository recordings(*c, store::defaultActor());
    if (!unit || !recordings.create(r, &error))
        throw Failure{error};
    store::WriterOptions options;
    options.durable = false; // re-creatable from the seed
    store::RecordingWriter writer(c->path(), r.id, options);
    if (!writer.start(&error))
        throw Failure{error};
    const auto blockPeriods = static_cast<std::size_t>(std::ceil(model.sampleRate));
    sim::runSequence(imu, seq, blockPeriods, [&](const SampleBlock &b) { return writer.append(b); });
    if (!writer.finish(&error))
        throw Failure{error};
    // Label each position of a sequence, as the six-position analysis will look for them.
    double t = 0;
    for (std::size_t i = 0; i < seq.dwells.size(); ++i) {
        if (i > 0)
            t += std::llround(seq.transition * model.sampleRate) / model.sampleRate;
        const double length = std::llround(seq.dwells[i].duration * model.sampleRate) / model.sampleRate;
        store::Segment s{0, r.id, t, t + length, sim::faceName(seq.dwells[i].pose.up), store::SegmentKind::Position};
        if (seq.dwells.size() > 1 && !recordings.addSegment(s, &error))
            throw Failure{error};
        t += length;
    }
    const auto stored = recordings.byId(r.id);
    messages.say(tr("%1 (%2 dropped) of unit %3 stored as recording %4 in %5")
                     .arg(samplesText(stored ? stored->sampleCount : 0))
                     .arg(imu.samplesDropped())
                     .arg(unit->serial)
                     .arg(r.id)
                     .arg(c->path()));
    std::printf("%lld\n", static_cast<long long>(r.id));
    return Ok;
}

QString details()
{
    return tr("Output: CSV with header t,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z (plus temp when the unit "
              "models temperature), in s, m/s², rad/s and °C, one row per sample that reached the host "
              "(dropped samples leave a gap in t).\n\n") +
           simOptionsDetails() +
           tr("\n\n--unit SERIAL stores the recording in the lab database (--db, default the app's) instead of writing "
              "CSV, labels the positions of a sequence, and prints the new recording's id as the last line.\n\n"
              "Example: imulab-cli simulate --preset paper --duration 12h --seed 7 -o static_12h.csv\n"
              "         imulab-cli simulate --unit AIS-0042 --db lab.sqlite --duration 12h --seed 7");
}

/// The reference accelerometer beside the virtual unit on the shaker (sim::readReference: 1 kHz,
/// 0.5 mg of noise) along the first motion's axis, as mV at `mvPerG`: a CSV, or the float WAV a DAQ
/// writes (±1 = ±10 V).
void writeReference(const QString &path, const std::vector<sim::SineMotion> &motion, double seconds, double mvPerG,
                    std::uint64_t seed, Messages &messages)
{
    if (motion.empty())
        throw Failure::usage(tr("--reference needs a motion to read: --excite AXIS:sine:A:F or AXIS:chirp:…"));
    constexpr double kWavFullScaleV = 10; // a DAQ's ±10 V input
    const int axis = motion.front().axis;
    const TimeSeries ref = sim::readReference(motion, axis, 0, seconds, seed);
    const bool wav = path.endsWith(QLatin1String(".wav"), Qt::CaseInsensitive);
    QByteArray csv = "t,ref_mv\n";
    io::WavRecord record{1000, 32, true, {{}}};
    if (wav)
        record.channels.front().reserve(ref.t.size());
    else
        csv.reserve(qsizetype(ref.t.size() * 24));
    for (std::size_t i = 0; i < ref.t.size(); ++i) {
        const double mv = ref.y[i] / units::kStandardGravity * mvPerG;
        if (wav)
            record.channels.front().push_back(mv / (kWavFullScaleV * 1000));
        else
            csv += text::shortest(ref.t[i]).toLatin1() + ',' + QByteArray::number(mv, 'f', 4) + '\n';
    }
    storecli::writeOutput(path, wav ? io::encodeWavFloat(record) : csv);
    messages.say(wav ? tr("the reference accelerometer (axis %1, %2 mV/g, 1 kHz, WAV: %4 V full scale): %3")
                           .arg(QLatin1Char("xyz"[axis]))
                           .arg(mvPerG)
                           .arg(path)
                           .arg(kWavFullScaleV)
                     : tr("the reference accelerometer (axis %1, %2 mV/g, 1 kHz): %3").arg(QLatin1Char("xyz"[axis])).arg(mvPerG).arg(path));
}

void addOptions(QCommandLineParser &p)
{
    addSimOptions(p, QStringLiteral("60s"));
    p.addOption({QStringLiteral("reference"),
                 tr("Also write the reference accelerometer beside the unit (along the first --excite axis) to FILE: t, ref_mv at 1 kHz; "
                    "FILE.wav: 32-bit float, ±1 = ±10 V, from the unit's first sample."),
                 tr("FILE")});
    p.addOption({QStringLiteral("reference-sensitivity"), tr("The reference's sensitivity, mV/g (default 100)."), tr("MV_PER_G")});
    p.addOption(outputOption());
    p.addOption({QStringLiteral("unit"), tr("Store the recording in the lab database for the unit with this serial."), tr("SERIAL")});
    storecli::addDatabaseOption(p);
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const SimSetup setup = parseSimOptions(p);
    const auto *model = &setup.model;
    const auto &env = setup.env;
    const auto &seq = setup.sequence;
    const auto seed = setup.seed;

    if (p.isSet(QStringLiteral("db")) && !p.isSet(QStringLiteral("unit")))
        throw Failure::usage(tr("--db needs --unit SERIAL"));
    if (p.isSet(QStringLiteral("reference"))) {
        const double mvPerG = p.isSet(QStringLiteral("reference-sensitivity"))
                                  ? numberOption(p, QStringLiteral("reference-sensitivity"), 1e-6, 1e6)
                                  : 100.0;
        writeReference(p.value(QStringLiteral("reference")), setup.excitation, seq.totalDuration(), mvPerG, seed, messages);
    }
    if (p.isSet(QStringLiteral("unit"))) {
        if (p.isSet(QStringLiteral("output")))
            throw Failure::usage(tr("give -o FILE or --unit SERIAL, not both"));
        sim::VirtualImu imu(*model, env, seed);
        imu.setVibration(setup.excitation);
        return simulateIntoStore(p, *model, imu, seq, seed, messages);
    }

    const QString path = p.value(QStringLiteral("output"));
    platform::OutputFile::Options target;
    target.expectedBytes = csvBytesEstimate(*model, seq.totalDuration());
    QString error;
    const auto output = platform::OutputFile::open(path, target, &error);
    if (!output)
        throw Failure{error};

    QElapsedTimer timer;
    timer.start();
    sim::VirtualImu imu(*model, env, seed);
    imu.setVibration(setup.excitation);
    std::uint64_t rows = 0;
    QString writeError;
    {
        io::CsvSampleWriter writer(output->stream(), model->temperature.enabled);
        const auto blockPeriods = static_cast<std::size_t>(std::ceil(model->sampleRate)); // one second
        sim::runSequence(imu, seq, blockPeriods, [&](const SampleBlock &b) { return writer.write(b); });
        writer.flush();
        rows = writer.rowsWritten();
        if (!writer.ok())
            writeError = tr("cannot write %1: %2").arg(output->displayName(), writer.errorString());
    } // gone before commit() closes the stream: its destructor flushes
    if (!writeError.isEmpty() || !output->commit(&error))
        throw Failure{tr("%1 after %2 rows%3").arg(writeError.isEmpty() ? error : writeError).arg(rows).arg(output->failureNote())};
    messages.say(tr("%1 (%2 dropped), %3 at %4 Hz, preset %5%6, seed %7, %8 in %9 s")
                     .arg(samplesText(qint64(rows)))
                     .arg(imu.samplesDropped())
                     .arg(units::formatDuration(seq.totalDuration()))
                     .arg(model->sampleRate)
                     .arg(model->name, p.isSet(QStringLiteral("damaged")) ? tr(" (damaged)") : QString())
                     .arg(seed)
                     .arg(path.isEmpty() ? tr("to standard output") : path)
                     .arg(timer.elapsed() / 1000.0, 0, 'f', 2));
    return Ok;
}

} // namespace

/// `imulab-cli simulate`: a recording of the virtual IMU as CSV, or into the lab database.
std::unique_ptr<Command> simulateCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("simulate"), tr("Write a recording of the virtual IMU as CSV"),
                       simOptionsSynopsis() + QStringLiteral(" [-o FILE | --unit SERIAL [--db FILE]]")},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
