// Table 6 of De Pasquale & Somà (2010) fed to the comparison two ways, and the paper's spreads come
// back to its printed digits (0.252 → 2.955 mg, 0.025 → 0.087 %): as stored calibration results, and
// as six positions read by a unit with those biases and scale factors (exact means), calibrated.
#include "analysis/calibration/CalibrationJson.h"
#include "analysis/calibration/SixPosition.h"
#include "procedure/CampaignComparison.h"
#include "store/Database.h"
#include "units/Units.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imulab;

namespace {

const Eigen::Vector3d kBiasBefore = Eigen::Vector3d(-4.9, -4.4, -4.7) * units::kMilliG;
const Eigen::Vector3d kBiasAfter = Eigen::Vector3d(-6.8, -8.3, -2.6) * units::kMilliG;
const Eigen::Vector3d kScaleBefore = Eigen::Vector3d(-0.02, -0.07, -0.05) * 1e-2;
const Eigen::Vector3d kScaleAfter = Eigen::Vector3d(-0.14, 0.01, -0.14) * 1e-2;

double printed(double v, double unit) { return std::round(v / unit * 1000) / 1000; }

/// The six positions' exact means for output = diag(1 + S)·g·up + bias.
std::vector<calibration::PositionStats> sixPositions(const Eigen::Vector3d &bias, const Eigen::Vector3d &scale, double g)
{
    std::vector<calibration::PositionStats> out;
    const char *labels[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (int k = 0; k < 6; ++k) {
        calibration::PositionStats p;
        p.label = QLatin1String(labels[k]);
        Eigen::Vector3d up = Eigen::Vector3d::Zero();
        up[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
        p.up = up;
        p.n = 1000;
        p.mean = (Eigen::Vector3d::Ones() + scale).asDiagonal() * (g * up) + bias;
        p.std = Eigen::Vector3d::Constant(1e-4);
        out.push_back(p);
    }
    return out;
}

store::Result calibrationResult(const QJsonObject &coefficients)
{
    store::Result r;
    r.kind = store::ResultKind::Calibration;
    r.coefficients = coefficients;
    return r;
}

} // namespace

class TestCampaignComparison : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    std::unique_ptr<store::Connection> m_db;

    QJsonObject compare(const store::Result &before, const store::Result &after)
    {
        procedure::ComparisonInputs in;
        in.calibrationBefore = before;
        in.calibrationAfter = after;
        QString error;
        const auto report = procedure::compareResults(*m_db, in, comparison::Criteria{}, &error);
        if (!report)
            qFatal("%s", qPrintable(error));
        return report->json;
    }

    static void checkTable6(const QJsonObject &json)
    {
        const QJsonObject c = json.value(QStringLiteral("calibration")).toObject();
        QCOMPARE(printed(c.value(QStringLiteral("bias_spread_before")).toDouble(), units::kMilliG), 0.252);
        QCOMPARE(printed(c.value(QStringLiteral("bias_spread_after")).toDouble(), units::kMilliG), 2.955);
        QCOMPARE(printed(c.value(QStringLiteral("scale_spread_before")).toDouble(), 0.01), 0.025);
        QCOMPARE(printed(c.value(QStringLiteral("scale_spread_after")).toDouble(), 0.01), 0.087);
        const QJsonArray axes = c.value(QStringLiteral("axes")).toArray();
        QCOMPARE(printed(axes[1].toObject().value(QStringLiteral("bias_change")).toDouble(), units::kMilliG), -3.9);
        QCOMPARE(json.value(QStringLiteral("outcome")).toString(), QStringLiteral("degraded"));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QString error;
        m_db = store::Connection::open(m_dir.filePath(QStringLiteral("t.sqlite")), {}, &error);
        QVERIFY2(m_db, qPrintable(error));
    }

    void asCalibrationResults()
    {
        const auto result = [](const Eigen::Vector3d &b, const Eigen::Vector3d &s) {
            return calibrationResult({{QStringLiteral("bias"), calibration::toJson(b)}, {QStringLiteral("scale_factor"), calibration::toJson(s)}});
        };
        checkTable6(compare(result(kBiasBefore, kScaleBefore), result(kBiasAfter, kScaleAfter)));
    }

    void asSixPositionsReadByTheUnit()
    {
        const double g = 9.80535;
        QString error;
        const auto before = calibration::sixPosition(sixPositions(kBiasBefore, kScaleBefore, g), {g, true, std::nullopt}, &error);
        const auto after = calibration::sixPosition(sixPositions(kBiasAfter, kScaleAfter, g), {g, true, std::nullopt}, &error);
        QVERIFY2(before && after, qPrintable(error));
        QVERIFY((before->calibration.bias - kBiasBefore).norm() < 1e-12);
        checkTable6(compare(calibrationResult(calibration::sixPositionResultToJson(*before)),
                            calibrationResult(calibration::sixPositionResultToJson(*after))));
    }

    void aMalformedResultIsAnError()
    {
        procedure::ComparisonInputs in;
        in.calibrationBefore = calibrationResult({{QStringLiteral("bias"), QJsonArray{1, 2}}});
        in.calibrationAfter = in.calibrationBefore;
        QString error;
        QVERIFY(!procedure::compareResults(*m_db, in, comparison::Criteria{}, &error));
        QVERIFY2(error.contains(QStringLiteral("biases and scale factors")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestCampaignComparison)
#include "tst_campaigncomparison.moc"
