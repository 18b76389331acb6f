#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"
#include "cli/StoredRecording.h"

#include "analysis/calibration/CalibrationJson.h"
#include "analysis/calibration/AutoPositions.h"
#include "analysis/calibration/LeastSquaresFit.h"
#include "analysis/calibration/LevelCheck.h"
#include "analysis/calibration/NormFit.h"
#include "analysis/calibration/PositionRecording.h"
#include "analysis/calibration/SixPosition.h"
#include "units/Duration.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace imulab::cli {

using namespace calibration;

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::CalibrateCommand", s); }


QJsonObject misalignmentJson(const Misalignment &m)
{
    return QJsonObject{
        {QStringLiteral("convention"), misalignmentConvention()},
        {QStringLiteral("gains"), toJson(m.gains)},
        {QStringLiteral("directions"), toJson(m.directions)},
        {QStringLiteral("axis_deg"), toJson(m.axisDeg)},
        {QStringLiteral("non_orthogonality_deg"),
         QJsonObject{{QStringLiteral("xy"), m.nonOrthogonalityDeg[0]},
                     {QStringLiteral("xz"), m.nonOrthogonalityDeg[1]},
                     {QStringLiteral("yz"), m.nonOrthogonalityDeg[2]}}},
    };
}

QJsonObject positionsJson(const std::vector<PositionStats> &positions, const AccelCalibration &cal, double g)
{
    QJsonObject out;
    const auto rb = readBack(cal, positions, g);
    for (std::size_t k = 0; k < positions.size(); ++k) {
        const auto &p = positions[k];
        QJsonObject o{{QStringLiteral("rows"), QJsonArray{double(p.begin), double(p.end)}},
                      {QStringLiteral("n"), double(p.n)},
                      {QStringLiteral("mean"), toJson(p.mean)},
                      {QStringLiteral("std"), toJson(p.std)},
                      {QStringLiteral("norm_error_after"), rb[k].normError}};
        if (p.up) {
            o.insert(QStringLiteral("up"), toJson(*p.up));
            o.insert(QStringLiteral("tilt_deg"), p.tiltDeg);
            // After removing the fitted bias: closer to the placement tilt (still includes misalignment).
            o.insert(QStringLiteral("tilt_deg_bias_removed"), levelOf(p.mean - cal.bias, *p.up).tiltDeg);
        } else {
            // Unknown orientation: the angle of the calibrated vector from the nearest sensor axis.
            const Eigen::Vector3d c = rb[k].corrected;
            Eigen::Index axis = 0;
            c.cwiseAbs().maxCoeff(&axis);
            Eigen::Vector3d up = Eigen::Vector3d::Zero();
            up[axis] = c[axis] >= 0 ? 1 : -1;
            o.insert(QStringLiteral("nearest_axis"), Orientation{int(axis), c[axis] >= 0 ? 1 : -1}.name());
            o.insert(QStringLiteral("tilt_deg"), levelOf(c, up).tiltDeg);
        }
        if (p.gyroMean)
            o.insert(QStringLiteral("gyro_mean"), toJson(*p.gyroMean));
        if (p.temperature)
            o.insert(QStringLiteral("temperature_c"), *p.temperature);
        // A tumble may visit a label twice; keep every pose.
        QString key = p.label;
        for (int copy = 2; out.contains(key); ++copy)
            key = QStringLiteral("%1 #%2").arg(p.label).arg(copy);
        out.insert(key, o);
    }
    return out;
}

QJsonObject gravityCheckJson(const AccelCalibration &cal, const std::vector<PositionStats> &positions, bool physical)
{
    const GravityCheck c = gravityCheck(cal, positions);
    QJsonObject o{{QStringLiteral("mean_norm_after"), c.meanNormAfter}};
    o.insert(QStringLiteral("mean_norm_before"), physical ? QJsonValue(c.meanNormBefore) : QJsonValue());
    return o;
}

