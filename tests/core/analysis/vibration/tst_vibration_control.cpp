// A controller's control spectrum: the CSV (header, comments, separators, bad rows with their line
// numbers, nothing from a failed file) and its comparison with a profile (dB per line, alarm and
// abort lines, g-rms within tolerance).
#include "analysis/vibration/ControlSpectrum.h"
#include "analysis/vibration/Presets.h"
#include "analysis/vibration/ProfileFigures.h"

#include "TestSupport.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imulab::vibration;
using imulab::test::writeFile;

namespace {
Profile flat()
{
    Profile p;
    p.breakpoints = {{20, 0.04}, {2000, 0.04}};
    return p;
}

/// Lines every 10 Hz from 20 to 2000 Hz at `level`, as a controller exports them.
QByteArray spectrum(double level, const char *separator = ",")
{
    QByteArray out = "# control spectrum, channel 1\nf;ASD\n";
    out.replace(';', separator);
    for (int f = 20; f <= 2000; f += 10)
        out += QByteArray::number(f) + separator + QByteArray::number(level, 'g', 17) + '\n';
    return out;
}
} // namespace

class TestVibrationControl : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void readsHeaderCommentsAndSeparators()
    {
        QTemporaryDir dir;
        for (const char *sep : {",", ";", "\t"}) {
            QString error;
            const auto c = readControlSpectrum(writeFile(dir, QStringLiteral("c.csv"), spectrum(0.04, sep)), &error);
            QVERIFY2(c, qPrintable(error));
            QCOMPARE(int(c->lines.size()), 199);
            QCOMPARE(c->lines.front().frequencyHz, 20.0);
            QCOMPARE(c->lines.back().asd, 0.04);
            QCOMPARE(c->fileLines.front(), qint64(3)); // after the comment and the header
        }
        // No header: the first two columns.
        QString error;
        const auto c = readControlSpectrum(writeFile(dir, QStringLiteral("n.csv"), "20,0.01\n40,0.02\n80,0.04\n"), &error);
        QVERIFY2(c, qPrintable(error));
        QCOMPARE(c->lines[2].asd, 0.04);
        // Named columns in another order.
        const auto d = readControlSpectrum(writeFile(dir, QStringLiteral("o.csv"), "asd,f_hz\n0.01,20\n0.02,40\n"), &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->lines[1].frequencyHz, 40.0);
    }

    void badRowsAreNumberedAndNothingReturned()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("bad.csv"),
                                       "f,asd\n"       // 1
                                       "20,0.04\n"     // 2
                                       "# a comment\n" // 3
                                       "40,0\n"        // 4 ASD not positive
                                       "30,0.04\n"     // 5 not increasing
                                       "-5,0.04\n"     // 6 frequency not positive
                                       "60,0.04\n");   // 7
        QString error;
        QVERIFY(!readControlSpectrum(path, &error));
        const QStringList lines = error.split('\n');
        QCOMPARE(lines.size(), 3);
        QVERIFY2(lines[0].startsWith(path + ":4: the ASD 0 g²/Hz is not positive"), qPrintable(error));
        QVERIFY2(lines[1].startsWith(path + ":5: 30 Hz does not follow 40 Hz"), qPrintable(error));
        QVERIFY2(lines[2].startsWith(path + ":6: the frequency -5 Hz is not positive"), qPrintable(error));
        // A cell that is not a number: the table reader's own line-numbered message.
        const QString text = writeFile(dir, QStringLiteral("text.csv"), "f,asd\n20,0.04\n40,abc\n");
        QVERIFY(!readControlSpectrum(text, &error));
        QVERIFY2(error.startsWith(text + ":3:"), qPrintable(error));
        QVERIFY(!readControlSpectrum(dir.filePath(QStringLiteral("missing.csv")), &error));
        QVERIFY(!readControlSpectrum(writeFile(dir, QStringLiteral("one.csv"), "f,asd\n20,0.04\n"), &error));
        QVERIFY2(error.contains("at least two lines"), qPrintable(error));
    }

    void matchingControlIsWithin()
    {
        QTemporaryDir dir;
        QString error;
        const auto c = readControlSpectrum(writeFile(dir, QStringLiteral("c.csv"), spectrum(0.04)), &error);
        QVERIFY(c);
        const auto r = compareControl(flat(), *c);
        QCOMPARE(r.alarmLines, 0);
        QCOMPARE(r.abortLines, 0);
        QCOMPARE(r.outsideLines, 0);
        QVERIFY(r.grmsWithin);
        QVERIFY(std::abs(r.controlGrms - std::sqrt(0.04 * 1980)) < 1e-12);
        QCOMPARE(r.lines[5].deviationDb, 0.0);
    }

    void deviationsAlarmAndAbort()
    {
        // +4 dB everywhere: every line beyond the ±3 dB alarm, none beyond ±6 dB; g-rms 1.585× the profile's.
        ControlSpectrum c;
        for (int f = 20; f <= 2000; f += 10)
            c.lines.push_back({double(f), 0.04 * std::pow(10.0, 0.4)});
        auto r = compareControl(flat(), c);
        QCOMPARE(r.alarmLines, 199);
        QCOMPARE(r.abortLines, 0);
        QVERIFY(std::abs(r.lines[0].deviationDb - 4.0) < 1e-12);
        QVERIFY(!r.grmsWithin);
        QVERIFY(std::abs(r.controlGrms / r.referenceGrmsHigh - std::pow(10.0, 0.2)) < 1e-12);
        // One line 7 dB low: an abort line, the worst one; another 3.5 dB high: an alarm line.
        for (auto &l : c.lines)
            l.asd = 0.04;
        c.lines[10].asd = 0.04 * std::pow(10.0, -0.7);
        c.lines[20].asd = 0.04 * std::pow(10.0, 0.35);
        r = compareControl(flat(), c);
        QCOMPARE(r.abortLines, 1);
        QCOMPARE(r.alarmLines, 1);
        QVERIFY(r.lines[10].verdict == LineCheck::Verdict::Abort);
        QVERIFY(r.lines[20].verdict == LineCheck::Verdict::Alarm);
        QVERIFY(r.lines[11].verdict == LineCheck::Verdict::Within);
        QVERIFY(std::abs(r.worstDeviationDb + 7.0) < 1e-12);
        QCOMPARE(r.worstFrequencyHz, 120.0);
        QVERIFY(r.grmsWithin); // two lines do not move the overall level by 10 %
        // The tolerances are the profile's: at ±8 dB abort the low line is only an alarm.
        Profile wide = flat();
        wide.tolerances.abortDb = 8;
        QCOMPARE(compareControl(wide, c).abortLines, 0);
        QCOMPARE(compareControl(wide, c).alarmLines, 2);
    }

    void grmsTolerance()
    {
        // 0.04·1.2 = +20 % in g² → +9.54 % in g-rms: within ±10 %; 0.04·1.25 → +11.8 %: not.
        ControlSpectrum c;
        for (int f = 20; f <= 2000; f += 10)
            c.lines.push_back({double(f), 0.04 * 1.2});
        QVERIFY(compareControl(flat(), c).grmsWithin);
        for (auto &l : c.lines)
            l.asd = 0.04 * 1.25;
        QVERIFY(!compareControl(flat(), c).grmsWithin);
        for (auto &l : c.lines)
            l.asd = 0.04 * 0.8; // −10.6 %
        QVERIFY(!compareControl(flat(), c).grmsWithin);
    }

    void narrowBandRangeAcceptsBackgroundToBand()
    {
        // Inside a swept band's range a snapshot may show the background or the band's level.
        const Profile p = paperFunctional();
        ControlSpectrum c;
        for (double f : {15.0, 50.0, 55.0, 59.0, 350.0, 1500.0, 2000.0})
            c.lines.push_back({f, 0.04});
        c.lines[2].asd = 0.1;                       // the band at 55 Hz
        c.lines[3].asd = 0.1 * std::pow(10, 0.5);   // 5 dB over the band's level
        c.lines[4].asd = 0.04 * std::pow(10, -0.4); // 4 dB under the background in 300–400 Hz
        const auto r = compareControl(p, c);
        QVERIFY(r.lines[1].verdict == LineCheck::Verdict::Within);
        QCOMPARE(r.lines[2].deviationDb, 0.0);
        QVERIFY(std::abs(r.lines[3].deviationDb - 5.0) < 1e-12);
        QVERIFY(r.lines[3].verdict == LineCheck::Verdict::Alarm);
        QVERIFY(std::abs(r.lines[4].deviationDb + 4.0) < 1e-12);
        QCOMPARE(r.lines[3].upperAsd, 0.1);
        QCOMPARE(r.lines[3].lowerAsd, 0.04);
        // The g-rms band: background × 0.9 to envelope × 1.1.
        QVERIFY(std::abs(r.grmsLowLimit - 0.9 * std::sqrt(0.04 * 1985)) < 1e-9);
        QVERIFY(std::abs(r.grmsHighLimit - 1.1 * computeFigures(p).grms) < 1e-9);
    }

    void partialCoverage()
    {
        ControlSpectrum c;
        for (double f : {10.0, 100.0, 1000.0})
            c.lines.push_back({f, 0.04});
        const auto r = compareControl(flat(), c);
        QCOMPARE(r.outsideLines, 1);
        QVERIFY(r.lines[0].verdict == LineCheck::Verdict::Outside);
        QCOMPARE(r.overlapLoHz, 20.0);
        QCOMPARE(r.overlapHiHz, 1000.0);
        QVERIFY(std::abs(r.controlGrms - std::sqrt(0.04 * 980)) < 1e-12);
        QVERIFY(r.grmsWithin);
        QCOMPARE(r.notes.size(), 1);
        QVERIFY2(r.notes.first().contains("covers 20–1000 Hz of the profile's 20–2000 Hz"), qPrintable(r.notes.first()));
    }
};

QTEST_GUILESS_MAIN(TestVibrationControl)
#include "tst_vibration_control.moc"
