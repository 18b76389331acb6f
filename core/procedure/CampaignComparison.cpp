#include "procedure/CampaignComparison.h"

#include "analysis/calibration/Calibration.h"
#include "procedure/AllanResults.h"
#include "procedure/Campaign.h"
#include "procedure/SignalResults.h"
#include "procedure/StepResult.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imulab::procedure {

namespace cmp = comparison;

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::CampaignComparison", s); }

Eigen::Vector3d vector3(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    return {a.at(0).toDouble(std::nan("")), a.at(1).toDouble(std::nan("")), a.at(2).toDouble(std::nan(""))};
}

Eigen::Matrix3d matrix3(const QJsonValue &v)
{
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        m.row(r) = vector3(v.toArray().at(r)).transpose();
    return m;
}

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

/// after − before, element by element, of two numbers or equally shaped (nested) arrays.
QJsonValue difference(const QJsonValue &after, const QJsonValue &before)
{
    if (after.isArray() && before.isArray()) {
        QJsonArray out;
        const QJsonArray a = after.toArray(), b = before.toArray();
        for (qsizetype i = 0; i < std::min(a.size(), b.size()); ++i)
            out.append(difference(a[i], b[i]));
        return out;
    }
    return number(after.toDouble(std::nan("")) - before.toDouble(std::nan("")));
}

/// Where one side came from: `<side>_result` (a stored result's id) or `<side>_file`.
void source(QJsonObject &o, const char *side, const store::Result &r, const QString &file)
{
    if (file.isEmpty())
        o.insert(QStringLiteral("%1_result").arg(QLatin1String(side)), r.id);
    else
        o.insert(QStringLiteral("%1_file").arg(QLatin1String(side)), file);
}

/// Mean |a| over the first `seconds` of a static recording, raw and corrected with `cal`.
std::optional<std::pair<double, double>> gravityOf(const store::Connection &db, qint64 recordingId, const calibration::AccelCalibration &cal,
                                                   double seconds, QString *error)
{
    // Only the window is read: a paper static recording is 12 h, the check wants its first 15 min.
    const auto row = store::RecordingRepository(db, store::defaultActor()).byId(recordingId, error);
    if (!row)
        return std::nullopt;
    const double from = row->tFirst.value_or(-std::numeric_limits<double>::infinity());
    auto b = store::readRecording(db, recordingId, error, nullptr, kAccChannels | kTimeChannel, nullptr, from, from + seconds);
    if (!b)
        return std::nullopt;
    double raw = 0, corrected = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < b->size() && b->t[i] - b->t.front() <= seconds; ++i, ++n) {
        const Eigen::Vector3d a(b->acc[0][i], b->acc[1][i], b->acc[2][i]);
        raw += a.norm();
        corrected += cal.apply(a).norm();
    }
    if (n == 0) {
        if (error)
            *error = tr("recording %1 holds no samples").arg(recordingId);
        return std::nullopt;
    }
    return std::pair{raw / double(n), corrected / double(n)};
}

} // namespace

ComparisonInputs campaignInputs(const Campaign &c)
{
    ComparisonInputs in;
    const store::Step *signalBefore = nullptr, *signalAfter = nullptr;
    for (const auto &s : c.steps()) {
        switch (s.kind) {
        case store::StepKind::SixPosition: in.calibrationBefore = c.currentResult(s.position, store::ResultKind::Calibration); break;
        case store::StepKind::SixPositionAfter: in.calibrationAfter = c.currentResult(s.position, store::ResultKind::Calibration); break;
        case store::StepKind::StaticAllan: in.allanBefore = c.currentResult(s.position, store::ResultKind::Allan); break;
        case store::StepKind::StaticAllanAfter: in.allanAfter = c.currentResult(s.position, store::ResultKind::Allan); break;
        case store::StepKind::SignalTests: signalBefore = &s; break;
        case store::StepKind::SignalTestsAfter: signalAfter = &s; break;
        default: break;
        }
    }
    if (signalBefore && signalAfter)
        for (const auto &v : signalAfter->parameters.value(QStringLiteral("runs")).toArray()) {
            const QString name = v.toObject().value(QStringLiteral("name")).toString();
            const auto b = currentSignalTestResult(c, signalBefore->position, name);
            const auto a = currentSignalTestResult(c, signalAfter->position, name);
            if (b && a)
                in.signalRuns.emplace_back(*b, *a);
        }
    return in;
}