/// Plain-text report: every number with its unit.
QString textReport(const QJsonObject &o)
{
    const QString unitKey = o.value(QLatin1String("unit")).toString();
    const QString unit = unitKey == QLatin1String("m/s^2") ? QString::fromUtf8("m/s²") : unitKey;
    auto vec = [](const QJsonValue &v, int prec) {
        QStringList parts;
        for (const auto &x : v.toArray())
            parts << QString::number(x.toDouble(), 'f', prec);
        return parts.join(QStringLiteral(", "));
    };
    QString t;
    t += tr("method: %1\n").arg(o.value(QLatin1String("method")).toString());
    t += tr("local gravity: %1 m/s² (%2)\n")
             .arg(o.value(QLatin1String("g")).toDouble(), 0, 'f', 5)
             .arg(o.value(QLatin1String("g_source")).toString());
    const int bp = unitKey == QLatin1String("counts") ? 3 : 6;
    t += tr("bias: %1 %2 (%3)\n").arg(vec(o.value(QLatin1String("bias")), bp), unit, o.value(QLatin1String("bias_rule")).toString());
    if (o.contains(QLatin1String("bias_all_six")))
        t += tr("bias, mean of all six: %1 %2\n").arg(vec(o.value(QLatin1String("bias_all_six")), bp), unit);
    if (o.value(QLatin1String("scale_factor")).isArray()) {
        QStringList parts;
        for (const auto &x : o.value(QLatin1String("scale_factor")).toArray())
            parts << QString::number(x.toDouble() * 100, 'f', 4);
        t += tr("scale factor S: %1 %\n").arg(parts.join(QStringLiteral(", ")));
    }
    t += tr("M (output = M·true + bias), %1 per m/s²:\n").arg(unit);
    for (const auto &row : o.value(QLatin1String("M")).toArray())
        t += QStringLiteral("  ") + vec(row, 8) + QLatin1Char('\n');
    const QJsonObject mis = o.value(QLatin1String("misalignment")).toObject();
    t += tr("axis misalignment: %1 °\n").arg(vec(mis.value(QLatin1String("axis_deg")), 4));
    const QJsonObject no = mis.value(QLatin1String("non_orthogonality_deg")).toObject();
    t += tr("non-orthogonality xy, xz, yz: %1, %2, %3 °\n")
             .arg(no.value(QLatin1String("xy")).toDouble(), 0, 'f', 4)
             .arg(no.value(QLatin1String("xz")).toDouble(), 0, 'f', 4)
             .arg(no.value(QLatin1String("yz")).toDouble(), 0, 'f', 4);
    const QJsonObject res = o.value(QLatin1String("residual")).toObject();
    const QString resUnit = res.value(QLatin1String("unit")).toString();
    t += tr("residual: %1 %2 (%3)\n")
             .arg(res.value(QLatin1String("value")).toDouble(), 0, 'g', 6)
             .arg(resUnit == QLatin1String("m/s^2") ? QString::fromUtf8("m/s²") : resUnit,
                  res.value(QLatin1String("definition")).toString());
    const QJsonObject gc = o.value(QLatin1String("gravity_check")).toObject();
    if (gc.value(QLatin1String("mean_norm_before")).isDouble())
        t += tr("mean |a| before → after calibration: %1 → %2 m/s²\n")
                 .arg(gc.value(QLatin1String("mean_norm_before")).toDouble(), 0, 'f', 4)
                 .arg(gc.value(QLatin1String("mean_norm_after")).toDouble(), 0, 'f', 4);
    else
        t += tr("mean |a| after calibration: %1 m/s²\n").arg(gc.value(QLatin1String("mean_norm_after")).toDouble(), 0, 'f', 4);
    if (o.contains(QLatin1String("intervals"))) {
        const QJsonObject iv = o.value(QLatin1String("intervals")).toObject();
        t += tr("static intervals used: %1 (threshold %2 × reference ‖var‖ = %3 %4)\n")
                 .arg(iv.value(QLatin1String("count")).toInt())
                 .arg(iv.value(QLatin1String("threshold_multiplier")).toDouble())
                 .arg(iv.value(QLatin1String("threshold")).toDouble(), 0, 'g', 6)
                 .arg(unitKey == QLatin1String("counts") ? QString::fromUtf8("counts²") : QString::fromUtf8("(m/s²)²"));
    }
    if (o.contains(QLatin1String("gyro_bias")))
        t += tr("gyro bias: %1 %2%3\n")
                 .arg(vec(o.value(QLatin1String("gyro_bias")), 7), o.value(QLatin1String("gyro_unit")).toString(),
                      o.value(QLatin1String("earth_rate_removed")).toBool() ? tr(" (vertical Earth rate removed)") : QString());
    t += tr("positions (n, tilt, |â| − g):\n");
    const QJsonObject pos = o.value(QLatin1String("positions")).toObject();
    for (auto it = pos.begin(); it != pos.end(); ++it) {
        const QJsonObject p = it.value().toObject();
        t += tr("  %1: %2 samples, tilt %3, %4 m/s²\n")
                 .arg(it.key())
                 .arg(p.value(QLatin1String("n")).toInt())
                 .arg(formatTilt(p.value(QLatin1String("tilt_deg")).toDouble()))
                 .arg(p.value(QLatin1String("norm_error_after")).toDouble(), 0, 'g', 4);
    }
    return t;
}

