// A signal-test run (paper §5.3) read by the virtual unit and measured: the commanded motion seen
// through the unit's 5 Hz front end, the amplitude error the model predicts, the cross-axis ratio
// its cross-coupling gives, a sweep found without a trigger and read window by window through the
// response, its flatness from the response at its ends, a damaged unit's
// harmonics and modulation, the reference accelerometer's gain and lag, and no figures for a unit that saw no motion.
#include "procedure/CampaignTemplate.h"
#include "procedure/SignalRun.h"
#include "sim/Presets.h"
#include "sim/ReferenceAccelerometer.h"
#include "sim/VirtualImu.h"
#include "units/Units.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>

using namespace imulab;
using procedure::SignalRun;

namespace {

QJsonObject sineRun(const char *axis, double g, double hz, double seconds)
{
    return {{"name", "t"}, {"kind", "sine"}, {"axis", axis}, {"amplitude_g", g}, {"frequency_hz", hz}, {"duration_s", seconds}};
}

SampleBlock record(const sim::ImuModel &model, const SignalRun &run, std::uint64_t seed = 7, bool move = true)
{
    sim::VirtualImu imu(model, sim::Environment::torino(), seed);
    imu.setPose(sim::Pose{});
    if (move)
        imu.setVibration({run.motion(imu.time())});
    SampleBlock b;
    imu.generate(std::size_t(std::llround(run.durationS * model.sampleRate)), b);
    return b;
}

} // namespace

class TestSignalRun : public QObject
{
    Q_OBJECT
    sim::ImuModel m_paper = *sim::preset(QStringLiteral("paper"));

private Q_SLOTS:
    void everyPaperRunReadsAndSaysWhatToSet()
    {
        for (const auto &v : procedure::defaultParameters(store::StepKind::SignalTests).value(QStringLiteral("runs")).toArray()) {
            QString error;
            QVERIFY2(SignalRun::fromJson(v.toObject(), &error), qPrintable(error));
        }
        QString error;
        const auto sine = SignalRun::fromJson(sineRun("y", 0.3, 6, 30), &error);
        QVERIFY2(sine, qPrintable(error));
        QCOMPARE(sine->instruction(), QStringLiteral("Sine along y: 0.3 g peak (2.942 m/s²) at 6 Hz, for 30 s"));
        QVERIFY(!SignalRun::fromJson(sineRun("w", 0.3, 6, 30), &error));
        QVERIFY2(error.contains(QStringLiteral("axis = 'w'")), qPrintable(error));
    }

    void aSineIsReadThroughTheUnitsFrontEnd()
    {
        QString error;
        for (double hz : {2.0, 6.0, 8.0}) {
            const auto run = SignalRun::fromJson(sineRun("z", 0.3, hz, 30), &error);
            const auto f = procedure::analyseSignalRun(*run, record(m_paper, *run), &error);
            QVERIFY2(f, qPrintable(error));
            sim::VirtualImu imu(m_paper, sim::Environment::torino(), 1);
            const double gain = imu.motionResponse(hz).first;
            const double scale = m_paper.accel.sensitivity(2, 2);
            // What the model predicts, to the noise of a 30 s fit.
            QVERIFY2(std::fabs(f->fit.amplitude / (run->amplitude * gain * scale) - 1) < 2e-3,
                     qPrintable(QStringLiteral("%1 Hz: %2 vs %3").arg(hz).arg(f->fit.amplitude).arg(run->amplitude * gain * scale)));
            QVERIFY(std::fabs(f->frequencyErrorPpm) < 100);
            QVERIFY(double(f->windows.size()) >= std::floor(30 / std::max(1.0, 5 / hz)) - 1); // whole cycles, about 1 s or 5 cycles
            QVERIFY2(f->stability.cv < 2e-3, qPrintable(QString::number(f->stability.cv)));
            QCOMPARE(f->crossAxis[2], 0.0);
            if (hz > 5)
                QVERIFY(f->amplitudeErrorPercent < -10); // past the 5 Hz bandwidth
        }
    }

