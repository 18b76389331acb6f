// The calibration engine against published and generated results of imucal and imu_tk
// (refdata/calib, README there). Needs IMULAB_REFDATA; without it CTest reports it Skipped (exit 77).
#include "analysis/calibration/NormFit.h"
#include "analysis/calibration/PositionRecording.h"
#include "analysis/calibration/SixPosition.h"
#include "RefDataTestMain.h"
#include "TestSupport.h"
#include "text/TextTable.h"
#include "units/Units.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::calibration;

namespace {

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

Eigen::Matrix3d matrix(const QJsonValue &v)
{
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(r, c) = v.toArray().at(r).toArray().at(c).toDouble();
    return m;
}

Eigen::Vector3d vector(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

/// Largest element-wise relative difference (every element, including the small cross terms).
double relDiff(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b) { return ((a - b).cwiseAbs().array() / b.cwiseAbs().array()).maxCoeff(); }

std::vector<PositionStats> statsOf(const PositionRecording &s)
{
    std::vector<PositionStats> out;
    for (const auto &sec : s.sections)
        out.push_back(positionStats(sec, s.acc, s.gyro, s.temperature));
    return out;
}

} // namespace

class TestCalibrationRefdata : public QObject
{
    Q_OBJECT
    QDir m_dir;

    QString file(const char *name) const { return m_dir.filePath(QLatin1String(name)); }

private Q_SLOTS:
    void initTestCase()
    {
        const QByteArray root = qgetenv("IMULAB_REFDATA"); // set: see RefDataTestMain.h
        m_dir = QDir(QString::fromLocal8Bit(root) + QStringLiteral("/calib"));
        QVERIFY2(m_dir.exists(QStringLiteral("README.txt")), qPrintable(m_dir.path() + QStringLiteral(" has no README.txt")));
        // Every file the tests read, so a missing one is a failure naming it, not an empty JSON object.
        for (const char *name : {"imucal_annotated_session.csv", "imucal_expected_annotated_session_cal.json",
                                 "derived_expected_values.json", "imucal_example_ferraris_session_list.json",
                                 "imucal_example_ferraris_session.csv", "imucal_generated_example_ferraris_session_cal.json",
                                 "imucal_expected_example_session_calibrated_head50.csv", "imu_tk_xsens_acc.csv",
                                 "imu_tk_generated_static_intervals_thmult6.csv"})
            IMULAB_REQUIRE_REFDATA_FILE(file(name));
    }

