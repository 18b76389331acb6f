// The profile model: validation messages, the f:P list, and the JSON a step's parameters hold.
#include "analysis/vibration/Presets.h"
#include "analysis/vibration/ProfileJson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

using namespace imulab::vibration;

namespace {
Profile valid()
{
    Profile p;
    p.name = QStringLiteral("test");
    p.description = QStringLiteral("a tailored 810 profile");
    p.breakpoints = {{20, 0.01}, {80, 0.04}, {350, 0.04}, {2000, 0.0025}};
    p.broadbandSweepRateHzPerS = 1.5;
    p.narrowBands = {{100, 120, 0.2, 0.1}};
    p.sineSweeps = {{5, 500, 1.5, 1.0, SweepMode::Logarithmic}, {10, 20, 0.5, 0.25, SweepMode::Linear}};
    p.tolerances = {2.5, 5.5, 0.15};
    p.sectionDurationS = 3600;
    return p;
}

bool mentions(const QStringList &errors, const QString &text)
{
    for (const QString &e : errors)
        if (e.contains(text))
            return true;
    return false;
}
} // namespace

class TestVibrationProfile : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void validProfileHasNoErrors()
    {
        QVERIFY2(validate(valid()).isEmpty(), qPrintable(validate(valid()).join('\n')));
        for (const QString &name : presetNames())
            for (const Profile &p : preset(name))
                QVERIFY2(validate(p).isEmpty(), qPrintable(name));
        QVERIFY(preset(QStringLiteral("nope")).empty());
    }

    void validationErrors_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("one breakpoint") << 0 << "at least two ASD breakpoints, it has 1";
        QTest::newRow("not increasing") << 1 << "breakpoint 3: 60 Hz does not follow 80 Hz";
        QTest::newRow("zero frequency") << 2 << "breakpoint 1: the frequency 0 Hz is not positive";
        QTest::newRow("negative asd") << 3 << "breakpoint 2: the ASD -0.04 g²/Hz is not positive";
        QTest::newRow("band outside") << 4 << "narrow band 1: 1900–2100 Hz is outside the profile's 20–2000 Hz";
        QTest::newRow("band reversed") << 5 << "narrow band 1: 120–100 Hz is not a band";
        QTest::newRow("bands overlap") << 6 << "narrow band 2 (110–130 Hz) overlaps narrow band 1 (100–120 Hz)";
        QTest::newRow("band rate") << 7 << "narrow band 1: the sweep rate 0 Hz/s is not positive";
        QTest::newRow("sine same f") << 8 << "sine sweep 1: 5 → 5 Hz is not a sweep";
        QTest::newRow("sine amplitude") << 9 << "sine sweep 2: the amplitude 0 g is not positive";
        QTest::newRow("tolerances") << 10 << "0 < alarm ≤ abort, got alarm ±6 dB and abort ±3 dB";
        QTest::newRow("grms tolerance") << 11 << "the g-rms tolerance ±150 % is not between 0 and 100 %";
        QTest::newRow("broadband rate") << 12 << "the broadband sweep rate -1 Hz/s is not positive";
        QTest::newRow("log sine rate") << 13 << "sine sweep 1: the sweep rate 0 oct/min is not positive";
    }
    void validationErrors()
    {
        QFETCH(int, which);
        QFETCH(QString, message);
        Profile p = valid();
        switch (which) {
        case 0: p.breakpoints.resize(1); break;
        case 1: p.breakpoints[2].frequencyHz = 60; break;
        case 2: p.breakpoints[0].frequencyHz = 0; break;
        case 3: p.breakpoints[1].asd = -0.04; break;
        case 4: p.narrowBands[0] = {1900, 2100, 0.1, 1}; break;
        case 5: p.narrowBands[0] = {120, 100, 0.1, 1}; break;
        case 6: p.narrowBands.push_back({110, 130, 0.1, 1}); break;
        case 7: p.narrowBands[0].sweepRateHzPerS = 0; break;
        case 8: p.sineSweeps[0].f2Hz = 5; break;
        case 9: p.sineSweeps[1].amplitudeG = 0; break;
        case 10: p.tolerances = {6, 3, 0.1}; break;
        case 11: p.tolerances.grmsFraction = 1.5; break;
        case 12: p.broadbandSweepRateHzPerS = -1; break;
        case 13: p.sineSweeps[0].rate = 0; break;
        }
        const QStringList errors = validate(p);
        QVERIFY2(mentions(errors, message), qPrintable(errors.join('\n')));
    }

    void breakpointList()
    {
        QString error;
        const auto b = parseBreakpoints(QStringLiteral("20:0.01, 80:0.04,2000:4e-2"), &error);
        QVERIFY(b);
        QCOMPARE(int(b->size()), 3);
        QCOMPARE((*b)[1].frequencyHz, 80.0);
        QCOMPARE((*b)[2].asd, 0.04);
        QVERIFY(!parseBreakpoints(QStringLiteral("20:0.01,80"), &error));
        QVERIFY2(error.contains("item 2, '80'"), qPrintable(error));
        QVERIFY(!parseBreakpoints(QStringLiteral("20:x"), &error));
        QVERIFY(!parseBreakpoints(QString(), &error));
    }

    void jsonRoundTrip()
    {
        const Profile p = valid();
        const QJsonObject o = toJson(p);
        // Through text, as the store keeps it.
        const QJsonObject back = QJsonDocument::fromJson(QJsonDocument(o).toJson()).object();
        QString error;
        const auto q = profileFromJson(back, &error);
        QVERIFY2(q, qPrintable(error));
        QCOMPARE(q->name, p.name);
        QCOMPARE(q->description, p.description);
        QCOMPARE(int(q->breakpoints.size()), int(p.breakpoints.size()));
        for (std::size_t i = 0; i < p.breakpoints.size(); ++i) {
            QCOMPARE(q->breakpoints[i].frequencyHz, p.breakpoints[i].frequencyHz);
            QCOMPARE(q->breakpoints[i].asd, p.breakpoints[i].asd);
        }
        QCOMPARE(q->broadbandSweepRateHzPerS, p.broadbandSweepRateHzPerS);
        QCOMPARE(q->narrowBands[0].fHiHz, 120.0);
        QCOMPARE(q->narrowBands[0].sweepRateHzPerS, 0.1);
        QCOMPARE(int(q->sineSweeps.size()), 2);
        QVERIFY(q->sineSweeps[0].mode == SweepMode::Logarithmic);
        QVERIFY(q->sineSweeps[1].mode == SweepMode::Linear);
        QCOMPARE(q->sineSweeps[1].rate, 0.25);
        QCOMPARE(q->tolerances.abortDb, 5.5);
        QCOMPARE(q->tolerances.grmsFraction, 0.15);
        QCOMPARE(q->sectionDurationS, p.sectionDurationS);
        // The same object again: nothing lost, nothing added.
        QCOMPARE(toJson(*q), o);
    }

    void jsonKeys()
    {
        const QJsonObject o = toJson(valid());
        QCOMPARE(o.value("breakpoints").toArray().first().toObject().value("asd_g2_per_hz").toDouble(), 0.01);
        QCOMPARE(o.value("narrow_bands").toArray().first().toObject().value("f_lo_hz").toDouble(), 100.0);
        QCOMPARE(o.value("sine_sweeps").toArray()[0].toObject().value("rate_oct_per_min").toDouble(), 1.0);
        QCOMPARE(o.value("sine_sweeps").toArray()[1].toObject().value("rate_hz_per_s").toDouble(), 0.25);
        QCOMPARE(o.value("sine_sweeps").toArray()[1].toObject().value("mode").toString(), QStringLiteral("linear"));
        QCOMPARE(o.value("tolerances").toObject().value("alarm_db").toDouble(), 2.5);
        QCOMPARE(o.value("broadband_sweep_rate_hz_per_s").toDouble(), 1.5);
        QCOMPARE(o.value("section_duration_s").toDouble(), 3600.0);
        Profile bare = valid();
        bare.broadbandSweepRateHzPerS.reset();
        bare.sectionDurationS.reset();
        QVERIFY(!toJson(bare).contains("broadband_sweep_rate_hz_per_s"));
        QVERIFY(!toJson(bare).contains("section_duration_s"));
    }

    void jsonErrors()
    {
        QString error;
        QVERIFY(!profileFromJson(QJsonObject{}, &error));
        QVERIFY2(error.contains("'breakpoints' is missing"), qPrintable(error));

        QJsonObject o = toJson(valid());
        QJsonArray b = o.value("breakpoints").toArray();
        b[1] = QJsonObject{{"f_hz", 80}};
        o.insert("breakpoints", b);
        QVERIFY(!profileFromJson(o, &error));
        QVERIFY2(error.contains("breakpoint 2: 'asd_g2_per_hz' is missing"), qPrintable(error));

        o = toJson(valid());
        QJsonArray s = o.value("sine_sweeps").toArray();
        QJsonObject s0 = s[0].toObject();
        s0.insert("mode", "exponential");
        s[0] = s0;
        o.insert("sine_sweeps", s);
        QVERIFY(!profileFromJson(o, &error));
        QVERIFY2(error.contains("'mode' is 'exponential'"), qPrintable(error));

        // Well-formed but invalid: the validation's own message.
        o = toJson(valid());
        o.insert("tolerances", QJsonObject{{"alarm_db", 9}});
        QVERIFY(!profileFromJson(o, &error));
        QVERIFY2(error.contains("alarm ±9 dB and abort ±6 dB"), qPrintable(error));

        // Tolerances left out: the defaults.
        o.remove("tolerances");
        const auto q = profileFromJson(o, &error);
        QVERIFY2(q, qPrintable(error));
        QCOMPARE(q->tolerances.alarmDb, 3.0);
        QCOMPARE(q->tolerances.abortDb, 6.0);
        QCOMPARE(q->tolerances.grmsFraction, 0.1);
    }
};

QTEST_GUILESS_MAIN(TestVibrationProfile)
#include "tst_vibration_profile.moc"
