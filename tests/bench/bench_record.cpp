// CPU share of a 2 kHz acquisition into the lab database, end to end: a paced writer on a pty (the
// device) → SerialSource on its thread → RecordingSink → RecordingWriter on its thread, durable
// (synchronous=FULL), as `imulab-cli record` runs it. The writer thread's CPU is subtracted, so the
// figure is what imulab spends: decoding, time mapping, delivery, chunk encoding, SQLite and fsync.
// Run: build/tests/bench/bench_record [seconds] [protocol]
#include "PacedDevice.h"

#include "acquisition/RecordingSink.h"
#include "io/SerialSource.h"
#include "io/protocol/Encoders.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <thread>

using namespace imulab;
using namespace imulab::io;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
    protocol::Protocol protocol = protocol::Protocol::MavLink;
    if (argc > 2 && !protocol::parseProtocol(QString::fromLocal8Bit(argv[2]), &protocol))
        return 2;
    const double rate = 2000;
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("bench.sqlite"));
    QString e;
    auto c = store::Connection::open(db, {}, &e);
    if (!c)
        return std::fprintf(stderr, "%s\n", qPrintable(e)), 1;
    const auto unit = store::UnitRepository(c->db(), QStringLiteral("bench")).findOrAdd(QStringLiteral("BENCH"), &e);
    store::Recording r;
    r.unitId = unit ? unit->id : 0;
    r.sourceKind = store::SourceKind::Serial;
    r.sampleRate = rate;
    r.hasTemperature = true;
    if (!unit || !store::RecordingRepository(c->db(), QStringLiteral("bench")).create(r, &e))
        return std::fprintf(stderr, "%s\n", qPrintable(e)), 1;

    PtyDevice pty(dir.filePath(QStringLiteral("ttyIMU0")));
    if (!pty.plugIn())
        return 1;
    SerialSettings s;
    s.portPath = pty.linkPath();
    s.baudRate = 2000000;
    SerialSource source(s, protocol::makeDecoder(protocol));
    acquisition::RecordingSink sink(db, r.id);
    if (!sink.start(&e))
        return std::fprintf(stderr, "%s\n", qPrintable(e)), 1;
    connectSink(&source, &sink, &app);
    source.start();

    std::atomic<double> writerCpu{0};
    const auto total = std::size_t(seconds * rate);
    std::thread writer;
    const double cpu0 = bench::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
    const auto wall0 = std::chrono::steady_clock::now();
    QTimer::singleShot(200, &app, [&] {
        writer = std::thread([&] { writerCpu = bench::feedPacedDevice(pty, protocol, rate, total); });
    });
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &app, [&] {
        if (sink.samplesReceived() >= qint64(total) || sink.failed())
            app.quit();
    });
    poll.start(50);
    app.exec();
    writer.join();
    source.stop();
    QCoreApplication::processEvents(); // the source's last batch and Stopped
    const bool ok = sink.close(&e);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = bench::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0 - writerCpu;
    const auto stored = store::RecordingRepository(c->db(), QStringLiteral("bench")).byId(r.id);
    const qint64 n = stored ? stored->sampleCount : 0;
    std::printf("%s at %.0f Hz for %.0f s into the store (synchronous=FULL): %lld samples stored (%llu expected), "
                "%lld missing; imulab CPU %.3f s of %.2f s wall = %.2f %% of one core%s%s\n",
                qPrintable(protocol::protocolNames().at(int(protocol))), rate, seconds, static_cast<long long>(n),
                static_cast<unsigned long long>(total), static_cast<long long>(stored ? stored->counters.missingSamples : -1), cpu,
                wall, 100.0 * cpu / wall, ok ? "" : "; ", ok ? "" : qPrintable(e));
    return ok && n == qint64(total) ? 0 : 1;
}