    void annotatedSessionReproducesImucalBiasAndKR()
    {
        QString error;
        PositionRecordingOptions so;
        so.accUnit = InputUnit::rawCounts();
        so.gyroUnit = InputUnit::rawCounts();
        const auto s = readPositionRecording(file("imucal_annotated_session.csv"), so, &error);
        QVERIFY2(s, qPrintable(error));
        SixPositionOptions o;
        o.g = 9.81; // imucal's default
        o.physicalUnits = false;
        const auto r = sixPosition(statsOf(*s), o, &error);
        QVERIFY2(r, qPrintable(error));

        const QJsonObject ref = readJson(file("imucal_expected_annotated_session_cal.json"));
        const Eigen::Matrix3d K = matrix(ref.value(QLatin1String("K_a")));
        const Eigen::Matrix3d R = matrix(ref.value(QLatin1String("R_a")));
        const Eigen::Vector3d b = vector(ref.value(QLatin1String("b_a")));
        QVERIFY2(relDiff(r->calibration.M, K * R) < 1e-9, qPrintable(QString::number(relDiff(r->calibration.M, K * R))));
        QVERIFY2(relDiff(r->calibration.bias, b) < 1e-9, qPrintable(QString::number(relDiff(r->calibration.bias, b))));
        // The stored split is imucal's: gains = diag(K_a), sensing directions = rows of R_a.
        QVERIFY(relDiff(r->misalignment.gains, K.diagonal()) < 1e-9);
        QVERIFY(relDiff(r->misalignment.directions, R) < 1e-9);
        QVERIFY(!r->scaleFactor); // S needs m/s² output

        // Gyroscope: b_g = mean of the six sections, K_ga = (U_g,p − U_g,a)/2g.
        QVERIFY(r->gyro);
        QVERIFY(!r->gyro->earthRateRemoved);
        QVERIFY(relDiff(r->gyro->bias, vector(ref.value(QLatin1String("b_g")))) < 1e-9);
        QVERIFY2(relDiff(r->gyro->gSensitivity, matrix(ref.value(QLatin1String("K_ga")))) < 1e-9,
                 qPrintable(QString::number(relDiff(r->gyro->gSensitivity, matrix(ref.value(QLatin1String("K_ga")))))));

        // Derived per-position figures: sample counts, raw tilt, the read-back ‖â‖ − g.
        const QJsonObject d = readJson(file("derived_expected_values.json")).value(QLatin1String("imucal_annotated_session")).toObject();
        const auto rb = readBack(r->calibration, r->positions, o.g);
        for (std::size_t k = 0; k < r->positions.size(); ++k) {
            const auto &p = r->positions[k];
            const double tilt = d.value(QLatin1String("tilt_deg_raw")).toObject().value(p.label).toDouble();
            QVERIFY2(std::abs(p.tiltDeg - tilt) < 1e-6, qPrintable(p.label));
            const double nr = d.value(QLatin1String("norm_residual_after_closed_form_cal")).toObject().value(p.label).toDouble();
            QVERIFY2(std::abs(rb[k].normError - nr) < 1e-9, qPrintable(p.label));
        }
        QCOMPARE(r->positions[0].n, std::size_t(1028)); // x_p
        QCOMPARE(r->positions[1].n, std::size_t(1061)); // x_a
    }

    void exampleSessionWithSectionListReproducesCalibratedRows()
    {
        QString error;
        PositionRecordingOptions so;
        so.sectionsFile = file("imucal_example_ferraris_session_list.json");
        so.gyroUnit = InputUnit{units::kDegreePerSecond};
        auto s = readPositionRecording(file("imucal_example_ferraris_session.csv"), so, &error);
        QVERIFY2(s, qPrintable(error));
        SixPositionOptions o;
        o.g = 9.81;
        const auto r = sixPosition(statsOf(*s), o, &error);
        QVERIFY2(r, qPrintable(error));

        const QJsonObject ref = readJson(file("imucal_generated_example_ferraris_session_cal.json"));
        const Eigen::Matrix3d KR = matrix(ref.value(QLatin1String("K_a"))) * matrix(ref.value(QLatin1String("R_a")));
        QVERIFY(relDiff(r->calibration.M, KR) < 1e-9);
        QVERIFY(relDiff(r->calibration.bias, vector(ref.value(QLatin1String("b_a")))) < 1e-9);
        const QJsonObject d = readJson(file("derived_expected_values.json")).value(QLatin1String("imucal_example_ferraris_session")).toObject();
        QVERIFY(r->scaleFactor);
        QVERIFY(relDiff(*r->scaleFactor, vector(d.value(QLatin1String("S_depasquale")))) < 1e-9);
        QVERIFY(relDiff(r->biasAllSix, vector(d.value(QLatin1String("bias_vector_mean_of_pairs")))) < 1e-9);
        QVERIFY(relDiff(r->gyro->bias, vector(ref.value(QLatin1String("b_g"))) * units::kDegreePerSecond) < 1e-9);

        // Apply to the raw rows: imucal's calibrated head(50), acc columns.
        const auto expected = text::readTextTable(file("imucal_expected_example_session_calibrated_head50.csv"), {}, &error);
        QVERIFY2(expected, qPrintable(error));
        Channels head;
        for (int a = 0; a < 3; ++a)
            head[a].assign(s->acc[a].begin(), s->acc[a].begin() + 50);
        r->calibration.apply(head);
        double worst = 0;
        for (int a = 0; a < 3; ++a) {
            const auto &col = expected->columns[std::size_t(expected->find(QStringLiteral("acc_") + QLatin1Char("xyz"[a])))].values;
            QCOMPARE(col.size(), std::size_t(50));
            for (std::size_t i = 0; i < 50; ++i)
                worst = std::max(worst, std::abs(head[a][i] - col[i]));
        }
        qInfo("calibrated head(50): worst |difference| %.3g m/s²", worst);
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    }