std::optional<ComparisonReport> compareResults(const store::Connection &db, const ComparisonInputs &in, const cmp::Criteria &criteria,
                                               QString *error, double gravitySeconds)
{
    ComparisonReport report;
    const auto used = [&](const std::optional<store::Result> &r) {
        if (!r || r->id <= 0) // one made from a file is not stored
            return;
        report.resultIds.push_back(r->id);
        for (const auto &i : r->inputs)
            report.recordingIds.push_back(i.recordingId);
    };
    for (const auto *r : {&in.calibrationBefore, &in.calibrationAfter, &in.allanBefore, &in.allanAfter})
        used(*r);

    // Table 6: biases (m/s²) and scale factors (fractions) per axis, and their spreads.
    std::optional<cmp::CalibrationInputs> cal;
    if (in.calibrationBefore && in.calibrationAfter) {
        const QJsonObject &b = in.calibrationBefore->coefficients, &a = in.calibrationAfter->coefficients;
        cal = cmp::CalibrationInputs{vector3(b.value(QStringLiteral("bias"))), vector3(a.value(QStringLiteral("bias"))),
                                     vector3(b.value(QStringLiteral("scale_factor"))), vector3(a.value(QStringLiteral("scale_factor"))),
                                     vector3(b.value(QStringLiteral("sigma_bias"))), vector3(a.value(QStringLiteral("sigma_bias")))};
        if (!cal->biasBefore.allFinite() || !cal->biasAfter.allFinite() || !cal->scaleBefore.allFinite() || !cal->scaleAfter.allFinite()) {
            if (error)
                *error = tr("calibration results %1 and %2 do not both hold biases and scale factors")
                             .arg(in.calibrationBefore->id)
                             .arg(in.calibrationAfter->id);
            return std::nullopt;
        }
        const auto c = calibration::compareCalibrations(cal->biasBefore, cal->scaleBefore, cal->biasAfter, cal->scaleAfter);
        QJsonArray axes;
        for (int k = 0; k < 3; ++k)
            axes.append(QJsonObject{{QStringLiteral("axis"), QString(QLatin1Char("xyz"[k]))},
                                    {QStringLiteral("bias_before"), cal->biasBefore[k]},
                                    {QStringLiteral("bias_after"), cal->biasAfter[k]},
                                    {QStringLiteral("bias_change"), c.biasChange[k]},
                                    {QStringLiteral("bias_change_sigma"), std::hypot(cal->sigmaBefore[k], cal->sigmaAfter[k])},
                                    {QStringLiteral("scale_before"), cal->scaleBefore[k]},
                                    {QStringLiteral("scale_after"), cal->scaleAfter[k]},
                                    {QStringLiteral("scale_change"), c.scaleChange[k]}});
        QJsonObject calJson{{QStringLiteral("axes"), axes},
                            {QStringLiteral("bias_spread_before"), c.biasSpreadBefore},
                            {QStringLiteral("bias_spread_after"), c.biasSpreadAfter},
                            {QStringLiteral("scale_spread_before"), c.scaleSpreadBefore},
                            {QStringLiteral("scale_spread_after"), c.scaleSpreadAfter}};
        // The rest of the six-position result, before, after and the change: the sensitivity matrix
        // (with its 1σ), the axes' misalignment and non-orthogonality, the gyroscope biases.
        for (const char *key : {"M", "sigma_M", "misalignment_deg", "non_orthogonality_deg", "gyro_bias"}) {
            const QJsonValue vb = b.value(QLatin1String(key)), va = a.value(QLatin1String(key));
            if (vb.isUndefined() || va.isUndefined())
                continue;
            QJsonObject part{{QStringLiteral("before"), vb}, {QStringLiteral("after"), va}};
            if (QLatin1String(key) != QLatin1String("sigma_M"))
                part.insert(QStringLiteral("change"), difference(va, vb));
            calJson.insert(QLatin1String(key), part);
        }
        source(calJson, "before", *in.calibrationBefore, in.calibrationBeforeFile);
        source(calJson, "after", *in.calibrationAfter, in.calibrationAfterFile);
        report.json.insert(QStringLiteral("calibration"), calJson);
    }

    // The corrected-gravity check: a static recording's mean |a|, raw and with that phase's calibration.
    QJsonObject gravity;
    for (const auto &[allanResult, calResult, key] :
         {std::tuple{&in.allanBefore, &in.calibrationBefore, "before"}, std::tuple{&in.allanAfter, &in.calibrationAfter, "after"}}) {
        if (!*allanResult || !*calResult || (*allanResult)->inputs.empty())
            continue;
        calibration::AccelCalibration ac;
        ac.M = matrix3((*calResult)->coefficients.value(QStringLiteral("M")));
        ac.bias = vector3((*calResult)->coefficients.value(QStringLiteral("bias"))); // as the read-back corrects
        if (!ac.M.allFinite() || !ac.bias.allFinite())
            continue;
        const auto g = gravityOf(db, (*allanResult)->inputs.front().recordingId, ac, gravitySeconds, error);
        if (!g)
            return std::nullopt;
        gravity.insert(QStringLiteral("%1_raw").arg(QLatin1String(key)), g->first);
        gravity.insert(QStringLiteral("%1_corrected").arg(QLatin1String(key)), g->second);
        gravity.insert(QStringLiteral("local"), (*calResult)->coefficients.value(QStringLiteral("g")));
    }
    if (!gravity.isEmpty()) {
        gravity.insert(QStringLiteral("seconds"), gravitySeconds);
        report.json.insert(QStringLiteral("gravity"), gravity);
    }

    // The Allan deviation of each channel both results hold.
    std::vector<cmp::AllanChannelComparison> channels;
    if ((in.allanBefore || in.allanCurvesBefore) && (in.allanAfter || in.allanCurvesAfter)) {
        const auto before = in.allanCurvesBefore ? in.allanCurvesBefore : loadAllanResult(db.path(), in.allanBefore->id, error);
        const auto after = !before ? std::nullopt : in.allanCurvesAfter ? in.allanCurvesAfter : loadAllanResult(db.path(), in.allanAfter->id, error);
        if (!after)
            return std::nullopt;
        QJsonArray axes;
        for (const auto &b : *before)
            for (const auto &a : *after)
                if (a.channel == b.channel) {
                    channels.push_back(cmp::compareAllanCurves(b, a, criteria.regionFactor));
                    const auto &c = channels.back();
                    QJsonArray coefficients;
                    for (const auto &x : c.coefficients)
                        coefficients.append(QJsonObject{{QStringLiteral("name"), x.name},
                                                        {QStringLiteral("before"), x.before},
                                                        {QStringLiteral("after"), x.after},
                                                        {QStringLiteral("sigma_before"), x.sigmaBefore},
                                                        {QStringLiteral("sigma_after"), x.sigmaAfter},
                                                        {QStringLiteral("change"), x.after - x.before},
                                                        {QStringLiteral("resolved"), x.resolved},
                                                        {QStringLiteral("z"), number(x.resolved ? x.z : std::nan(""))}});
                    QJsonObject o{{QStringLiteral("column"), c.column},
                                  {QStringLiteral("coefficients"), coefficients},
                                  {QStringLiteral("same_noise_model"), c.sameModel}};
                    if (b.fit && a.fit) {
                        o.insert(QStringLiteral("tau_min_before"), b.fit->tauMin);
                        o.insert(QStringLiteral("tau_min_after"), a.fit->tauMin);
                    }
                    // The region's edges (τ where the curve crosses c·σ_min), an open one flagged.
                    for (const auto &[side, est] : {std::pair{"before", &c.before}, std::pair{"after", &c.after}})
                        if (*est)
                            o.insert(QStringLiteral("region_%1_edges_s").arg(QLatin1String(side)),
                                     QJsonArray{(*est)->region.tauLo, (*est)->region.tauHi, (*est)->region.openLo, (*est)->region.openHi});
                    if (c.before)
                        o.insert(QStringLiteral("region_before_s"), c.before->region.width),
                            o.insert(QStringLiteral("region_before_sigma_s"), c.before->widthSigma),
                            o.insert(QStringLiteral("sigma_min_before"), c.before->region.level / criteria.regionFactor);
                    if (c.after)
                        o.insert(QStringLiteral("region_after_s"), c.after->region.width),
                            o.insert(QStringLiteral("region_after_sigma_s"), c.after->widthSigma),
                            o.insert(QStringLiteral("sigma_min_after"), c.after->region.level / criteria.regionFactor);
                    if (c.hasRegions()) {
                        o.insert(QStringLiteral("region_change"), c.regionChange);
                        o.insert(QStringLiteral("region_z"), c.regionZ);
                        o.insert(QStringLiteral("significant"), std::fabs(c.regionChange) > criteria.regionChange &&
                                                                    std::fabs(c.regionZ) > criteria.regionSigmas);
                    }
                    axes.append(o);
                }
        // The paper's figure is the mean over the accelerometer axes.
        std::vector<cmp::AllanChannelComparison> acc;
        for (const auto &c : channels)
            if (c.column.startsWith(QLatin1String("acc")))
                acc.push_back(c);
        QJsonObject allanJson{{QStringLiteral("c"), criteria.regionFactor}, {QStringLiteral("axes"), axes}};
        if (in.allanBefore)
            allanJson.insert(QStringLiteral("before_result"), in.allanBefore->id);
        else
            allanJson.insert(QStringLiteral("before_file"), in.allanBeforeFile);
        if (in.allanAfter)
            allanJson.insert(QStringLiteral("after_result"), in.allanAfter->id);
        else
            allanJson.insert(QStringLiteral("after_file"), in.allanAfterFile);
        if (const auto m = cmp::meanRegionChange(acc.empty() ? channels : acc)) {
            allanJson.insert(QStringLiteral("mean_region_before_s"), m->before);
            allanJson.insert(QStringLiteral("mean_region_after_s"), m->after);
            allanJson.insert(QStringLiteral("mean_region_change"), m->change);
            allanJson.insert(QStringLiteral("mean_region_z"), m->z);
        }
        report.json.insert(QStringLiteral("allan"), allanJson);
        if (!acc.empty())
            channels = acc; // the verdict judges the region on the accelerometers, as the paper
    }

    // Signal tests: each run after against the same run before.
    std::vector<cmp::SignalRunChange> signal;
    QJsonArray runs;
    for (const auto &[b, a] : in.signalRuns) {
        cmp::SignalRunChange s;
        s.run = a.parameters.value(QStringLiteral("run")).toObject().value(QStringLiteral("name")).toString();
        s.amplitudeBefore = b.coefficients.value(QStringLiteral("amplitude")).toDouble();
        s.amplitudeAfter = a.coefficients.value(QStringLiteral("amplitude")).toDouble();
        if (b.coefficients.contains(QStringLiteral("thd")))
            s.thdBefore = b.coefficients.value(QStringLiteral("thd")).toDouble();
        if (a.coefficients.contains(QStringLiteral("thd")))
            s.thdAfter = a.coefficients.value(QStringLiteral("thd")).toDouble();
        signal.push_back(s);
        report.resultIds.push_back(b.id);
        report.resultIds.push_back(a.id);
        const auto refError = [](const store::Result &r) {
            return number(r.coefficients.value(QStringLiteral("reference")).toObject().value(QStringLiteral("amplitude_error_percent")).toDouble(std::nan("")) / 100);
        };
        runs.append(QJsonObject{{QStringLiteral("run"), s.run},
                                {QStringLiteral("amplitude_before"), s.amplitudeBefore},
                                {QStringLiteral("amplitude_after"), s.amplitudeAfter},
                                {QStringLiteral("amplitude_change"), s.change()},
                                {QStringLiteral("thd_before"), s.thdBefore ? QJsonValue(*s.thdBefore) : QJsonValue()},
                                {QStringLiteral("thd_after"), s.thdAfter ? QJsonValue(*s.thdAfter) : QJsonValue()},
                                {QStringLiteral("reference_error_before"), refError(b)},
                                {QStringLiteral("reference_error_after"), refError(a)},
                                {QStringLiteral("cv_before"), b.coefficients.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv"))},
                                {QStringLiteral("cv_after"), a.coefficients.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv"))},
                    {QStringLiteral("delay_before_s"), b.coefficients.value(QStringLiteral("reference")).toObject().value(QStringLiteral("delay_s"))},
                    {QStringLiteral("delay_after_s"), a.coefficients.value(QStringLiteral("reference")).toObject().value(QStringLiteral("delay_s"))}});
    }
    if (!runs.isEmpty())
        report.json.insert(QStringLiteral("signal_tests"), runs);

    report.assessment = cmp::assess(criteria, cal, channels, signal);
    QJsonArray list;
    for (const auto &c : report.assessment.criteria)
        list.append(QJsonObject{{QStringLiteral("name"), c.name},
                                {QStringLiteral("value"), number(c.value)},
                                {QStringLiteral("threshold"), c.threshold},
                                {QStringLiteral("outcome"), cmp::outcomeKeyword(c.outcome)},
                                {QStringLiteral("text"), c.text}});
    report.json.insert(QStringLiteral("criteria"), list);
    report.json.insert(QStringLiteral("criteria_used"), criteria.toJson());
    report.json.insert(QStringLiteral("verdict"), report.assessment.verdict);
    report.json.insert(QStringLiteral("outcome"), report.assessment.overall == cmp::Outcome::Fail   ? QStringLiteral("degraded")
                                                  : report.assessment.overall == cmp::Outcome::Pass ? QStringLiteral("no_significant_change")
                                                                                                   : QStringLiteral("inconclusive"));
    return report;
}

std::optional<cmp::Criteria> stepCriteria(const QJsonObject &parameters, QString *error)
{
    auto k = cmp::Criteria::fromJson(parameters.value(QStringLiteral("criteria")).toObject(), error);
    if (k && parameters.contains(QStringLiteral("c")))
        k->regionFactor = parameters.value(QStringLiteral("c")).toDouble(k->regionFactor);
    return k;
}

std::optional<qint64> runComparisonStep(const store::Connection &db, Campaign &campaign, int position, QString *error)
{
    const store::Step *step = campaign.step(position);
    if (!step || step->kind != store::StepKind::Comparison) {
        if (error)
            *error = tr("step %1 is not the comparison").arg(position);
        return std::nullopt;
    }
    const auto criteria = stepCriteria(step->parameters, error);
    if (!criteria)
        return std::nullopt;
    const double window = step->parameters.value(QStringLiteral("gravity_window_s")).toDouble(900);
    const auto report = compareResults(db, campaignInputs(campaign), *criteria, error, window);
    if (!report)
        return std::nullopt;
    store::Result r;
    r.kind = store::ResultKind::Comparison;
    r.unitId = campaign.session().unitId;
    r.sessionId = campaign.session().id;
    r.stepId = step->id;
    QJsonArray compared;
    for (qint64 id : report->resultIds)
        compared.append(id);
    r.parameters = {{QStringLiteral("criteria"), criteria->toJson()},
                    {QStringLiteral("gravity_window_s"), window},
                    {QStringLiteral("results"), compared},
                    {QStringLiteral("method"), QStringLiteral("paper §6; region width 1σ by a bootstrap over the curve's χ² intervals "
                                                              "(neighbouring τ within ×2 drawn together), z = Δ/√(σb² + σa²)")}};
    r.coefficients = report->json;
    std::vector<qint64> seen;
    for (qint64 id : report->recordingIds)
        if (std::find(seen.begin(), seen.end(), id) == seen.end()) {
            seen.push_back(id);
            r.inputs.push_back({id, {}});
        }
    std::optional<Supersedes> replaces;
    if (const auto old = campaign.currentResult(position, store::ResultKind::Comparison))
        replaces = Supersedes{old->id, step->reason.isEmpty() ? tr("compared again") : step->reason};
    const auto id = storeStepResult(db, r, replaces, error);
    if (id)
        campaign.reload(error);
    return id;
}

} // namespace imulab::procedure