/// What every method needs besides its own input.
struct MethodContext
{
    const PositionRecording &session;
    double g;
    std::optional<double> latitude;
    bool physical;
};

/// The gyroscope keys of six and lsq (the same meaning and units).
void insertGyroStatic(QJsonObject &o, const GyroStatic &gyro, const MethodContext &c)
{
    o.insert(QStringLiteral("gyro_unit"), inputUnitName(units::Quantity::AngularRate, c.session.gyroUnit));
    o.insert(QStringLiteral("gyro_bias"), toJson(gyro.bias));
    o.insert(QStringLiteral("gyro_g_sensitivity"), toJson(gyro.gSensitivity));
    o.insert(QStringLiteral("gyro_g_sensitivity_unit"), inputUnitName(units::Quantity::AngularRate, c.session.gyroUnit) + QStringLiteral(" per m/s^2"));
    o.insert(QStringLiteral("earth_rate_removed"), gyro.earthRateRemoved);
    if (gyro.earthRateRemoved)
        o.insert(QStringLiteral("earth_rate_vertical_rad_s"), gyro.earthRateVertical);
}

bool addSixPosition(QJsonObject &o, const std::vector<PositionStats> &stats, const MethodContext &c, QString *error)
{
    SixPositionOptions opt;
    opt.g = c.g;
    opt.physicalUnits = c.physical;
    opt.latitude = c.latitude;
    const auto r = sixPosition(stats, opt, error);
    if (!r)
        return false;
    o.insert(QStringLiteral("bias"), toJson(r->calibration.bias));
    o.insert(QStringLiteral("bias_rule"), tr("on-axis pair mean b_i = (l+i,i + l-i,i)/2 (De Pasquale eq. 3), used to correct"));
    o.insert(QStringLiteral("bias_all_six"), toJson(r->biasAllSix));
    o.insert(QStringLiteral("scale_factor"), r->scaleFactor ? QJsonValue(toJson(*r->scaleFactor)) : QJsonValue());
    o.insert(QStringLiteral("M"), toJson(r->calibration.M));
    o.insert(QStringLiteral("cross_coupling"), toJson(r->crossCoupling));
    o.insert(QStringLiteral("misalignment"), misalignmentJson(r->misalignment));
    o.insert(QStringLiteral("residual"),
             QJsonObject{{QStringLiteral("value"), r->residual},
                         {QStringLiteral("unit"), inputUnitName(units::Quantity::Acceleration, c.session.accUnit)},
                         {QStringLiteral("definition"), tr("rms of l_k - (M u_k + bias_all_six) over the 18 equations")},
                         {QStringLiteral("readback_rms_norm_error"), rmsNormError(readBack(r->calibration, r->positions, c.g))},
                         {QStringLiteral("readback_unit"), QStringLiteral("m/s^2")}});
    o.insert(QStringLiteral("uncertainty"),
             QJsonObject{{QStringLiteral("definition"), tr("1 sigma from the position noise (std/sqrt(n), white noise): a lower bound")},
                         {QStringLiteral("M"), toJson(r->sigmaM)},
                         {QStringLiteral("bias"), toJson(r->sigmaBias)}});
    o.insert(QStringLiteral("positions"), positionsJson(r->positions, r->calibration, c.g));
    o.insert(QStringLiteral("gravity_check"), gravityCheckJson(r->calibration, r->positions, c.physical));
    if (r->gyro)
        insertGyroStatic(o, *r->gyro, c);
    return true;
}

