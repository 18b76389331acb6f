// The ASD plot of a vibration profile, offscreen: log-log axes with units, the profile with its
// plateaus and tolerance lines, the sweep ranges shaded, a control spectrum with its out-of-tolerance
// lines marked, and an export.
#include "Translations.h"
#include "analysis/vibration/Presets.h"
#include "vibration/AsdPlot.h"

#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

using namespace imulab;

namespace {
QCPAbstractPlottable *named(QCustomPlot *plot, const QString &start)
{
    for (int i = 0; i < plot->plottableCount(); ++i)
        if (plot->plottable(i)->name().startsWith(start))
            return plot->plottable(i);
    return nullptr;
}

int sweepRanges(QCustomPlot *plot)
{
    int n = 0;
    for (int i = 0; i < plot->itemCount(); ++i)
        n += plot->item(i)->objectName() == QLatin1String("sweep-range");
    return n;
}
} // namespace

class TestAsdPlot : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QCOMPARE(ui::installTranslations(QLocale(QLocale::English)), QStringLiteral("en")); }

    void outlineStepsAtTheBands()
    {
        QVector<double> f, asd;
        ui::AsdPlot::outline(vibration::paperEndurance(), 1.0, false, f, asd);
        // 15, 45↑, 60↓, 300↑, 400↓, 1400↑, 1600↓, 2000: two points at every band edge.
        QCOMPARE(f.size(), 14);
        QCOMPARE(f[1], 45.0);
        QCOMPARE(asd[1], 0.04);
        QCOMPARE(f[2], 45.0);
        QCOMPARE(asd[2], 0.1);
        QCOMPARE(asd[6], 0.266);
        QCOMPARE(asd.back(), 0.04);
        // The lower outline is the background: no plateau.
        ui::AsdPlot::outline(vibration::paperEndurance(), 0.5, true, f, asd);
        for (double a : asd)
            QCOMPARE(a, 0.02);
    }

    void drawsProfileTolerancesAndBands()
    {
        ui::AsdPlot plot;
        plot.resize(800, 500);
        plot.setProfile(vibration::paperEndurance());
        QCustomPlot *p = plot.plot();
        QCOMPARE(p->xAxis->scaleType(), QCPAxis::stLogarithmic);
        QCOMPARE(p->yAxis->scaleType(), QCPAxis::stLogarithmic);
        QVERIFY(p->xAxis->label().contains("[Hz]"));
        QVERIFY(p->yAxis->label().contains("[g²/Hz]"));
        QVERIFY(named(p, "paper-endurance: 12.17 g rms"));
        QVERIFY(named(p, "alarm ±3 dB"));
        QVERIFY(named(p, "abort ±6 dB"));
        QCOMPARE(sweepRanges(p), 3);
        // The abort line above the highest plateau, 6 dB: 0.266 × 10^0.6.
        auto *abort = dynamic_cast<QCPCurve *>(named(p, "abort"));
        QVERIFY(abort);
        double top = 0;
        for (auto it = abort->data()->constBegin(); it != abort->data()->constEnd(); ++it)
            top = std::max(top, it->value);
        QVERIFY(std::abs(top - 0.266 * std::pow(10.0, 0.6)) < 1e-12);
        QVERIFY(p->xAxis->range().lower < 15 && p->xAxis->range().upper > 2000);
        QVERIFY(p->yAxis->range().upper > top);
        QVERIFY(!plot.comparison());
    }

    void marksControlLinesOutOfTolerance()
    {
        ui::AsdPlot plot;
        plot.setProfile(vibration::paperFunctional());
        vibration::ControlSpectrum c;
        for (int f = 20; f <= 2000; f += 20)
            c.lines.push_back({double(f), 0.04});
        c.lines[4].asd = 0.04 * std::pow(10.0, 0.4);   // 100 Hz, +4 dB: alarm
        c.lines[30].asd = 0.04 * std::pow(10.0, -0.8); // 620 Hz, −8 dB: abort
        c.lines[40].asd = 0.04 * std::pow(10.0, 0.7);  // 820 Hz, +7 dB: abort
        plot.setControl(c);
        QCustomPlot *p = plot.plot();
        QVERIFY(plot.comparison());
        QVERIFY(named(p, "control: "));
        auto *alarm = dynamic_cast<QCPGraph *>(named(p, "beyond alarm"));
        auto *abort = dynamic_cast<QCPGraph *>(named(p, "beyond abort"));
        QVERIFY(alarm && abort);
        QCOMPARE(alarm->name(), QStringLiteral("beyond alarm: 1 line"));
        QCOMPARE(abort->name(), QStringLiteral("beyond abort: 2 lines"));
        QCOMPARE(alarm->data()->size(), 1);
        QCOMPARE(abort->data()->size(), 2);
        QCOMPARE(alarm->data()->constBegin()->key, 100.0);
        QCOMPARE(abort->data()->constBegin()->key, 620.0);
        // Removed again: no marks.
        plot.setControl(std::nullopt);
        QVERIFY(!named(p, "beyond"));
        QVERIFY(!named(p, "control"));
    }

    void exports()
    {
        ui::AsdPlot plot;
        plot.resize(800, 500);
        plot.setProfile(vibration::paperFunctional());
        QTemporaryDir dir;
        QString error;
        QVERIFY2(plot.exportTo(dir.filePath("asd.png"), &error), qPrintable(error));
        QVERIFY(QFileInfo(dir.filePath("asd.png")).size() > 1000);
        QVERIFY(!plot.exportTo(dir.filePath("asd.bmp"), &error));
        QVERIFY(error.contains("unknown plot format"));
    }
};

QTEST_MAIN(TestAsdPlot)
#include "tst_asdplot.moc"
