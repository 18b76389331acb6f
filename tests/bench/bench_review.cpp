// Review of a long recording: a 12-hour 100 Hz recording of the virtual IMU is written to a scratch lab
// database, then the Review tab opens it. Reports the time from openRecording() to the drawn overview and
// statistics, and to a zoom down to one second of samples.
// Run: QT_QPA_PLATFORM=offscreen bench_review [hours]
#include "BenchRecording.h"
#include "lab/LabDatabase.h"
#include "review/ReviewView.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <cstdio>

using namespace imulab;

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    const double hours = argc > 1 ? std::atof(argv[1]) : 12;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("review.sqlite"));
    QString error;
    const auto written = bench::writeStaticRecording(path, hours, 3, &error);
    if (!written) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    const qint64 id = *written;
    ui::LabDatabase db;
    db.open(path);
    ui::ReviewView view(&db);
    view.resize(1500, 900);
    view.show();
    QApplication::processEvents();
    QSignalSpy loaded(&view, &ui::ReviewView::spanLoaded);
    QSignalSpy drawn(&view, &ui::ReviewView::detailDrawn);
    QElapsedTimer t;
    t.start();
    view.openRecording(id);
    drawn.wait(120000);
    const double picture = double(t.nsecsElapsed()) / 1e6;
    const int wholePoints = view.detailPoints();
    loaded.wait(120000);
    const double whole = double(t.nsecsElapsed()) / 1e6;
    loaded.clear();
    t.restart();
    view.setSpan(6 * 3600, 6 * 3600 + 1);
    loaded.wait(120000);
    const double zoomed = double(t.nsecsElapsed()) / 1e6;
    std::printf("review of a %.1f h 100 Hz recording (%lld samples): whole recording drawn in %.0f ms (%d min/max "
                "buckets per channel, debounce 60 ms included), its statistics after %.0f ms; one second of samples "
                "with statistics in %.0f ms (%d samples)\n",
                hours, static_cast<long long>(hours * 360000), picture, wholePoints, whole, zoomed, view.detailPoints());
    return 0;
}
