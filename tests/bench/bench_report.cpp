// The campaign report, end to end: a campaign of the virtual unit run unattended (the paper's
// template by default: two 12 h static recordings, 18 h of vibration, every signal-test run), then
// `imulab-cli report --session 1 -o report.pdf` timed as a process, and inside one process the two
// halves: gathering the document from the store and drawing the PDF (issue: the full campaign
// report in under 5 s).
// Run: build/tests/bench/bench_report [paper|quick] [copy.pdf]   (the last report is kept as copy.pdf)
#include "report/CampaignReport.h"
#include "report/PdfReport.h"
#include "store/Database.h"
#include "store/RecordingReader.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace imulab;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

bool cli(const QStringList &args, QByteArray *out = nullptr)
{
    QProcess p;
    p.start(QStringLiteral(IMULAB_CLI_PATH), args);
    if (!p.waitForFinished(3600000) || p.exitCode() != 0) {
        std::fprintf(stderr, "imulab-cli %s failed: %s\n", qPrintable(args.join(QLatin1Char(' '))), p.readAllStandardError().constData());
        return false;
    }
    if (out)
        *out = p.readAllStandardOutput();
    return true;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR"))
        qputenv("XDG_RUNTIME_DIR", QDir::tempPath().toLocal8Bit());
    QApplication app(argc, argv);
    const QString templ = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("paper");
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
    QByteArray out;
    const double s0 = now();
    if (!cli({"campaign", "new", "--unit", "BENCH-1", "--template", templ, "--db", db}, &out) ||
        !cli({"campaign", "run", "1", "--sim", "paper", "--time-factor", "0", "--db", db}))
        return 1;
    std::printf("%s campaign run unattended on the virtual unit: %.1f s (setup, not timed below)\n", qPrintable(templ), now() - s0);

    constexpr int kRounds = 5;
    std::vector<double> process, gather, draw;
    int pages = 0;
    qint64 bytes = 0;
    for (int r = 0; r < kRounds; ++r) {
        const double t0 = now();
        if (!cli({"report", "--session", "1", "-o", dir.filePath(QStringLiteral("report.pdf")), "--db", db}))
            return 1;
        process.push_back(now() - t0);
        QString error;
        const auto c = store::openForReading(db, &error);
        if (!c) {
            std::fprintf(stderr, "%s\n", qPrintable(error));
            return 1;
        }
        const double t1 = now();
        const auto doc = report::campaignReport(*c, 1, {}, &error);
        const double t2 = now();
        const auto pdf = doc ? report::renderPdf(*doc, report::Paper::A4, &error) : std::nullopt;
        const double t3 = now();
        if (!pdf) {
            std::fprintf(stderr, "report failed: %s\n", qPrintable(error));
            return 1;
        }
        gather.push_back(t2 - t1);
        draw.push_back(t3 - t2);
        pages = pdf->pages;
        bytes = pdf->pdf.size();
    }
    if (argc > 2) {
        QFile::remove(QString::fromLocal8Bit(argv[2]));
        QFile::copy(dir.filePath(QStringLiteral("report.pdf")), QString::fromLocal8Bit(argv[2]));
    }
    std::printf("report of the %s campaign: %d pages, %.0f kB\n", qPrintable(templ), pages, double(bytes) / 1e3);
    std::printf("imulab-cli report, as a process:  median %.2f s of %d (%.2f to %.2f; target < 5 s)\n", median(process), kRounds,
                *std::min_element(process.begin(), process.end()), *std::max_element(process.begin(), process.end()));
    std::printf("  gathering the document from the store: median %.3f s\n", median(gather));
    std::printf("  drawing the PDF (two passes):         median %.3f s\n", median(draw));
    return 0;
}
