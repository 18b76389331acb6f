// imulab-cli compare, as the real binary: campaigns of the virtual unit with the paper's 12 h static
// records, run before and after the paper's damage, say "degraded" and name what changed (the region
// widened as in §6); the same campaigns with the damage switched off say "no significant change" —
// on three seeds each; the JSON keys of the issue; the same comparison from result ids; CSV files
// calibrated and analysed on the fly; wrong command lines refused.
#include "TestSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using Run = imulab::test::CliRun;

class TestCliCompare : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    // The region is only bounded by a record several times longer than its right edge: the quick
    // template's 20 min records leave it open (inconclusive), so these use the paper's 12 h.
    static constexpr double kPaperStatic = 43200;

    Run cli(QStringList args)
    {
        QProcessEnvironment env;
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("home")));
        args << QStringLiteral("--db") << m_dir.filePath(QStringLiteral("lab.sqlite"));
        return imulab::test::runCli(args, env);
    }
    /// A quick campaign of a new unit run on the virtual IMU; its session id. With `staticSeconds`
    /// its two static recordings last that long instead of the template's 20 min.
    QString campaign(const QString &serial, int seed, bool damage, double staticSeconds = 0)
    {
        Run r = cli({"campaign", "new", "--unit", serial, "--template", "quick"});
        if (r.code != 0)
            qFatal("%s", qPrintable(r.err));
        const QString id = r.lastLine();
        if (staticSeconds > 0)
            for (const char *step : {"2", "6"}) { // static_allan and static_allan_after in the quick template
                r = cli({"campaign", "step", id, step, "set", "--param", QStringLiteral("duration_s=%1").arg(staticSeconds)});
                if (r.code != 0)
                    qFatal("%s", qPrintable(r.err));
            }
        QStringList run{"campaign", "run", id, "--sim", "paper", "--seed", QString::number(seed), "--time-factor", "0"};
        if (!damage)
            run << QStringLiteral("--no-damage");
        r = cli(run);
        if (r.code != 0)
            qFatal("%s", qPrintable(r.err));
        return id;
    }
    static QJsonObject criterion(const QJsonObject &comparison, const QString &name)
    {
        for (const auto &v : comparison.value(QStringLiteral("criteria")).toArray())
            if (v.toObject().value(QStringLiteral("name")).toString() == name)
                return v.toObject();
        return {};
    }
    QJsonObject compare(const QStringList &args)
    {
        const Run r = cli(QStringList{"compare"} + args);
        if (r.code != 0)
            qWarning() << r.err;
        return QJsonDocument::fromJson(r.out.toUtf8()).object();
    }

