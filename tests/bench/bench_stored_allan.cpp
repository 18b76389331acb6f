// The Allan deviation of a stored recording, end to end, side by side in one run with the
// statistics alone and the numpy baseline (issue: ≤ 1.3× the statistics, ≥ 10× numpy):
//   1. statistics alone: 3 accelerometer channels already in memory, rate → phase, OADEV at
//      20 τ per decade with noise ID, EDF and 68 % intervals;
//   2. the store read alone (the 3 channels, straight into their arrays, each column checked
//      against its SHA-256);
//   3. `imulab-cli allan --db … --recording … --columns acc_x,acc_y,acc_z --estimators oadev
//      --taus 20 --ci` as a process (read + statistics + CSV);
//   4. the GUI's computation (computeAllanCurves: read + statistics + the IEEE 952 fit), against
//      the statistics and the fit alone;
//   5. numpy: cumsum-form OADEV of the same 3 channels in memory, no intervals.
// Run: build/tests/bench/bench_stored_allan [hours (default 12)]   (numpy needs python3-numpy)
#include "BenchRecording.h"
#include "procedure/AllanJob.h"
#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/NoiseFit.h"
#include "analysis/allan/PhaseData.h"
#include "sim/Presets.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/Sql.h"
#include "platform/Sha256.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>

using namespace imulab;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double bestOf(int reps, const std::function<void()> &f)
{
    double best = 1e300;
    for (int i = 0; i < reps; ++i) {
        const double t0 = now();
        f();
        best = std::min(best, now() - t0);
    }
    return best;
}