bool addLeastSquares(QJsonObject &o, const std::vector<PositionStats> &stats, const MethodContext &c, QString *error)
{
    const auto r = leastSquaresFit(stats, c.g, error);
    if (!r)
        return false;
    std::vector<PositionStats> used;
    for (const auto &s : stats)
        if (s.up)
            used.push_back(s);
    o.insert(QStringLiteral("bias"), toJson(r->calibration.bias));
    o.insert(QStringLiteral("bias_rule"), tr("least-squares bias"));
    o.insert(QStringLiteral("scale_factor"),
             c.physical ? QJsonValue(toJson(Eigen::Vector3d(r->calibration.M.diagonal().array() - 1.0))) : QJsonValue());
    o.insert(QStringLiteral("M"), toJson(r->calibration.M));
    Eigen::Matrix3d cc = r->calibration.M;
    cc.diagonal().setZero();
    o.insert(QStringLiteral("cross_coupling"), toJson(cc));
    o.insert(QStringLiteral("misalignment"), misalignmentJson(decomposeSensitivity(r->calibration.M)));
    o.insert(QStringLiteral("residual"),
             QJsonObject{{QStringLiteral("value"), r->residual},
                         {QStringLiteral("unit"), inputUnitName(units::Quantity::Acceleration, c.session.accUnit)},
                         {QStringLiteral("definition"), tr("sigma-hat = sqrt(|Y - A X|^2 / (3N - 12))")},
                         {QStringLiteral("degrees_of_freedom"), r->degreesOfFreedom}});
    o.insert(QStringLiteral("uncertainty"),
             QJsonObject{{QStringLiteral("definition"), tr("1 sigma = sigma-hat sqrt(diag((A^T A)^-1))")},
                         {QStringLiteral("M"), toJson(r->sigmaM)},
                         {QStringLiteral("bias"), toJson(r->sigmaBias)},
                         {QStringLiteral("scale_factor"), toJson(Eigen::Vector3d(r->sigmaM.diagonal()))}});
    o.insert(QStringLiteral("positions"), positionsJson(used, r->calibration, c.g));
    o.insert(QStringLiteral("gravity_check"), gravityCheckJson(r->calibration, used, c.physical));
    if (const auto gyro = gyroLeastSquares(used, c.g, c.latitude))
        insertGyroStatic(o, *gyro, c);
    return true;
}