private Q_SLOTS:
    void damageIsDegraded()
    {
        for (int seed : {1, 2, 3}) {
            const QJsonObject damaged = compare({"--session", campaign(QStringLiteral("D%1").arg(seed), seed, true, kPaperStatic)});
            const QString verdict = damaged.value(QStringLiteral("verdict")).toString();
            QCOMPARE(damaged.value(QStringLiteral("outcome")).toString(), QStringLiteral("degraded"));
            QVERIFY2(verdict.startsWith(QStringLiteral("degraded: bias spread ×11.")), qPrintable(verdict));
            // The paper unit's Table 6 comes back through the virtual six-position tests.
            const QJsonObject cal = damaged.value(QStringLiteral("calibration")).toObject();
            QVERIFY(std::fabs(cal.value(QStringLiteral("bias_spread_before")).toDouble() / 9.80665e-3 - 0.252) < 0.005);
            QVERIFY(std::fabs(cal.value(QStringLiteral("bias_spread_after")).toDouble() / 9.80665e-3 - 2.955) < 0.01);
            QVERIFY(std::fabs(cal.value(QStringLiteral("scale_spread_after")).toDouble() * 100 - 0.087) < 0.002);
            // §6: the region widens beyond the ±50 % band (the paper: 420 → 945 s); a failure where
            // that is also beyond its uncertainty, never a pass.
            const QJsonObject allan = damaged.value(QStringLiteral("allan")).toObject();
            const double before = allan.value(QStringLiteral("mean_region_before_s")).toDouble();
            const double after = allan.value(QStringLiteral("mean_region_after_s")).toDouble();
            QVERIFY2(before > 300 && before < 550 && after > 1.5 * before, qPrintable(QStringLiteral("seed %1: %2 → %3 s").arg(seed).arg(before).arg(after)));
            const QJsonObject region = criterion(damaged, QStringLiteral("region_change"));
            QVERIFY(!region.isEmpty());
            QVERIFY(region.value(QStringLiteral("outcome")).toString() != QLatin1String("pass"));
        }
    }

    void theControlShowsNoSignificantChange()
    {
        for (int seed : {1, 2, 3}) {
            const QJsonObject control = compare({"--session", campaign(QStringLiteral("C%1").arg(seed), seed, false, kPaperStatic)});
            const QString context = QStringLiteral("seed %1: %2").arg(seed).arg(control.value(QStringLiteral("verdict")).toString());
            QVERIFY2(control.value(QStringLiteral("outcome")).toString() == QLatin1String("no_significant_change"), qPrintable(context));
            QVERIFY2(control.value(QStringLiteral("verdict")).toString().startsWith(QLatin1String("no significant change")), qPrintable(context));
            // Decided, not merely not failed: the spreads and the region pass.
            for (const char *name : {"bias_spread_ratio", "scale_spread_ratio", "region_change", "coefficient_change"})
                QVERIFY2(criterion(control, QLatin1String(name)).value(QStringLiteral("outcome")).toString() == QLatin1String("pass"),
                         qPrintable(QStringLiteral("%1 %2").arg(context, QLatin1String(name))));
        }
    }

    void aQuickCampaignsShortRecordIsNeverAPassedRegion()
    {
        // 20 min cannot bound a region ~400 s wide on several seeds: inconclusive, and nothing fails.
        const QJsonObject control = compare({"--session", campaign(QStringLiteral("Q1"), 1, false)});
        QCOMPARE(control.value(QStringLiteral("outcome")).toString(), QStringLiteral("inconclusive"));
        QVERIFY(control.value(QStringLiteral("verdict")).toString().contains(QLatin1String("too short to bound it")));
        for (const auto &v : control.value(QStringLiteral("criteria")).toArray())
            QVERIFY2(v.toObject().value(QStringLiteral("outcome")).toString() != QLatin1String("fail"),
                     qPrintable(v.toObject().value(QStringLiteral("text")).toString()));
    }

    void theIssuesKeysAndTheSameFromResultIds()
    {
        const QString id = campaign(QStringLiteral("K1"), 5, true);
        const QJsonObject o = compare({"--session", id});
        const QJsonObject cal = o.value(QStringLiteral("calibration")).toObject();
        const QJsonArray axes = cal.value(QStringLiteral("axes")).toArray();
        QCOMPARE(axes.size(), 3);
        for (const char *key : {"axis", "bias_before", "bias_after", "bias_change", "scale_before", "scale_after", "scale_change"})
            QVERIFY2(axes[1].toObject().contains(QLatin1String(key)), key);
        for (const char *key : {"bias_spread_before", "bias_spread_after", "scale_spread_before", "scale_spread_after"})
            QVERIFY2(cal.contains(QLatin1String(key)), key);
        // The rest of the six-position results: the matrix, the angles, the gyro biases, with their change.
        for (const char *key : {"M", "misalignment_deg", "non_orthogonality_deg", "gyro_bias"})
            QVERIFY2(cal.value(QLatin1String(key)).toObject().contains(QStringLiteral("change")), key);
        const QJsonObject m = cal.value(QStringLiteral("M")).toObject();
        QVERIFY(std::fabs(m.value(QStringLiteral("change")).toArray()[1].toArray()[1].toDouble() -
                          (m.value(QStringLiteral("after")).toArray()[1].toArray()[1].toDouble() -
                           m.value(QStringLiteral("before")).toArray()[1].toArray()[1].toDouble())) < 1e-15);
        // The corrected-gravity check: raw off by the biases and scale factors, corrected to the local g.
        const QJsonObject g = o.value(QStringLiteral("gravity")).toObject();
        for (const char *key : {"before_raw", "before_corrected", "after_raw", "after_corrected", "local"})
            QVERIFY2(g.contains(QLatin1String(key)), key);
        const double local = g.value(QStringLiteral("local")).toDouble();
        QVERIFY(std::fabs(g.value(QStringLiteral("before_corrected")).toDouble() - local) < 2e-3);
        QVERIFY(std::fabs(g.value(QStringLiteral("after_corrected")).toDouble() - local) < 2e-3);
        QVERIFY(std::fabs(g.value(QStringLiteral("before_raw")).toDouble() - local) > 0.02);
        const QJsonObject allan = o.value(QStringLiteral("allan")).toObject();
        for (const char *key : {"mean_region_before_s", "mean_region_after_s"})
            QVERIFY2(allan.value(QLatin1String(key)).toDouble() > 0, key);
        const QJsonObject ax = allan.value(QStringLiteral("axes")).toArray().first().toObject();
        for (const char *key : {"column", "region_before_s", "region_after_s", "region_change", "significant", "tau_min_before", "sigma_min_before"})
            QVERIFY2(ax.contains(QLatin1String(key)), key);
        QStringList coefficients;
        for (const auto &v : ax.value(QStringLiteral("coefficients")).toArray())
            coefficients << v.toObject().value(QStringLiteral("name")).toString();
        QCOMPARE(coefficients, (QStringList{"Q", "N", "B", "K", "R"}));
        const QJsonArray edges = ax.value(QStringLiteral("region_before_edges_s")).toArray();
        QCOMPARE(edges.size(), 4);
        QVERIFY(std::fabs(edges[1].toDouble() - edges[0].toDouble() - ax.value(QStringLiteral("region_before_s")).toDouble()) < 1e-9);
        const QJsonArray criteria = o.value(QStringLiteral("criteria")).toArray();
        QVERIFY(criteria.size() >= 7);
        for (const auto &v : criteria)
            for (const char *key : {"name", "value", "threshold", "outcome"})
                QVERIFY2(v.toObject().contains(QLatin1String(key)), key);
        // From the result ids: the same calibration and Allan sections.
        const QJsonObject byIds = compare({"--before-calibration", QString::number(cal.value(QStringLiteral("before_result")).toInteger()),
                                           "--after-calibration", QString::number(cal.value(QStringLiteral("after_result")).toInteger()),
                                           "--before-allan", QString::number(allan.value(QStringLiteral("before_result")).toInteger()),
                                           "--after-allan", QString::number(allan.value(QStringLiteral("after_result")).toInteger())});
        QCOMPARE(byIds.value(QStringLiteral("calibration")), o.value(QStringLiteral("calibration")));
        QCOMPARE(byIds.value(QStringLiteral("allan")), o.value(QStringLiteral("allan")));
        QVERIFY(!byIds.contains(QStringLiteral("signal_tests")));
        // A criterion changed on the command line is the one used.
        const QJsonObject lenient = compare({"--session", id, "--criterion", "bias_spread_ratio=20"});
        QCOMPARE(lenient.value(QStringLiteral("criteria_used")).toObject().value(QStringLiteral("bias_spread_ratio")).toDouble(), 20.0);
        QCOMPARE(lenient.value(QStringLiteral("criteria")).toArray().first().toObject().value(QStringLiteral("outcome")).toString(),
                 QStringLiteral("pass"));
        const Run textRun = cli({"compare", "--session", id, "--format", "text"});
        QVERIFY2(textRun.code == 0 && textRun.out.contains(QStringLiteral("Verdict: degraded")), qPrintable(textRun.out));
    }

    void filesAreCalibratedAndAnalysedOnTheFly()
    {
        // Six positions and a static record of the virtual unit, before and after the paper's damage, as CSV.
        const QString seq = QStringLiteral("+x:30s,-x:30s,+y:30s,-y:30s,+z:30s,-z:30s");
        const auto simulate = [&](const char *name, QStringList extra) {
            const QString path = m_dir.filePath(QLatin1String(name));
            const Run r = imulab::test::runCli(QStringList{"simulate", "-o", path} + extra);
            if (r.code != 0)
                qFatal("%s", qPrintable(r.err));
            return path;
        };
        const QString sixBefore = simulate("six-before.csv", {"--sequence", seq, "--transition", "5s", "--seed", "1"});
        const QString sixAfter = simulate("six-after.csv", {"--sequence", seq, "--transition", "5s", "--seed", "2", "--damaged"});
        const QString staticBefore = simulate("static-before.csv", {"--duration", "10min", "--seed", "3"});
        const QString staticAfter = simulate("static-after.csv", {"--duration", "10min", "--seed", "4", "--damaged"});
        const QJsonObject o = compare({"--before-calibration", sixBefore, "--after-calibration", sixAfter, "--before-allan", staticBefore,
                                       "--after-allan", staticAfter});
        const QJsonObject cal = o.value(QStringLiteral("calibration")).toObject();
        QCOMPARE(cal.value(QStringLiteral("before_file")).toString(), sixBefore);
        QVERIFY(!cal.contains(QStringLiteral("before_result")));
        QVERIFY(std::fabs(cal.value(QStringLiteral("bias_spread_after")).toDouble() / 9.80665e-3 - 2.955) < 0.05);
        const QJsonObject allan = o.value(QStringLiteral("allan")).toObject();
        QCOMPARE(allan.value(QStringLiteral("after_file")).toString(), staticAfter);
        QCOMPARE(allan.value(QStringLiteral("axes")).toArray().size(), 6);
        QCOMPARE(o.value(QStringLiteral("outcome")).toString(), QStringLiteral("degraded"));
        // A file that is not there is neither a file nor a result id.
        QCOMPARE(cli({"compare", "--before-calibration", m_dir.filePath(QStringLiteral("absent.csv")), "--after-calibration", sixAfter}).code, 2);
    }

    void wrongCommandLinesAreRefused()
    {
        QCOMPARE(cli({"compare"}).code, 2);
        QCOMPARE(cli({"compare", "--session", "1", "--before-allan", "1", "--after-allan", "2"}).code, 2);
        QCOMPARE(cli({"compare", "--before-calibration", "1"}).code, 2);
        QCOMPARE(cli({"compare", "--session", "1", "--criterion", "nonsense=1"}).code, 2);
        QCOMPARE(cli({"compare", "--session", "1", "--format", "xml"}).code, 2);
        const Run missing = cli({"compare", "--session", "999"});
        QCOMPARE(missing.code, 1);
    }
};

QTEST_GUILESS_MAIN(TestCliCompare)
#include "tst_cli_compare.moc"