allan::AllanOptions options()
{
    allan::AllanOptions o;
    o.grid = *allan::TauGrid::parse(QStringLiteral("20"), nullptr);
    return o;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const double hours = argc > 1 ? std::atof(argv[1]) : 12.0;
    QTemporaryDir tmp;
    const QString path = tmp.path() + QStringLiteral("/bench_stored_allan.sqlite");
    QString error;
    const auto model = *sim::preset(QStringLiteral("paper"));
    const double tau0 = 1 / model.sampleRate;
    const auto written = bench::writeStaticRecording(path, hours, 7, &error);
    if (!written)
        return std::fprintf(stderr, "%s\n", qPrintable(error)), 1;
    const qint64 id = *written;
    const ChannelMask acc = kAccChannels;
    auto c = store::Connection::open(path, {}, &error);
    store::RecordingReader reader(c->db());
    std::optional<SampleBlock> block;
    const double read = bestOf(3, [&] { block = reader.readAll(id, &error, acc); });
    if (!block)
        return std::fprintf(stderr, "%s\n", qPrintable(error)), 1;
    const std::size_t n = block->acc[0].size();
    std::printf("%.1f h at %.0f Hz: %zu samples per channel, 3 accelerometer channels\n", hours, model.sampleRate, n);
    // What the read checks: the SHA-256 of each column it takes (schema 3), 3 of a chunk's 8; and
    // what checking whole chunks would cost instead, the fallback for chunks written before.
    qint64 blobBytes = 0;
    {
        store::Statement q(c->db(), QStringLiteral("SELECT sum(length(data)) FROM chunks WHERE recording_id = ?"));
        if (q.exec({id}) && q.next())
            blobBytes = q.value(0).toLongLong();
    }
    const double columnDigests = bestOf(3, [&] {
        for (const auto &ch : block->acc)
            for (std::size_t i = 0; i < ch.size(); i += 100)
                platform::sha256(reinterpret_cast<const char *>(ch.data() + i), 8 * std::min<std::size_t>(100, ch.size() - i));
    });
    const double wholeDigests = bestOf(3, [&] {
        store::Statement q(c->db(), QStringLiteral("SELECT data FROM chunks WHERE recording_id = ?"));
        q.exec({id});
        QByteArray sink;
        while (q.next())
            sink = platform::sha256(q.value(0).toByteArray());
    });
    std::printf("store read, 3 channels:                 %.3f s; hashing the %.0f MB of columns it takes: %.3f s of CPU, "
                "on a second thread\n",
                read, double(3 * n * 8) / 1e6, columnDigests);
    std::printf("  (whole chunks, %.0f MB, fetched and hashed: %.3f s)\n", double(blobBytes) / 1e6, wholeDigests);

    std::vector<std::vector<double>> phase(3);
    auto statsAlone = [&] {
        for (int k = 0; k < 3; ++k) {
            phase[std::size_t(k)].reserve(n + 1);
            phase[std::size_t(k)].assign(block->acc[std::size_t(k)].begin(), block->acc[std::size_t(k)].end());
            allan::rateToPhaseInPlace(phase[std::size_t(k)], tau0);
            allan::analyzePhase(phase[std::size_t(k)], tau0, options());
        }
    };
    auto statsWithFit = [&] {
        for (int k = 0; k < 3; ++k) {
            auto &y = phase[std::size_t(k)];
            y.assign(block->acc[std::size_t(k)].begin(), block->acc[std::size_t(k)].end());
            allan::rateToPhaseInPlace(y, tau0);
            allan::fitNoiseModel(allan::analyzePhase(y, tau0, options()).rows);
        }
    };
    auto cliRun = [&] {
        QProcess p;
        p.start(QStringLiteral(IMULAB_CLI_PATH),
                {QStringLiteral("allan"), QStringLiteral("--db"), path, QStringLiteral("--recording"), QString::number(id),
                 QStringLiteral("--columns"), QStringLiteral("acc_x,acc_y,acc_z"), QStringLiteral("--estimators"),
                 QStringLiteral("oadev"), QStringLiteral("--taus"), QStringLiteral("20"), QStringLiteral("--ci"),
                 QStringLiteral("-o"), tmp.path() + QStringLiteral("/allan.csv")});
        if (!p.waitForFinished(600000) || p.exitCode() != 0)
            std::fprintf(stderr, "imulab-cli failed: %s\n", p.readAllStandardError().constData());
    };
    procedure::AllanJob::Request request;
    request.databasePath = path;
    request.recordingId = id;
    request.columns = {QStringLiteral("acc_x"), QStringLiteral("acc_y"), QStringLiteral("acc_z")};
    auto guiRun = [&] {
        QString e;
        const auto r = procedure::computeAllanCurves(request, {}, &e);
        if (!r || r->curves.size() != 3)
            std::fprintf(stderr, "GUI computation failed: %s\n", qPrintable(e));
    };

    // A shared VM's speed drifts by 10-20 % over a minute: each round times the four side by side,
    // and the ratios are taken within a round (their median, and the best of each time).
    constexpr int kRounds = 7;
    std::vector<double> cliRatio, guiRatio;
    double stats = 1e300, statsAndFit = 1e300, cli = 1e300, gui = 1e300;
    for (int r = 0; r < kRounds; ++r) {
        const double s0 = bestOf(1, statsAlone), c0 = bestOf(1, cliRun), f0 = bestOf(1, statsWithFit), g0 = bestOf(1, guiRun);
        cliRatio.push_back(c0 / s0);
        guiRatio.push_back(g0 / f0);
        stats = std::min(stats, s0);
        cli = std::min(cli, c0);
        statsAndFit = std::min(statsAndFit, f0);
        gui = std::min(gui, g0);
    }
    std::sort(cliRatio.begin(), cliRatio.end());
    std::sort(guiRatio.begin(), guiRatio.end());

    // numpy on the same samples, in memory (the script times its own computation only).
    const QString raw = tmp.path() + QStringLiteral("/acc.f64");
    {
        QFile f(raw);
        f.open(QIODevice::WriteOnly);
        for (const auto &ch : block->acc)
            f.write(reinterpret_cast<const char *>(ch.data()), qint64(ch.size() * sizeof(double)));
    }
    std::vector<double> y(block->acc[0]);
    y.reserve(n + 1);
    allan::rateToPhaseInPlace(y, tau0);
    QStringList ms;
    for (const auto &row : allan::analyzePhase(y, tau0, options()).rows)
        ms << QString::number(row.m);
    QProcess py;
    py.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral(IMULAB_BENCH_DIR "/oadev_numpy.py"), raw, QStringLiteral("3"),
                                                  QString::number(n), QString::number(tau0), ms.join(QLatin1Char(','))});
    double numpy = 0;
    if (py.waitForFinished(900000) && py.exitCode() == 0)
        numpy = QString::fromUtf8(py.readAllStandardOutput()).split(QLatin1Char('\n')).value(0).toDouble();
    else
        std::printf("numpy baseline failed: %s\n", py.readAllStandardError().constData());

    std::printf("statistics alone (OADEV, 20/decade, CI): %.3f s\n", stats);
    std::printf("imulab-cli allan from the store:         %.3f s; per round %.2f x the statistics, median of %d "
                "(%.2f to %.2f; target <= 1.3)\n",
                cli, cliRatio[kRounds / 2], kRounds, cliRatio.front(), cliRatio.back());
    std::printf("statistics + IEEE 952 fit alone:          %.3f s\n", statsAndFit);
    std::printf("GUI computation from the store (+ fit):   %.3f s; per round %.2f x statistics + fit, median "
                "(%.2f to %.2f; target <= 1.3)\n",
                gui, guiRatio[kRounds / 2], guiRatio.front(), guiRatio.back());
    if (numpy > 0)
        std::printf("numpy OADEV in memory, no intervals:     %.3f s: the CLI end to end is %.1f x faster, the GUI %.1f x "
                    "(target >= 10)\n",
                    numpy, numpy / cli, numpy / gui);
    return 0;
}