bool addNormFit(QJsonObject &o, const MultiPositionOptions &opt, const MethodContext &c, QString *error)
{
    const auto r = multiPositionCalibration(c.session.acc, opt, error);
    if (!r)
        return false;
    const auto &f = r->fit;
    o.insert(QStringLiteral("bias"), toJson(f.bias));
    o.insert(QStringLiteral("bias_rule"), tr("fitted bias"));
    o.insert(QStringLiteral("scale_factor"),
             c.physical ? QJsonValue(toJson(Eigen::Vector3d(f.calibration.M.diagonal().array() - 1.0))) : QJsonValue());
    o.insert(QStringLiteral("M"), toJson(f.calibration.M));
    Eigen::Matrix3d cc = f.calibration.M;
    cc.diagonal().setZero();
    o.insert(QStringLiteral("cross_coupling"), toJson(cc));
    QJsonObject mis = misalignmentJson(decomposeSensitivity(f.calibration.M));
    mis.insert(QStringLiteral("fit_model"), tr("corrected = T K (raw - b), T unit upper-triangular (imu_tk: body frame = accelerometer frame)"));
    mis.insert(QStringLiteral("T"), toJson(f.T));
    mis.insert(QStringLiteral("K"), toJson(f.scale));
    mis.insert(QStringLiteral("inverse_scale"), toJson(f.inverseScale()));
    o.insert(QStringLiteral("misalignment"), mis);
    o.insert(QStringLiteral("residual"),
             QJsonObject{{QStringLiteral("value"), f.rms},
                         {QStringLiteral("unit"), QStringLiteral("m/s^2")},
                         {QStringLiteral("definition"), tr("rms of g - |T K (x - b)| over the fitted samples")},
                         {QStringLiteral("cost"), f.cost},
                         {QStringLiteral("samples"), double(f.samples)},
                         {QStringLiteral("iterations"), f.iterations}});
    const auto s = f.sigma;
    o.insert(QStringLiteral("uncertainty"),
             QJsonObject{{QStringLiteral("definition"), tr("1 sigma = sqrt(diag(sigma-hat^2 (J^T J)^-1))")},
                         {QStringLiteral("T_xy_xz_yz"), QJsonArray{s[0], s[1], s[2]}},
                         {QStringLiteral("K"), QJsonArray{s[3], s[4], s[5]}},
                         {QStringLiteral("bias"), QJsonArray{s[6], s[7], s[8]}}});
    QJsonArray used;
    for (const auto &iv : r->intervals)
        used.append(QJsonArray{double(iv.begin), double(iv.end)});
    QJsonArray trials;
    for (const auto &t : r->trials)
        trials.append(QJsonObject{{QStringLiteral("multiplier"), t.multiplier},
                                  {QStringLiteral("intervals"), double(t.intervals)},
                                  {QStringLiteral("cost"), t.cost ? QJsonValue(*t.cost) : QJsonValue()}});
    o.insert(QStringLiteral("intervals"),
             QJsonObject{{QStringLiteral("count"), double(r->intervals.size())},
                         {QStringLiteral("rows"), used},
                         {QStringLiteral("threshold_multiplier"), r->thresholdMultiplier},
                         {QStringLiteral("threshold"), r->threshold},
                         {QStringLiteral("threshold_unit"), c.physical ? QStringLiteral("(m/s^2)^2") : QStringLiteral("counts^2")},
                         {QStringLiteral("reference_variance_norm"), r->referenceVarianceNorm},
                         {QStringLiteral("initial_static_samples"), double(opt.initialStaticSamples)},
                         {QStringLiteral("window_samples"), double(opt.window)},
                         {QStringLiteral("trials"), trials}});
    o.insert(QStringLiteral("positions"), positionsJson(r->positions, f.calibration, c.g));
    o.insert(QStringLiteral("gravity_check"), gravityCheckJson(f.calibration, r->positions, c.physical));
    o.insert(QStringLiteral("pose_constraint"),
             QJsonObject{{QStringLiteral("rank"), r->constraint.rank},
                         {QStringLiteral("parameters"), 9},
                         {QStringLiteral("condition"), std::isfinite(r->constraint.condition) ? QJsonValue(r->constraint.condition)
                                                                                               : QJsonValue()}});
    if (!r->constraint.constrained()) {
        // Six faces satisfy |a| = g for a whole family of misalignments: say so instead of printing one.
        QJsonArray warnings = o.value(QStringLiteral("warnings")).toArray();
        warnings.append(tr("the %1 static intervals determine only %2 of the 9 parameters (pose-design condition number %3, "
                           "above %4): the misalignment and scale factors are fitted to noise; for axis-aligned faces use "
                           "--method six or lsq, or add poses between the faces")
                            .arg(r->intervals.size())
                            .arg(r->constraint.rank)
                            .arg(r->constraint.condition, 0, 'g', 3)
                            .arg(PoseConstraint::kConditionLimit));
        o.insert(QStringLiteral("warnings"), warnings);
    }
    if (!c.session.gyro[0].empty()) {
        // imu_tk's gyro bias: the initial static period, with its up direction from the calibrated
        // accelerometer so the vertical Earth rate can be removed.
        Eigen::Vector3d accMean, gyroMean, sd;
        meanAndStd(c.session.acc, 0, opt.initialStaticSamples, accMean, sd);
        meanAndStd(c.session.gyro, 0, opt.initialStaticSamples, gyroMean, sd);
        o.insert(QStringLiteral("gyro_unit"), inputUnitName(units::Quantity::AngularRate, c.session.gyroUnit));
        o.insert(QStringLiteral("gyro_bias"), toJson(staticGyroBias(gyroMean, f.calibration.apply(accMean), c.latitude)));
        o.insert(QStringLiteral("gyro_bias_rule"), tr("mean of the initial static period"));
        o.insert(QStringLiteral("earth_rate_removed"), c.latitude.has_value());
    }
    return true;
}

