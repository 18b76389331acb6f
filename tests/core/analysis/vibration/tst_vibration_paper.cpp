// The paper's profiles (De Pasquale & Somà 2010, Tables 2–3) as published, and the figures the
// reference doc (VIBRATION_AND_SIGNAL_TESTS.md §4) derives from them, to the doc's precision.
#include "analysis/vibration/Presets.h"
#include "analysis/vibration/ProfileFigures.h"

#include <QTest>

#include <cmath>

using namespace imulab::vibration;

namespace {
/// `v` rounded to `decimals` is `expected`, as the doc's table prints it.
bool shownAs(double v, double expected, int decimals)
{
    const double scale = std::pow(10.0, decimals);
    return std::abs(std::round(v * scale) - std::round(expected * scale)) < 0.5;
}
#define QVERIFY_SHOWN(v, expected, decimals)                                                                                     \
    QVERIFY2(shownAs((v), (expected), (decimals)),                                                                               \
             qPrintable(QStringLiteral("%1, not %2").arg(double(v), 0, 'f', 6).arg(double(expected))))

QString joined(const QStringList &l) { return l.join(QLatin1Char('\n')); }
} // namespace

class TestVibrationPaper : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void tablesAsPublished()
    {
        const Profile f = paperFunctional(), e = paperEndurance();
        QCOMPARE(f.fMinHz(), 15.0);
        QCOMPARE(f.fMaxHz(), 2000.0);
        QCOMPARE(f.breakpoints.front().asd, 0.040);
        QCOMPARE(*f.broadbandSweepRateHzPerS, 3.684);
        QCOMPARE(*e.broadbandSweepRateHzPerS, 0.100); // not "fixed" to the 0.1103 a pass would need
        QCOMPARE(int(f.narrowBands.size()), 3);
        QCOMPARE(f.narrowBands[0].asd, 0.100);
        QCOMPARE(f.narrowBands[1].asd, 0.172);
        QCOMPARE(e.narrowBands[2].asd, 0.266);
        QCOMPARE(e.narrowBands[2].fLoHz, 1400.0);
        QCOMPARE(e.narrowBands[2].fHiHz, 1600.0);
        QCOMPARE(e.narrowBands[1].sweepRateHzPerS, 0.445);
        QCOMPARE(f.narrowBands[0].sweepRateHzPerS, 0.067);
        QCOMPARE(*f.sectionDurationS, 1800.0);
        QCOMPARE(*e.sectionDurationS, 18000.0);
        // Three axes × (30 min + 5 h + 30 min) = 18 h (Table 3).
        QCOMPARE(3 * (2 * *f.sectionDurationS + *e.sectionDurationS), 18 * 3600.0);
        QCOMPARE(int(preset(QStringLiteral("paper")).size()), 2);
        QCOMPARE(preset(QStringLiteral("paper"))[1].name, QStringLiteral("paper-endurance"));
    }

    void broadbandAloneIs891()
    {
        for (const Profile &p : preset(QStringLiteral("paper"))) {
            const auto fig = computeFigures(p);
            QVERIFY_SHOWN(fig.grmsBroadband * fig.grmsBroadband, 79.4, 1);
            QVERIFY_SHOWN(fig.grmsBroadband, 8.91, 2);
        }
    }

    void compositeFigures()
    {
        const auto f = computeFigures(paperFunctional()), e = computeFigures(paperEndurance());
        QVERIFY_SHOWN(f.grms * f.grms, 119.9, 1);
        QVERIFY_SHOWN(f.grms, 10.95, 2);
        QVERIFY_SHOWN(e.grms * e.grms, 148.1, 1);
        QVERIFY_SHOWN(e.grms, 12.17, 2);
        QCOMPARE(int(f.bands.size()), 3);
        QVERIFY_SHOWN(f.bands[0].grms, 1.22, 2);
        QVERIFY_SHOWN(f.bands[1].grms, 4.15, 2);
        QVERIFY_SHOWN(f.bands[2].grms, 5.87, 2);
        QVERIFY_SHOWN(e.bands[0].grms, 1.22, 2);
        QVERIFY_SHOWN(e.bands[1].grms, 5.16, 2);
        QVERIFY_SHOWN(e.bands[2].grms, 7.29, 2);
        QCOMPARE(e.bands[1].fLoHz, 300.0);
        QVERIFY_SHOWN(f.displacementRmsM * 1e3, 0.50, 2);
        QVERIFY_SHOWN(f.displacementPeakToPeakM * 1e3, 3.0, 1);
        QVERIFY_SHOWN(e.displacementRmsM * 1e3, 0.50, 2);
        QVERIFY_SHOWN(f.velocityRmsMPerS, 0.087, 3);
        QVERIFY_SHOWN(e.velocityRmsMPerS, 0.088, 3);
    }

    void instantaneous()
    {
        const Profile f = paperFunctional(), e = paperEndurance();
        QVERIFY_SHOWN(instantaneousGrms(f, 5), 9.00, 2);
        QVERIFY_SHOWN(instantaneousGrms(f, 10), 9.09, 2);
        QVERIFY_SHOWN(instantaneousGrms(f, 20), 9.25, 2);
        QVERIFY_SHOWN(instantaneousGrms(e, 5), 9.05, 2);
        QVERIFY_SHOWN(instantaneousGrms(e, 10), 9.19, 2);
        QVERIFY_SHOWN(instantaneousGrms(e, 20), 9.45, 2);
    }

    void sweeps()
    {
        const auto f = computeFigures(paperFunctional()), e = computeFigures(paperEndurance());
        QCOMPARE(int(f.sweeps.size()), 4); // broadband, then the three bands
        QVERIFY(f.sweeps[0].kind == SweepFigure::Kind::Broadband);
        QVERIFY_SHOWN(f.sweeps[0].oneWaySeconds, 538.8, 1);
        QVERIFY_SHOWN(*f.sweeps[0].sweepsPerSection, 3.34, 2);
        QVERIFY_SHOWN(e.sweeps[0].oneWaySeconds, 19850, 0);
        QVERIFY_SHOWN(*e.sweeps[0].sweepsPerSection, 0.91, 2);
        QVERIFY_SHOWN(f.sweeps[1].oneWaySeconds, 223.9, 1);
        QVERIFY_SHOWN(f.sweeps[2].oneWaySeconds, 224.7, 1);
        QVERIFY_SHOWN(f.sweeps[3].oneWaySeconds, 224.7, 1);
        QVERIFY_SHOWN(*f.sweeps[2].sweepsPerSection, 8.0, 1);
        QVERIFY_SHOWN(*e.sweeps[2].sweepsPerSection, 80.1, 1);
        // A plan's own duration replaces the profile's: a 5 h section at the functional rates.
        const auto longer = computeFigures(paperFunctional(), 18000.0);
        QVERIFY_SHOWN(*longer.sweeps[0].sweepsPerSection, 33.41, 2);
    }

    void sweepRateWarnings()
    {
        const auto e = computeFigures(paperEndurance());
        // The endurance broadband rate: one pass does not fit 5 h; shown, not corrected.
        QCOMPARE(e.warnings.size(), 1);
        const QString w = e.warnings.first();
        QVERIFY2(w.contains("broadband 15 Hz–2000 Hz at 0.1 Hz/s"), qPrintable(w));
        QVERIFY2(w.contains("19850 s (5.51 h)"), qPrintable(w));
        QVERIFY2(w.contains("only 0.91 of a pass"), qPrintable(w));
        QVERIFY2(w.contains("at least 0.1103 Hz/s"), qPrintable(w));
        QVERIFY2(w.contains("ends at 1815 Hz"), qPrintable(w));
        QVERIFY2(w.contains("not normally swept"), qPrintable(w));
        // The functional one: 3.34 passes in 30 min. The narrow bands (8.0 and 80.1) fit.
        const auto f = computeFigures(paperFunctional());
        QCOMPARE(f.warnings.size(), 1);
        QVERIFY2(f.warnings.first().contains("holds 3.34 one-way passes of 538.8 s"), qPrintable(joined(f.warnings)));
        // Without a section duration nothing is judged.
        Profile bare = paperEndurance();
        bare.sectionDurationS.reset();
        QVERIFY(computeFigures(bare).warnings.isEmpty());
        QVERIFY(!computeFigures(bare).sweeps[0].sweepsPerSection);
        // The rate a pass needs is enough: no warning then.
        Profile fixed = paperEndurance();
        fixed.broadbandSweepRateHzPerS = 1985.0 / 18000.0;
        QVERIFY2(computeFigures(fixed).warnings.isEmpty(), qPrintable(joined(computeFigures(fixed).warnings)));
    }

    void narrowBandBelowBackgroundWarns()
    {
        Profile p = paperFunctional();
        p.narrowBands[0].asd = 0.02;
        const auto fig = computeFigures(p);
        QVERIFY2(fig.warnings.join('\n').contains(
                     "narrow band 45 Hz–60 Hz at 0.02 g²/Hz is below the broadband level (up to 0.04 g²/Hz)"),
                 qPrintable(joined(fig.warnings)));
    }

    void formatting()
    {
        QCOMPARE(formatFigure(19850), QStringLiteral("19850"));
        QCOMPARE(formatFigure(538.83), QStringLiteral("538.8"));
        QCOMPARE(formatFigure(0.110278), QStringLiteral("0.1103"));
        QCOMPARE(formatFigure(8.9106), QStringLiteral("8.911"));
        QCOMPARE(formatFigure(0.0), QStringLiteral("0"));
        QCOMPARE(formatFigure(15), QStringLiteral("15"));
        QCOMPARE(formatFigure(0.1), QStringLiteral("0.1"));
        QCOMPARE(formatFigure(3.684), QStringLiteral("3.684"));
    }
};

QTEST_GUILESS_MAIN(TestVibrationPaper)
#include "tst_vibration_paper.moc"
