// A step's parameters are checked before they are stored: every template default passes, and each
// kind of mistake a technician or a script makes is named.
#include "procedure/CampaignTemplate.h"
#include "procedure/StepParameters.h"

#include <QJsonArray>
#include <QTest>

using namespace imulab;
using namespace imulab::procedure;
using store::StepKind;

namespace {

bool mentions(const QStringList &problems, const QString &text)
{
    for (const auto &p : problems)
        if (p.contains(text))
            return true;
    return false;
}

QJsonObject firstRun(const QJsonObject &signal) { return signal.value(QStringLiteral("runs")).toArray().first().toObject(); }

QJsonObject withRun(QJsonObject signal, int index, const QJsonObject &run)
{
    QJsonArray runs = signal.value(QStringLiteral("runs")).toArray();
    runs[index] = run;
    signal[QStringLiteral("runs")] = runs;
    return signal;
}

} // namespace

class TestStepParameters : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void everyTemplateDefaultPasses()
    {
        for (const QString &name : campaignTemplateNames()) {
            const auto plan = campaignTemplate(name);
            QVERIFY(plan);
            for (const auto &step : plan->steps)
                QVERIFY2(checkStepParameters(step.kind, step.parameters).isEmpty(),
                         qPrintable(name + QStringLiteral(": ") + checkStepParameters(step.kind, step.parameters).join(QStringLiteral("; "))));
        }
    }

    void aTypoIsNamedNotStored()
    {
        QJsonObject p = defaultParameters(StepKind::SixPosition);
        p[QStringLiteral("dwel_s")] = 60;
        const QStringList problems = checkStepParameters(StepKind::SixPosition, p);
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems.first().contains(QStringLiteral("'dwel_s'")) && problems.first().contains(QStringLiteral("dwell_s")),
                 qPrintable(problems.first()));
    }

    void numbersOutsideTheirRangeOrNotNumbers()
    {
        QJsonObject p = defaultParameters(StepKind::SixPosition);
        p[QStringLiteral("dwell_s")] = 0;
        QVERIFY(mentions(checkStepParameters(StepKind::SixPosition, p), QStringLiteral("dwell_s = 0 s is outside (0")));
        p[QStringLiteral("dwell_s")] = QStringLiteral("20min");
        QVERIFY(mentions(checkStepParameters(StepKind::SixPosition, p), QStringLiteral("dwell_s must be a number, not '20min'")));
        QJsonObject s = defaultParameters(StepKind::StaticAllan);
        s[QStringLiteral("rate_hz")] = 5000;
        QVERIFY(mentions(checkStepParameters(StepKind::StaticAllan, s), QStringLiteral("rate_hz = 5000 Hz")));
        s.remove(QStringLiteral("duration_s"));
        QVERIFY(mentions(checkStepParameters(StepKind::StaticAllan, s), QStringLiteral("duration_s is missing")));
        QJsonObject c = defaultParameters(StepKind::Comparison);
        c[QStringLiteral("c")] = 1.0; // a region at σ_min itself has no width
        QVERIFY(mentions(checkStepParameters(StepKind::Comparison, c), QStringLiteral("c = 1")));
        // The verdict's criteria are the step's, checked as they are typed.
        c = defaultParameters(StepKind::Comparison);
        QVERIFY(checkStepParameters(StepKind::Comparison, c).isEmpty());
        QJsonObject criteria = c.value(QStringLiteral("criteria")).toObject();
        QCOMPARE(criteria.value(QStringLiteral("static_precision")).toDouble(), 20e-3 * 9.80665); // the AIS402's ±20 mg
        criteria[QStringLiteral("bias_spread_ratio")] = 0.5;
        c[QStringLiteral("criteria")] = criteria;
        QVERIFY(mentions(checkStepParameters(StepKind::Comparison, c), QStringLiteral("bias_spread_ratio")));
        c[QStringLiteral("criteria")] = QJsonObject{{QStringLiteral("region_factor"), 2.0}};
        QVERIFY(mentions(checkStepParameters(StepKind::Comparison, c), QStringLiteral("the step's c")));
    }

    void theSixFacesEachOnce()
    {
        QJsonObject p = defaultParameters(StepKind::SixPositionAfter);
        p[QStringLiteral("faces")] = QJsonArray{"+x", "-x", "+y", "-y", "+z", "+z"};
        const QStringList twice = checkStepParameters(StepKind::SixPositionAfter, p);
        QVERIFY(mentions(twice, QStringLiteral("+z is named twice")));
        QVERIFY(mentions(twice, QStringLiteral("each of the six faces once")));
        p[QStringLiteral("faces")] = QJsonArray{"+z", "-z", "+x", "-x", "+y", "-y"}; // another order is fine
        QVERIFY(checkStepParameters(StepKind::SixPositionAfter, p).isEmpty());
        p[QStringLiteral("faces")] = QJsonArray{"+z", "-z", "+x", "-x", "+y", "up"};
        QVERIFY(mentions(checkStepParameters(StepKind::SixPositionAfter, p), QStringLiteral("'up' is not one of")));
    }

    void signalRunsAreCheckedOneByOne()
    {
        const QJsonObject signal = defaultParameters(StepKind::SignalTests);
        QJsonObject run = firstRun(signal);
        run[QStringLiteral("axis")] = QStringLiteral("w");
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, withRun(signal, 0, run)), QStringLiteral("run 1: axis = 'w'")));
        run = firstRun(signal);
        run[QStringLiteral("duration_s")] = 1.0; // 6 Hz for 1 s: 6 cycles
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, withRun(signal, 0, run)), QStringLiteral("needs at least 10")));
        run = firstRun(signal);
        run[QStringLiteral("name")] = signal.value(QStringLiteral("runs")).toArray().at(1).toObject().value(QStringLiteral("name"));
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, withRun(signal, 0, run)), QStringLiteral("used by another run")));
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, {{QStringLiteral("runs"), QJsonArray{}}}), QStringLiteral("no run")));
    }

    void thePapersTenRunsPerAxis()
    {
        const QJsonArray runs = defaultParameters(StepKind::SignalTests).value(QStringLiteral("runs")).toArray();
        QCOMPARE(runs.size(), 30);
        QStringList x;
        for (const auto &r : runs)
            if (r.toObject().value(QStringLiteral("axis")).toString() == QLatin1String("x"))
                x << r.toObject().value(QStringLiteral("name")).toString();
        QCOMPARE(x, (QStringList{"sine x 0.3 g 6 Hz", "sine x 0.3 g 8 Hz", "sine x 0.6 g 6 Hz", "sine x 0.6 g 8 Hz",
                                 "sine x 0.02 g 1.5 Hz", "sine x 0.02 g 2 Hz", "sweep x 0.3 g 5-10 Hz", "sweep x 0.3 g 10-5 Hz",
                                 "sweep x 0.6 g 5-10 Hz", "sweep x 0.6 g 10-5 Hz"}));
    }

    void aSweepsDurationFollowsItsLaw()
    {
        const QJsonObject signal = defaultParameters(StepKind::SignalTests);
        const QJsonArray runs = signal.value(QStringLiteral("runs")).toArray();
        int at = -1;
        for (int i = 0; i < runs.size() && at < 0; ++i)
            if (runs[i].toObject().value(QStringLiteral("kind")).toString() == QLatin1String("sweep"))
                at = i;
        QVERIFY(at >= 0);
        QJsonObject sweep = runs[at].toObject();
        QCOMPARE(sweep.value(QStringLiteral("duration_s")).toDouble(), 10.0); // the paper's 5 → 10 Hz at 0.5 Hz/s
        sweep[QStringLiteral("rate_hz_per_s")] = 1.0;
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, withRun(signal, at, sweep)), QStringLiteral("takes 5 s")));
        sweep[QStringLiteral("duration_s")] = sweepSeconds(5, 10, 1);
        QVERIFY(checkStepParameters(StepKind::SignalTests, withRun(signal, at, sweep)).isEmpty());
        sweep[QStringLiteral("f2_hz")] = 5.0;
        QVERIFY(mentions(checkStepParameters(StepKind::SignalTests, withRun(signal, at, sweep)), QStringLiteral("two different")));
    }

    void vibrationSectionsAndTheirMapping()
    {
        QJsonObject v = defaultParameters(StepKind::Vibration);
        QJsonArray sections = v.value(QStringLiteral("sections")).toArray();
        QJsonObject s = sections[1].toObject();
        s[QStringLiteral("kind")] = QStringLiteral("soak");
        sections[1] = s;
        v[QStringLiteral("sections")] = sections;
        QVERIFY(mentions(checkStepParameters(StepKind::Vibration, v), QStringLiteral("section 2: kind = 'soak'")));
        v = defaultParameters(StepKind::Vibration);
        v[QStringLiteral("axis_mapping")] = QJsonObject{{"x", "+q"}, {"y", "+y"}, {"z", "+z"}};
        QVERIFY(mentions(checkStepParameters(StepKind::Vibration, v), QStringLiteral("axis_mapping")));
    }
};

QTEST_GUILESS_MAIN(TestStepParameters)
#include "tst_stepparameters.moc"