QString details()
{
    return tr(
        "INPUT is a CSV or whitespace table with columns acc_x,acc_y,acc_z (gyro_* or gyr_* and t, temp when "
        "present).\n\n"
        "Methods:\n"
        "  six   the six-position closed form of De Pasquale & Soma (2010), eqs. 3-4 (= Ferraris/imucal):\n"
        "        M[:,i] = (l+i - l-i)/2g; bias b_i = (l+i,i + l-i,i)/2 (the paper's on-axis rule, used to\n"
        "        correct) and the mean of all six (reported as bias_all_six); S_i = M_ii - 1.\n"
        "  lsq   least squares over N >= 6 poses of known orientation, with the residual and 1-sigma of\n"
        "        every parameter (six standard poses give the same M and the mean-of-six bias).\n"
        "  norm  unknown orientations (imu_tk): static intervals detected automatically, then bias, scales\n"
        "        and 3 misalignments fitted so every static pose has |a| = g.\n\n"
        "Positions: a label column (--labels, or a column named label/position/part) with +x,-x,+y,-y,+z,-z "
        "or imucal's x_p,x_a,y_p,y_a,z_p,z_a (other labels are ignored), or --sections FILE.json "
        "{\"+x\": {\"start\": 0, \"end\": 1200}, ...} with rows [start, end); a section may give \"up\": [x, y, z] "
        "(the sensor-frame direction that points up) for lsq. With neither, six and lsq find the still poses "
        "themselves (3 x the median moving std, 1 s window, 1.3 s dwell) and name each by its nearest face.\n\n"
        "Gravity: --g in m/s^2, else normal gravity (WGS-84 Somigliana) from --latitude and --altitude, else "
        "9.80665 m/s^2. --latitude also removes the vertical Earth rate from the gyro figures.\n"
        "Units (--unit): m/s^2 (default), g, mg (converted to m/s^2), counts (raw; M is then counts per m/s^2 "
        "and S is not defined). --gyro-unit: rad/s (default), deg/s, counts.\n"
        "norm: --init-static is the static period at the start used as the noise reference (default 30s; "
        "needs a t column or --rate); --interval-samples is the number of samples taken from each interval "
        "(default 100, as imu_tk; 0 = interval means).\n\n"
        "Output: JSON (default) with method, g, unit, bias, bias_all_six, scale_factor, M, misalignment, "
        "residual, positions, gravity_check, uncertainty, gyro_bias and gyro_g_sensitivity (six, lsq), intervals "
        "and pose_constraint (norm), warnings (when there are); or --format text. norm warns when its static "
        "poses cannot determine the nine parameters (six axis-aligned faces give rank 6).\n"
        "Exit status 1 with the reason when the data cannot give a calibration (a position missing or twice, "
        "the wrong sign, too few static intervals, a singular fit).\n\n"
        "Example: imulab-cli calibrate six.csv --labels position --latitude 45.06 --altitude 240");
}

void addOptions(QCommandLineParser &p)
{
    p.addOptions({
        {QStringLiteral("labels"), tr("Column with each row's position label."), tr("COLUMN")},
        {QStringLiteral("sections"), tr("JSON file mapping labels to row ranges."), tr("FILE")},
        {QStringLiteral("method"), tr("six (default), lsq or norm."), tr("METHOD"), QStringLiteral("six")},
        {QStringLiteral("rate"), tr("Sample rate in Hz, when the file has no t column."), tr("HZ")},
        {{QStringLiteral("g"), QStringLiteral("gravity")}, tr("Local gravity in m/s² (--g or --gravity, as simulate)."), tr("VALUE")},
        {QStringLiteral("latitude"), tr("Latitude in degrees: normal gravity and the Earth rate."), tr("DEG")},
        {QStringLiteral("altitude"), tr("Height in m for normal gravity (default 0)."), tr("M")},
        {QStringLiteral("unit"), tr("Accelerometer unit: m/s^2 (default), g, mg, counts."), tr("UNIT"), QStringLiteral("m/s^2")},
        {QStringLiteral("gyro-unit"), tr("Gyroscope unit: rad/s (default), deg/s, counts."), tr("UNIT"), QStringLiteral("rad/s")},
        {QStringLiteral("init-static"), tr("norm: initial static period (default 30s)."), tr("D"), QStringLiteral("30s")},
        {QStringLiteral("interval-samples"), tr("norm: samples per static interval (default 100; 0 = means)."), tr("N"),
         QStringLiteral("100")},
        {QStringLiteral("format"), tr("json (default) or text."), tr("FORMAT"), QStringLiteral("json")},
        outputOption(),
    });
    addStoredRecordingOptions(p);
}

