#include "cli/Commands.h"
#include "cli/DecoderOptions.h"
#include "cli/Interruption.h"
#include "cli/Options.h"
#include "cli/SimOptions.h"
#include "cli/StoreCli.h"

#include "acquisition/Recorder.h"
#include "acquisition/SourceHost.h"
#include "io/SerialSource.h"
#include "io/SimulatedSource.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"
#include "units/Duration.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>

#include <cmath>
#include <cstdio>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::RecordCommand", s); }

const QStringList kSerialKeys{QStringLiteral("baud"), QStringLiteral("data-bits"), QStringLiteral("parity"),
                              QStringLiteral("stop-bits"), QStringLiteral("flow")};

/// The source and the recording row's description of it, from the command line.
struct Acquisition
{
    std::unique_ptr<io::ImuSource> source;
    store::Recording recording;
    QString what; ///< for messages: the port or the preset
    bool measureRate = false;
};

Acquisition serialAcquisition(const QCommandLineParser &p)
{
    io::SerialSettings s;
    s.portPath = p.value(QStringLiteral("port"));
    QJsonObject settings{{QStringLiteral("port"), s.portPath}, {QStringLiteral("protocol"), p.value(QStringLiteral("protocol"))}};
    for (const QString &key : kSerialKeys) {
        if (!p.isSet(key) && key != QLatin1String("baud"))
            continue;
        if (const QString e = io::parseSerialOption(key, p.value(key), &s); !e.isEmpty())
            throw Failure::usage(QStringLiteral("--%1: %2").arg(key, e));
        settings.insert(key, p.value(key));
    }
    s.rawCapturePath = p.value(QStringLiteral("raw"));
    if (!s.rawCapturePath.isEmpty())
        settings.insert(QStringLiteral("raw"), QFileInfo(s.rawCapturePath).absoluteFilePath());
    auto decoder = decoderFromOptions(p);
    Acquisition a;
    a.recording.sourceKind = store::SourceKind::Serial;
    a.recording.source = settings;
    // The device's rate is what it streams, not what we ask: without --rate the sink measures it and
    // replaces this provisional 1 Hz before the first sample is stored.
    a.measureRate = !p.isSet(QStringLiteral("rate"));
    a.recording.sampleRate = a.measureRate ? 1 : numberOption(p, QStringLiteral("rate"), 0.1, 100000);
    // The channels the device is set up to send (a text unit printing only ax,ay,az: those three);
    // decoders fill the temperature channel (NaN when the frames carry none), so it is stored.
    a.recording.channels = store::Recording::channelsFor(decoder->valueChannels());
    a.source = std::make_unique<io::SerialSource>(s, std::move(decoder));
    a.what = s.portPath;
    return a;
}

Acquisition simulatedAcquisition(const QCommandLineParser &p, double duration)
{
    const SimSetup setup = parseSimOptions(p, true);
    if (setup.sequence.dwells.size() > 1)
        throw Failure::usage(tr("--sequence: record --sim holds one position; simulate writes sequences"));
    auto sim = std::make_unique<io::SimulatedSource>(setup.model, setup.env, setup.seed);
    sim->setVibration(setup.excitation);
    if (!setup.sequence.dwells.empty())
        sim->setPose(setup.sequence.dwells.front().pose);
    sim->setSpeed(1); // a live device: real time
    sim->setDuration(duration);
    Acquisition a;
    a.recording.sourceKind = store::SourceKind::Virtual;
    a.recording.sampleRate = setup.model.sampleRate;
    a.recording.hasTemperature = setup.model.temperature.enabled;
    a.recording.source = {{QStringLiteral("preset"), setup.model.name},
                          {QStringLiteral("seed"), QString::number(setup.seed)},
                          {QStringLiteral("damaged"), setup.damaged},
                          {QStringLiteral("live"), true}};
    a.source = std::move(sim);
    a.what = tr("virtual %1").arg(setup.model.name);
    return a;
}