    void imuTkRecordingGivesItsStaticIntervals()
    {
        QString error;
        PositionRecordingOptions so;
        so.accUnit = InputUnit::rawCounts();
        const auto s = readPositionRecording(file("imu_tk_xsens_acc.csv"), so, &error);
        QVERIFY2(s, qPrintable(error));
        const std::size_t init = initialStaticSamples(s->t, 50.0);
        const double threshold = 6 * varianceNorm(s->acc, 0, init);
        QVERIFY2(std::abs(threshold - 113.588) < 5e-4, qPrintable(QString::number(threshold, 'g', 9)));

        std::vector<StillInterval> found;
        for (const auto &iv : varianceNormIntervals(s->acc, 101, threshold))
            if (iv.size() > 100)
                found.push_back(iv);
        const auto ref = text::readTextTable(file("imu_tk_generated_static_intervals_thmult6.csv"), {}, &error);
        QVERIFY2(ref, qPrintable(error));
        QCOMPARE(found.size(), std::size_t(38));
        QCOMPARE(ref->rowCount(), std::size_t(38));
        const auto &start = ref->columns[std::size_t(ref->find(QStringLiteral("start_idx")))].values;
        const auto &end = ref->columns[std::size_t(ref->find(QStringLiteral("end_idx")))].values;
        const auto &startT = ref->columns[std::size_t(ref->find(QStringLiteral("start_t")))].values;
        for (std::size_t k = 0; k < 38; ++k) {
            QCOMPARE(double(found[k].begin), start[k]);
            QCOMPARE(double(found[k].end), end[k] + 1); // the CSV's end is inclusive
            QVERIFY(std::abs(s->t[found[k].begin] - startT[k]) < 1e-6);
        }
    }