    void theCrossAxisRatioIsTheUnitsCrossCoupling()
    {
        sim::ImuModel m = m_paper;
        m.accel.sensitivity(1, 0) = 0.01; // y reads 1 % of x
        QString error;
        const auto run = SignalRun::fromJson(sineRun("x", 0.6, 2, 30), &error);
        const auto f = procedure::analyseSignalRun(*run, record(m, *run), &error);
        QVERIFY2(f, qPrintable(error));
        QVERIFY2(std::fabs(f->crossAxis[1] - 0.01 / m.accel.sensitivity(0, 0)) < 1e-3, qPrintable(QString::number(f->crossAxis[1])));
    }

    void aSweepsAmplitudeFollowsTheResponseAcrossItsBand()
    {
        QString error;
        const auto run = SignalRun::fromJson({{"name", "s"}, {"kind", "sweep"}, {"axis", "y"}, {"amplitude_g", 0.3},
                                              {"f1_hz", 5.0}, {"f2_hz", 10.0}, {"rate_hz_per_s", 0.5}, {"duration_s", 10.0}},
                                             &error);
        QVERIFY2(run, qPrintable(error));
        // The shaker starts 2.5 s into the recording and nothing says so: the start is estimated.
        sim::VirtualImu shaken(m_paper, sim::Environment::torino(), 7);
        shaken.setPose(sim::Pose{});
        const double started = shaken.time() + 2.5;
        shaken.setVibration({run->motion(started)});
        SampleBlock b;
        shaken.generate(std::size_t(std::llround((run->durationS + 4) * m_paper.sampleRate)), b);
        const auto f = procedure::analyseSignalRun(*run, b, &error);
        QVERIFY2(f, qPrintable(error));
        // The unit reads the sweep late by its front end's group delay (the lag's slope mid-band).
        const double groupDelay = (shaken.motionResponse(7.6).second - shaken.motionResponse(7.4).second) / (2 * units::kPi * 0.2);
        QVERIFY2(std::fabs(f->sweepStartS - started - groupDelay) < 0.005,
                 qPrintable(QStringLiteral("%1 s late, group delay %2 s").arg(f->sweepStartS - started).arg(groupDelay)));
        QVERIFY(f->windows.size() >= 15);
        for (std::size_t i = 1; i < f->windows.size(); ++i)
            QVERIFY(f->windows[i].fit.frequencyHz > f->windows[i - 1].fit.frequencyHz);
        sim::VirtualImu imu(m_paper, sim::Environment::torino(), 1);
        // The windows span about 5.25 … 9.75 Hz (their centres).
        // Each window reads the motion through the front end, without the centre-frequency fit's bias.
        for (const auto &w : f->windows) {
            const double expected = run->amplitude * imu.motionResponse(w.fit.frequencyHz).first;
            QVERIFY2(std::fabs(w.fit.amplitude / expected - 1) < 0.01,
                     qPrintable(QStringLiteral("%1 Hz: %2 vs %3").arg(w.fit.frequencyHz).arg(w.fit.amplitude).arg(expected)));
        }
        const double first = f->windows.front().fit.frequencyHz, last = f->windows.back().fit.frequencyHz;
        const double expected = 20 * std::log10(imu.motionResponse(first).first / imu.motionResponse(last).first);
        QVERIFY2(std::fabs(f->flatnessDb - expected) < 0.3, qPrintable(QStringLiteral("%1 vs %2 dB").arg(f->flatnessDb).arg(expected)));
    }