QString progressLine(double elapsed, const acquisition::Recorder::Progress &p, io::ImuSource::State state)
{
    const auto &c = p.counters;
    return tr("record: %1 s, %2 samples (%3 stored), %4 Hz, %5 frames, %6 checksum errors, %7 missing, %8 gaps, "
              "%9 reconnects (%10)")
        .arg(elapsed, 0, 'f', 0)
        .arg(p.received)
        .arg(p.committed)
        .arg(c.rateHz, 0, 'f', 1)
        .arg(c.frames)
        .arg(c.checksumErrors)
        .arg(c.missingSamples)
        .arg(p.gaps)
        .arg(c.reconnections)
        .arg(io::ImuSource::stateName(state));
}

QString details()
{
    return tr("Records until --duration has passed (default 0: until Ctrl-C or SIGTERM, which stop cleanly and keep "
              "everything). Progress and the link counters go to standard error once a second; the new recording's id "
              "is the last line on standard output. A device that goes away is waited for and reconnected until the "
              "duration ends; the gap is stored with the recording (a `gap` segment spanning it, labelled with the "
              "number of missing samples) and counted in its row. A port that does not exist at the start is an error.\n"
              "--port: the device's rate is measured during the first second and stored as the recording's rate, "
              "unless --rate gives it. --raw FILE keeps every byte received, for replay with convert.\n"
              "--sim PRESET: the virtual IMU as a live device, in real time, holding one --position.\n\n") +
           decoderOptionsDetails() + QStringLiteral("\n\n") + simOptionsDetails() +
           tr("\n\nExample: imulab-cli record --port /dev/ttyUSB0 --protocol xsens --baud 921600 --duration 12h --unit AIS-0042\n"
              "         imulab-cli record --sim paper --duration 30s --unit VIRTUAL-1 --db lab.sqlite");
}

void addOptions(QCommandLineParser &p)
{
    addSimOptions(p, QStringLiteral("0"));
    addDecoderOptions(p);
    storecli::addDatabaseOption(p);
    p.addOptions({
        {QStringLiteral("port"), tr("Serial device to record."), tr("PATH")},
        {QStringLiteral("baud"), tr("Baud rate (default 115200)."), tr("B"), QStringLiteral("115200")},
        {QStringLiteral("data-bits"), tr("Data bits, 5 to 8 (default 8)."), tr("N")},
        {QStringLiteral("parity"), tr("none (default), even, odd, space or mark."), tr("P")},
        {QStringLiteral("stop-bits"), tr("1 (default), 1.5 or 2."), tr("S")},
        {QStringLiteral("flow"), tr("Flow control: none (default), hardware or software."), tr("F")},
        {QStringLiteral("raw"), tr("Keep the raw bytes received in FILE."), tr("FILE")},
        {QStringLiteral("sim"), tr("Record the virtual IMU (its preset follows: --sim PRESET).")},
        {QStringLiteral("unit"), tr("Serial of the unit under test (added to the lab when new)."), tr("SERIAL")},
    });
}