    void imuTkRecordingNormFitMatchesTheReferenceRun()
    {
        QString error;
        PositionRecordingOptions so;
        so.accUnit = InputUnit::rawCounts();
        const auto s = readPositionRecording(file("imu_tk_xsens_acc.csv"), so, &error);
        QVERIFY2(s, qPrintable(error));
        MultiPositionOptions o;
        o.g = 9.81744; // apps/test_imu_calib.cpp
        o.initialStaticSamples = initialStaticSamples(s->t, 50.0);
        const auto r = multiPositionCalibration(s->acc, o, &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->thresholdMultiplier, 6.0);
        QCOMPARE(r->intervals.size(), std::size_t(38));
        QCOMPARE(r->fit.samples, std::size_t(3800));

        const Eigen::Vector3d invScale(414.458873925, 412.010468453, 414.648662243);
        const Eigen::Vector3d bias(33124.1825646, 33275.1794342, 32364.4156494);
        const Eigen::Vector3d got = r->fit.inverseScale();
        qInfo("1/k = %.6f %.6f %.6f counts/(m/s²); b = %.4f %.4f %.4f counts; cost %.6f m²/s⁴", got[0], got[1], got[2],
              r->fit.bias[0], r->fit.bias[1], r->fit.bias[2], r->fit.cost);
        for (int a = 0; a < 3; ++a) {
            QVERIFY2(std::abs(got[a] / invScale[a] - 1) < 1e-4, qPrintable(QString::number(got[a], 'g', 12)));
            QVERIFY2(std::abs(r->fit.bias[a] - bias[a]) < 0.5, qPrintable(QString::number(r->fit.bias[a], 'g', 12)));
        }
        QVERIFY(std::abs(r->fit.T(0, 1) - -0.00335929903323) < 2e-4);
        QVERIFY(std::abs(r->fit.T(0, 2) - -0.00890639474323) < 2e-4);
        QVERIFY(std::abs(r->fit.T(1, 2) - -0.0213341193852) < 2e-4);
        QVERIFY(std::abs(r->fit.cost - 0.120131) < 1e-5);

        // Fitting the 38 interval means instead moves 1/k by < 0.04 and b by < 0.4 counts (README B4).
        MultiPositionOptions means = o;
        means.intervalSamples = 0;
        means.thresholdMultipliers = {6}; // the same 38 intervals (costs of means are not comparable across k)
        const auto rm = multiPositionCalibration(s->acc, means, &error);
        QVERIFY2(rm, qPrintable(error));
        QCOMPARE(rm->fit.samples, std::size_t(38));
        qInfo("means: 1/k = %.4f %.4f %.4f, b = %.3f %.3f %.3f", rm->fit.inverseScale()[0], rm->fit.inverseScale()[1],
              rm->fit.inverseScale()[2], rm->fit.bias[0], rm->fit.bias[1], rm->fit.bias[2]);
        QVERIFY((rm->fit.inverseScale() - invScale).cwiseAbs().maxCoeff() < 0.04);
        QVERIFY((rm->fit.bias - bias).cwiseAbs().maxCoeff() < 0.4);

        // After calibration the 38 interval means have |a| = 9.81738 ± 0.00112 m/s².
        const auto rb = readBack(r->fit.calibration, r->positions, o.g);
        double mean = 0;
        for (const auto &x : rb)
            mean += (x.normError + o.g) / double(rb.size());
        QVERIFY2(std::abs(mean - 9.817384) < 2e-5, qPrintable(QString::number(mean, 'g', 9)));
    }

    void cliReproducesTheReferenceSessionsEndToEnd()
    {
        const QString dir = m_dir.path() + QStringLiteral("/");
        // imucal's annotated session (raw counts, part labels): its published b_a.
        imulab::test::CliRun r = imulab::test::runCli({QStringLiteral("calibrate"), dir + QStringLiteral("imucal_annotated_session.csv"), QStringLiteral("--unit"),
                     QStringLiteral("counts"), QStringLiteral("--g"), QStringLiteral("9.81")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const double ba[3] = {-6.018868019671572, -48.287874016760156, -28.96636637224333};
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::abs(o.value(QLatin1String("bias")).toArray()[a].toDouble() / ba[a] - 1) < 1e-9);
        QVERIFY(o.value(QLatin1String("scale_factor")).isNull());
        // imu_tk's recording with the norm fit: 38 intervals, its inverse scales.
        r = imulab::test::runCli({QStringLiteral("calibrate"), dir + QStringLiteral("imu_tk_xsens_acc.csv"), QStringLiteral("--method"),
                 QStringLiteral("norm"), QStringLiteral("--unit"), QStringLiteral("counts"), QStringLiteral("--g"),
                 QStringLiteral("9.81744"), QStringLiteral("--init-static"), QStringLiteral("50s")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonObject iv = o.value(QLatin1String("intervals")).toObject();
        QCOMPARE(iv.value(QLatin1String("count")).toInt(), 38);
        QCOMPARE(iv.value(QLatin1String("threshold_multiplier")).toDouble(), 6.0);
        const QJsonArray inv = o.value(QLatin1String("misalignment")).toObject().value(QLatin1String("inverse_scale")).toArray();
        QVERIFY(std::abs(inv[0].toDouble() / 414.458873925 - 1) < 1e-4);
    }
};

IMULAB_REFDATA_TEST_MAIN(TestCalibrationRefdata)
#include "tst_calibration_refdata.moc"