    void theReferenceAccelerometerGivesTheUnitsGainAndLag()
    {
        // A sine and a sweep with the reference beside the unit (1 kHz, its own clock, 0.5 mg of
        // noise): the unit reads what its 5 Hz front end passes, late by that filter's phase.
        QString error;
        const auto sine = SignalRun::fromJson(sineRun("z", 0.3, 6, 30), &error);
        QVERIFY2(sine, qPrintable(error));
        sim::VirtualImu imu(m_paper, sim::Environment::torino(), 5);
        imu.setPose(sim::Pose{});
        const double t0 = imu.time();
        imu.setVibration({sine->motion(t0)});
        SampleBlock b;
        imu.generate(std::size_t(std::llround(sine->durationS * m_paper.sampleRate)), b);
        const TimeSeries ref = sim::readReference({sine->motion(t0)}, 2, t0, sine->durationS, 5);
        auto f = procedure::analyseSignalRun(*sine, b, &error, &ref);
        QVERIFY2(f && f->reference, qPrintable(error));
        const auto [gain, lag] = imu.motionResponse(6);
        QVERIFY2(std::fabs(f->reference->amplitude / sine->amplitude - 1) < 1e-3, qPrintable(QString::number(f->reference->amplitude)));
        QVERIFY2(std::fabs(f->reference->amplitudeErrorPercent - (gain - 1) * 100) < 0.3,
                 qPrintable(QStringLiteral("%1 % vs %2 %").arg(f->reference->amplitudeErrorPercent).arg((gain - 1) * 100)));
        QVERIFY2(std::fabs(f->reference->delayS - lag / (2 * units::kPi * 6)) < 2e-4,
                 qPrintable(QStringLiteral("%1 s vs %2 s").arg(f->reference->delayS).arg(lag / (2 * units::kPi * 6))));
        QVERIFY(f->toJson(*sine).value(QStringLiteral("reference")).toObject().contains(QStringLiteral("delay_s")));

        const auto sweep = SignalRun::fromJson({{"name", "s"}, {"kind", "sweep"}, {"axis", "z"}, {"amplitude_g", 0.3}, {"f1_hz", 5.0},
                                                {"f2_hz", 10.0}, {"rate_hz_per_s", 0.5}, {"duration_s", 10.0}},
                                               &error);
        QVERIFY2(sweep, qPrintable(error));
        sim::VirtualImu shaken(m_paper, sim::Environment::torino(), 6);
        shaken.setPose(sim::Pose{});
        const double started = shaken.time() + 1.5;
        shaken.setVibration({sweep->motion(started)});
        SampleBlock s;
        shaken.generate(std::size_t(std::llround(13 * m_paper.sampleRate)), s);
        const TimeSeries sweepRef = sim::readReference({sweep->motion(started)}, 2, shaken.time() - 13, 13, 6);
        f = procedure::analyseSignalRun(*sweep, s, &error, &sweepRef);
        QVERIFY2(f && f->reference, qPrintable(error));
        const double groupDelay = (shaken.motionResponse(7.6).second - shaken.motionResponse(7.4).second) / (2 * units::kPi * 0.2);
        QVERIFY2(std::fabs(f->reference->delayS - groupDelay) < 0.005,
                 qPrintable(QStringLiteral("%1 s vs group delay %2 s").arg(f->reference->delayS).arg(groupDelay)));
        QVERIFY2(std::fabs(f->reference->amplitude / sweep->amplitude - 1) < 2e-3, qPrintable(QString::number(f->reference->amplitude)));
        double meanGain = 0;
        for (const auto &w : f->windows)
            meanGain += shaken.motionResponse(w.fit.frequencyHz).first / double(f->windows.size());
        QVERIFY2(std::fabs(f->reference->amplitudeErrorPercent - (meanGain - 1) * 100) < 0.5,
                 qPrintable(QStringLiteral("%1 % vs %2 %").arg(f->reference->amplitudeErrorPercent).arg((meanGain - 1) * 100)));
        // A reference that saw nothing is an error, not a number.
        const TimeSeries still = sim::readReference({}, 2, t0, sine->durationS, 5);
        QVERIFY(!procedure::analyseSignalRun(*sine, b, &error, &still));
        QVERIFY2(error.contains(QLatin1String("reference")), qPrintable(error));
    }

    void aDamagedUnitReadsTheSineLessCleanly()
    {
        QString error;
        const auto run = SignalRun::fromJson(sineRun("z", 0.3, 2, 30), &error);
        const auto before = procedure::analyseSignalRun(*run, record(m_paper, *run), &error);
        const auto after =
            procedure::analyseSignalRun(*run, record(sim::DamageModel::paperVibration().apply(m_paper), *run), &error);
        QVERIFY2(before && after, qPrintable(error));
        QVERIFY2(after->thd > 10 * before->thd, qPrintable(QStringLiteral("%1 vs %2").arg(after->thd).arg(before->thd)));
        QVERIFY2(after->stability.cv > 5 * before->stability.cv,
                 qPrintable(QStringLiteral("%1 vs %2").arg(after->stability.cv).arg(before->stability.cv)));
    }

