// Reading a 12-hour 100 Hz recording back from the store: every channel as contiguous arrays, and
// a 2000-bucket min/max overview for a plot; plus the database bytes per hour at 100 Hz.
// Run: build/tests/bench/bench_store_read [hours (default 12)] [DIR (default: a temporary one)]
#include "BenchRecording.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <chrono>
#include <cstdio>

using namespace imulab;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const double hours = argc > 1 ? std::atof(argv[1]) : 12.0;
    QTemporaryDir tmp;
    const QString dir = argc > 2 ? QString::fromLocal8Bit(argv[2]) : tmp.path();
    const QString path = dir + QStringLiteral("/bench_read.sqlite");
    for (const char *suffix : {"", "-wal", "-shm"})
        QFile::remove(path + QLatin1String(suffix));
    QString error;
    const double t0w = now();
    const auto written = bench::writeStaticRecording(path, hours, 7, &error);
    if (!written)
        return std::fprintf(stderr, "%s\n", qPrintable(error)), 1;
    const qint64 id = *written;
    std::printf("wrote %.1f h at 100 Hz (%.0f samples, simulation included) in %.1f s\n", hours, hours * 360000, now() - t0w);
    const qint64 size = QFileInfo(path).size() + QFileInfo(path + QStringLiteral("-wal")).size();
    std::printf("database: %.1f MB, %.1f MB per hour of 100 Hz recording\n", size / 1e6, size / 1e6 / hours);

    auto c = store::Connection::open(path, {}, &error); // a fresh connection: nothing cached by SQLite
    store::RecordingReader reader(c->db());
    double t0 = now();
    const auto all = reader.readAll(id, &error);
    if (!all)
        return std::fprintf(stderr, "%s\n", qPrintable(error)), 1;
    std::printf("read all channels (%zu samples x t, 6 values, counter): %.3f s\n", all->size(), now() - t0);
    const double first = all->t.front(), last = all->t.back();
    for (int buckets : {2000, 200}) {
        t0 = now();
        const auto o = reader.overview(id, first, last, buckets, &error);
        if (!o)
            return std::fprintf(stderr, "%s\n", qPrintable(error)), 1;
        std::printf("overview, %d buckets over the whole recording: %.4f s (pyramid level %d)\n", buckets, now() - t0, o->level);
    }
    t0 = now();
    const auto zoom = reader.overview(id, first + 3600, first + 3600 + 600, 2000, &error);
    std::printf("overview, 2000 buckets over 10 min (from the samples): %.4f s (level %d)\n", now() - t0, zoom ? zoom->level : -9);
    return 0;
}