namespace {
/// A stored recording as a position recording: its samples in SI, its labelled position segments
/// as sections (rows whose time falls inside each segment).
PositionRecording storedPositionRecording(const QCommandLineParser &p, QString *description)
{
    const auto r = loadStoredRecording(p);
    *description = r.description;
    PositionRecording s;
    s.acc = r.samples.acc;
    s.gyro = r.samples.gyro;
    s.t = r.samples.t;
    s.temperature = r.samples.temp;
    for (const auto &seg : r.segments) {
        const auto b = std::lower_bound(s.t.begin(), s.t.end(), seg.tStart) - s.t.begin();
        const auto e = std::upper_bound(s.t.begin(), s.t.end(), seg.tEnd) - s.t.begin();
        if (e <= b)
            continue;
        Section section{seg.label, std::size_t(b), std::size_t(e), std::nullopt};
        if (const auto o = parsePositionLabel(seg.label))
            section.up = o->up();
        s.sections.push_back(section);
    }
    return s;
}
} // namespace

int run(const QCommandLineParser &p, Messages &messages)
{
    const bool stored = wantsStoredRecording(p);
    const QString method = choiceOption(p, QStringLiteral("method"), {"six", "lsq", "norm"});
    const QString format = choiceOption(p, QStringLiteral("format"), {"json", "text"});
    PositionRecordingOptions so;
    const auto accUnit = parseInputUnit(units::Quantity::Acceleration, p.value(QStringLiteral("unit")));
    if (!accUnit)
        throw Failure::usage(tr("--unit: '%1' is not m/s^2, g, mg or counts").arg(p.value(QStringLiteral("unit"))));
    const auto gyroUnit = parseInputUnit(units::Quantity::AngularRate, p.value(QStringLiteral("gyro-unit")));
    if (!gyroUnit)
        throw Failure::usage(tr("--gyro-unit: '%1' is not rad/s, deg/s or counts").arg(p.value(QStringLiteral("gyro-unit"))));
    so.accUnit = *accUnit;
    so.gyroUnit = *gyroUnit;
    so.labelsColumn = p.value(QStringLiteral("labels"));
    so.sectionsFile = p.value(QStringLiteral("sections"));
    if (!so.labelsColumn.isEmpty() && !so.sectionsFile.isEmpty())
        throw Failure::usage(tr("--labels and --sections both name the positions: give one"));
    if (p.isSet(QStringLiteral("altitude")) && !p.isSet(QStringLiteral("latitude")))
        throw Failure::usage(tr("--altitude needs --latitude (normal gravity depends on both)"));

    std::optional<double> latitude;
    if (p.isSet(QStringLiteral("latitude")))
        latitude = numberOption(p, QStringLiteral("latitude"), -90, 90) * units::kDegree;
    double g = units::kStandardGravity;
    QString gSource = tr("standard gravity (no --g or --latitude given)");
    if (p.isSet(QStringLiteral("g"))) {
        g = numberOption(p, QStringLiteral("g"), 9.7, 9.9);
        gSource = tr("given");
    } else if (latitude) {
        const double h = p.isSet(QStringLiteral("altitude")) ? numberOption(p, QStringLiteral("altitude"), -500, 9000) : 0.0;
        g = units::normalGravity(*latitude, h);
        gSource = tr("WGS-84 normal gravity at %1° latitude, %2 m").arg(*latitude / units::kDegree).arg(h);
    }
    std::optional<double> rate;
    if (p.isSet(QStringLiteral("rate")))
        rate = numberOption(p, QStringLiteral("rate"), 0.1, 100000);
    const auto initStatic = units::parseDuration(p.value(QStringLiteral("init-static")));
    if (!initStatic || *initStatic <= 0)
        throw Failure::usage(tr("--init-static: '%1' is not a duration such as 30s").arg(p.value(QStringLiteral("init-static"))));
    bool nOk = false;
    const int intervalSamples = p.value(QStringLiteral("interval-samples")).toInt(&nOk);
    if (!nOk || intervalSamples < 0)
        throw Failure::usage(tr("--interval-samples: '%1' is not a non-negative integer").arg(p.value(QStringLiteral("interval-samples"))));

    QString error;
    QString input = stored ? QString() : p.positionalArguments().first();
    const auto session = stored ? std::optional(storedPositionRecording(p, &input)) : readPositionRecording(input, so, &error);
    if (!session)
        throw Failure{error};
    const bool physical = !session->accUnit.counts();
    std::optional<double> fs = rate;
    if (!fs && session->t.size() > 1 && session->t.back() > session->t.front())
        fs = double(session->t.size() - 1) / (session->t.back() - session->t.front());

    QJsonObject o{{QStringLiteral("method"), method},
                  {QStringLiteral("g"), g},
                  {QStringLiteral("g_source"), gSource},
                  {QStringLiteral("unit"), inputUnitName(units::Quantity::Acceleration, session->accUnit)},
                  {QStringLiteral("input"), input},
                  {QStringLiteral("rows"), double(session->rows())}};

    std::vector<Section> sections = session->sections;
    if (method != QLatin1String("norm")) {
        o.insert(QStringLiteral("positions_from"), !so.sectionsFile.isEmpty() ? QStringLiteral("sections file")
                                                   : sections.empty()         ? QStringLiteral("detected")
                                                                              : QStringLiteral("label column"));
        if (sections.empty()) {
            // No labels: find the still poses and name each by its nearest face (any order).
            if (!physical || !fs)
                throw Failure{tr("%1 has no position labels: give --labels COLUMN or --sections FILE.json (automatic "
                                 "detection needs m/s², g or mg and a t column or --rate), or use --method norm")
                                  .arg(input)};
            const auto detected = detectPositions(session->acc, *fs, std::size_t(std::lround(2.0 * *fs)));
            sections = detected.sections;
            o.insert(QStringLiteral("detection"),
                     QJsonObject{{QStringLiteral("noise_std"), detected.noiseStd},
                                 {QStringLiteral("threshold"), detected.config.threshold},
                                 {QStringLiteral("unit"), QStringLiteral("m/s^2")},
                                 {QStringLiteral("window_samples"), double(detected.config.window)},
                                 {QStringLiteral("min_dwell_samples"), double(detected.config.minDwell)},
                                 {QStringLiteral("positions"), double(sections.size())}});
        }
    }
    std::vector<PositionStats> stats;
    for (const auto &s : sections)
        stats.push_back(positionStats(s, session->acc, session->gyro, session->temperature));

    const MethodContext context{*session, g, latitude, physical};
    bool done = false;
    if (method == QLatin1String("six")) {
        done = addSixPosition(o, stats, context, &error);
    } else if (method == QLatin1String("lsq")) {
        done = addLeastSquares(o, stats, context, &error);
    } else {
        MultiPositionOptions opt;
        opt.g = g;
        opt.intervalSamples = std::size_t(intervalSamples);
        if (!session->t.empty() && session->t.back() - session->t.front() <= *initStatic)
            throw Failure{tr("the recording (%1) is not longer than the initial static period --init-static %2")
                              .arg(units::formatDuration(session->t.back() - session->t.front()), units::formatDuration(*initStatic))};
        if (!session->t.empty())
            opt.initialStaticSamples = initialStaticSamples(session->t, *initStatic);
        else if (fs)
            opt.initialStaticSamples = std::size_t(std::lround(*initStatic * *fs)) + 1;
        else
            throw Failure::usage(tr("%1 has no t column: give --rate HZ for the initial static period").arg(input));
        done = addNormFit(o, opt, context, &error);
    }
    if (!done)
        throw Failure{error};
    for (const auto &w : o.value(QStringLiteral("warnings")).toArray())
        messages.say(tr("warning: %1").arg(w.toString()));

    storecli::writeOutput(p.value(QStringLiteral("output")), format == QLatin1String("json")
                                                                 ? QJsonDocument(o).toJson(QJsonDocument::Indented)
                                                                 : textReport(o).toUtf8());
    return Ok;
}

} // namespace

/// `imulab-cli calibrate`: accelerometer (and gyro bias) calibration from static positions, as in
/// De Pasquale & Somà (2010) and the imu_tk multi-position method.
std::unique_ptr<Command> calibrateCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("calibrate"), tr("Bias, scale factors and cross-coupling from a static calibration recording"),
                       tr("(INPUT | --db FILE --recording ID) [--labels COLUMN] [--sections FILE.json] [--method six|lsq|norm] "
                          "[--rate HZ] [--g VALUE | --latitude DEG --altitude M] [--unit UNIT] [--gyro-unit UNIT] "
                          "[--init-static D] [--interval-samples N] [--format json|text] [-o FILE]"),
                       {{QStringLiteral("INPUT"), tr("The recording."),
                         tr("missing INPUT (the recording to calibrate, or --db FILE --recording ID)"), QStringLiteral("recording")}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