    void runsComparedPairByPair()
    {
        QString error;
        std::vector<SignalRun> runs;
        for (const auto &o : {sineRun("z", 0.3, 2, 30), sineRun("z", 0.6, 2, 30), sineRun("z", 0.3, 6, 30), sineRun("z", 0.3, 8, 30),
                              sineRun("x", 0.3, 8, 30)}) {
            QJsonObject named = o;
            named[QStringLiteral("name")] = QStringLiteral("%1 %2 g %3 Hz").arg(o.value("axis").toString()).arg(o.value("amplitude_g").toDouble()).arg(o.value("frequency_hz").toDouble());
            runs.push_back(*SignalRun::fromJson(named, &error));
        }
        for (bool up : {true, false})
            runs.push_back(*SignalRun::fromJson({{"name", up ? "up" : "down"}, {"kind", "sweep"}, {"axis", "z"}, {"amplitude_g", 0.3},
                                                 {"f1_hz", up ? 5.0 : 10.0}, {"f2_hz", up ? 10.0 : 5.0}, {"rate_hz_per_s", 0.5},
                                                 {"duration_s", 10.0}},
                                                &error));
        std::vector<procedure::SignalRunFigures> figures;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const auto f = procedure::analyseSignalRun(runs[i], record(m_paper, runs[i], 11 + i), &error);
            QVERIFY2(f, qPrintable(error));
            figures.push_back(*f);
        }
        std::vector<const procedure::SignalRunFigures *> pointers;
        for (const auto &f : figures)
            pointers.push_back(&f);
        const auto found = procedure::compareSignalRuns(runs, pointers);
        const auto one = [&](procedure::SignalComparison::Kind kind) {
            std::vector<procedure::SignalComparison> out;
            for (const auto &c : found)
                if (c.kind == kind)
                    out.push_back(c);
            return out;
        };
        // 0.3 and 0.6 g at 2 Hz: the virtual unit is linear.
        const auto linear = one(procedure::SignalComparison::Kind::Linearity);
        QCOMPARE(linear.size(), std::size_t(1));
        QVERIFY2(std::fabs(linear[0].value) < 1e-3, qPrintable(linear[0].describe()));
        QCOMPARE(linear[0].first, QStringLiteral("z 0.3 g 2 Hz"));
        // 2, 6 and 8 Hz at 0.3 g on z (not x's 8 Hz): three pairs, the 6 → 8 Hz one as the front end says.
        const auto frequency = one(procedure::SignalComparison::Kind::FrequencyDependence);
        QCOMPARE(frequency.size(), std::size_t(3));
        sim::VirtualImu imu(m_paper, sim::Environment::torino(), 1);
        const double expected = 20 * std::log10(imu.motionResponse(8).first / imu.motionResponse(6).first);
        bool seen = false;
        for (const auto &c : frequency)
            if (c.first == QLatin1String("z 0.3 g 6 Hz") && c.second == QLatin1String("z 0.3 g 8 Hz")) {
                seen = true;
                QVERIFY2(std::fabs(c.value - expected) < 0.02, qPrintable(QStringLiteral("%1 vs %2 dB").arg(c.value).arg(expected)));
            }
        QVERIFY(seen);
        // The same band up and down: the amplitude depends on the frequency, not the direction.
        const auto hysteresis = one(procedure::SignalComparison::Kind::Hysteresis);
        QCOMPARE(hysteresis.size(), std::size_t(1));
        QVERIFY2(hysteresis[0].value < 0.3, qPrintable(hysteresis[0].describe()));
    }

    void noMotionGivesNoFigures()
    {
        QString error;
        const auto run = SignalRun::fromJson(sineRun("x", 0.02, 1.5, 30), &error);
        QVERIFY(!procedure::analyseSignalRun(*run, record(m_paper, *run, 7, false), &error));
        QVERIFY2(error.contains(QStringLiteral("did not see the motion")) || error.contains(QStringLiteral("no steady sine")),
                 qPrintable(error));
        SampleBlock tooShort = record(m_paper, *run);
        tooShort.t.resize(10);
        QVERIFY(!procedure::analyseSignalRun(*run, tooShort, &error));
        QVERIFY2(error.contains(QStringLiteral("too few")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestSignalRun)
#include "tst_signalrun.moc"