QStringList normalizeArguments(const QStringList &args)
{
    QStringList out;
    for (int i = 0; i < args.size(); ++i) {
        const QString &a = args[i];
        if (a.startsWith(QLatin1String("--sim="))) {
            out << QStringLiteral("--sim") << QStringLiteral("--preset") << a.mid(6);
        } else if (a == QLatin1String("--sim") && i + 1 < args.size() && !args[i + 1].startsWith(QLatin1Char('-'))) {
            out << a << QStringLiteral("--preset") << args[++i];
        } else {
            out << a;
        }
    }
    return out;
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const bool sim = p.isSet(QStringLiteral("sim"));
    if (sim == p.isSet(QStringLiteral("port")))
        throw Failure::usage(tr("give exactly one of --port PATH and --sim PRESET"));
    if (!p.isSet(QStringLiteral("unit")) || p.value(QStringLiteral("unit")).trimmed().isEmpty())
        throw Failure::usage(tr("--unit SERIAL is required"));
    if (sim && (p.isSet(QStringLiteral("raw")) || p.isSet(QStringLiteral("protocol"))))
        throw Failure::usage(tr("--raw and --protocol are for --port"));
    const double duration = durationOption(p, QStringLiteral("duration"));
    Acquisition a = sim ? simulatedAcquisition(p, duration) : serialAcquisition(p);

    // Later a missing device is waited for; at the start it is almost always a mistyped path.
    if (!sim && !QFileInfo::exists(a.what))
        throw Failure{tr("no serial device at '%1'").arg(a.what)};
    if (const QString why = sim ? QString() : io::SerialSource::whyNotASerialPort(a.what); !why.isEmpty())
        throw Failure{why};

    store::OpenOptions creating;
    creating.create = true;
    auto c = storecli::open(p, messages, creating);
    QString error;
    const auto unit = store::UnitRepository(*c, store::defaultActor()).findOrAdd(p.value(QStringLiteral("unit")), &error);
    a.recording.unitId = unit ? unit->id : 0;
    store::RecordingRepository recordings(*c, store::defaultActor());
    if (!unit)
        throw Failure{error};
    // The recording path the GUI's device panel uses: the row, a recording thread, durable writes.
    acquisition::Recorder recorder;
    acquisition::SourceHost host;
    io::ImuSource *source = a.source.get();
    if (!recorder.start(*c, a.recording, source, &error,
                        a.measureRate ? acquisition::RecordingSink::Rate::Measured : acquisition::RecordingSink::Rate::AsRecorded))
        throw Failure{error};
    const qint64 id = recorder.recordingId();
    const Interruption interruption; // SIGINT and SIGTERM stop cleanly, keeping everything
    QEventLoop loop;
    QObject context;
    bool ok = true;
    io::ImuSource::State state = io::ImuSource::State::Stopped;
    QObject::connect(source, &io::ImuSource::errorOccurred, &context,
                     [&messages](const QString &m) { messages.say(m); });
    QObject::connect(source, &io::ImuSource::stateChanged, &context, [&state](io::ImuSource::State s) { state = s; });
    // The recording ends when the source does (duration, signal, a fatal error) or when writing
    // fails; then the source is stopped too.
    QObject::connect(&recorder, &acquisition::Recorder::stopped, &context, [&](bool fine, const QString &message) {
        ok = fine;
        error = message;
        host.stop();
        loop.quit();
    });

    QElapsedTimer clock;
    double lastProgress = 0;
    QTimer poll;
    poll.setInterval(50);
    QObject::connect(&poll, &QTimer::timeout, &context, [&] {
        const double elapsed = clock.nsecsElapsed() * 1e-9;
        const bool timeUp = !sim && duration > 0 && elapsed >= duration;
        if (Interruption::requested() || timeUp)
            host.stop();
        if (elapsed - lastProgress >= 1.0) {
            lastProgress = std::floor(elapsed);
            messages.stream() << progressLine(elapsed, recorder.progress(), state) << '\n' << Qt::flush;
        }
    });
    clock.start();
    poll.start();
    host.start(std::move(a.source)); // on a thread of its own, as in the GUI
    loop.exec();
    poll.stop();
    host.stopAndWait();

    const auto stored = recordings.byId(id);
    messages.say(tr("%1 samples of unit %2 from %3 stored as recording %4 (%5) in %6; %7 missing in %8 gaps, "
                    "%9 checksum errors, %10 reconnects")
                     .arg(stored ? stored->sampleCount : 0)
                     .arg(unit->serial, a.what)
                     .arg(id)
                     .arg(stored ? store::keyword(stored->status) : QString(), c->path())
                     .arg(stored ? stored->counters.missingSamples : 0)
                     .arg(stored ? stored->counters.gaps : 0)
                     .arg(stored ? stored->counters.checksumErrors : 0)
                     .arg(stored ? stored->counters.reconnections : 0));
    if (!ok)
        messages.say(error);
    std::printf("%lld\n", static_cast<long long>(id));
    std::fflush(stdout);
    return ok ? Ok : Failed;
}

} // namespace

/// `imulab-cli record`: a serial IMU (or the virtual one, in real time) acquired into the lab database
/// until the duration ends or Ctrl-C; the device may go away and come back meanwhile.
std::unique_ptr<Command> recordCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("record"), tr("Acquire a serial IMU (or the virtual one) into the lab database"),
                       tr("(--port PATH --protocol P [--baud B] [--data-bits N] [--parity P] [--stop-bits S] [--flow F] "
                          "[--rate HZ] [--raw FILE] | --sim PRESET [virtual IMU options]) [--duration D] --unit SERIAL [--db FILE]")},
        Command::Parts{details, addOptions, run, normalizeArguments});
}

} // namespace imulab::cli
