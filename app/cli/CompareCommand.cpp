#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"
#include "analysis/allan/ChannelAnalysis.h"
#include "analysis/calibration/AutoPositions.h"
#include "analysis/calibration/CalibrationJson.h"
#include "analysis/calibration/PositionRecording.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignComparison.h"
#include "store/ResultRepository.h"
#include "text/TextTable.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace imulab::cli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::CompareCommand", s); }

QString details()
{
    return tr("Did the vibration damage the unit? (De Pasquale & Somà 2010, §6.) Compares the results before and after:\n"
              "  calibration  Table 6: per axis bias (m/s²) and scale factor (fraction) before, after and the change,\n"
              "               and their spread across the axes (sample standard deviation, n − 1);\n"
              "  gravity      the mean |a| of the first 15 min of each static recording, raw and corrected with\n"
              "               the same phase's calibration, against the local g;\n"
              "  allan        per channel the region where the Allan deviation stays below c·σ_min (c = √2), its\n"
              "               width before and after with a 1σ from a bootstrap over the curve's own χ² intervals,\n"
              "               the change and its z; the IEEE 952 N, B, K with z = Δ/√(σ_b² + σ_a²); the mean region\n"
              "               over the accelerometer axes (the paper's 420 → 945 s);\n"
              "  signal_tests each run after against the same run before (amplitude, THD, CV, error vs reference);\n"
              "  criteria     [{name, value, threshold, outcome (pass, fail, inconclusive), text}] and the verdict.\n"
              "A change of the region beyond ±50 % (the paper's \"physiological\" band) fails only when it is\n"
              "also beyond 2σ of its own uncertainty; otherwise it is inconclusive.\n\n"
              "--session ID compares a campaign's current results; or give result ids, or files: --before-calibration A\n"
              "--after-calibration B (six-position CSV files calibrated here as `calibrate` does by default, with\n"
              "--g or --latitude [--altitude]) and/or --before-allan A --after-allan B (static CSV files: every\n"
              "acc_* and gyro_* column). What comes from a file is named (before_file) and not stored. --criterion KEY=VALUE changes a\n"
              "criterion (region_factor, bias_spread_ratio, scale_spread_ratio, static_precision [m/s²],\n"
              "region_change, region_sigmas, coefficient_sigmas, signal_amplitude_change, signal_thd).\n\n"
              "Example: imulab-cli compare --session 3 --format text");
}

void addOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOptions({{QStringLiteral("session"), tr("A campaign: its results before and after the vibration."), tr("ID")},
                  {QStringLiteral("before-calibration"), tr("A calibration result id, or a six-position CSV, before."), tr("A")},
                  {QStringLiteral("after-calibration"), tr("A calibration result id, or a six-position CSV, after."), tr("B")},
                  {QStringLiteral("before-allan"), tr("An Allan result id, or a static CSV, before."), tr("A")},
                  {QStringLiteral("after-allan"), tr("An Allan result id, or a static CSV, after."), tr("B")},
                  {QStringLiteral("g"), tr("Six-position CSV files: the local gravity, m/s² (default: from --latitude, else standard)."), tr("G")},
                  {QStringLiteral("latitude"), tr("Six-position CSV files: the latitude, degrees (normal gravity; the Earth rate off the gyros)."),
                   tr("DEG")},
                  {QStringLiteral("altitude"), tr("Six-position CSV files: the height, m (with --latitude)."), tr("M")},
                  {QStringLiteral("criterion"), tr("A criterion, KEY=VALUE (repeatable)."), tr("KEY=VALUE")},
                  {QStringLiteral("format"), tr("json (default) or text."), tr("FORMAT")},
                  outputOption()});
}

/// A file given instead of a result: its path, when the option names an existing file.
QString fileOption(const QCommandLineParser &p, const QString &option)
{
    return p.isSet(option) && QFileInfo(p.value(option)).isFile() ? p.value(option) : QString();
}

/// A six-position CSV calibrated on the fly, as `calibrate` does by default (the label column's
/// positions, or found automatically), as a result that is not stored.
store::Result calibrationFromFile(const QCommandLineParser &p, const QString &path)
{
    namespace cal = calibration;
    QString error;
    auto rec = cal::readPositionRecording(path, {}, &error);
    if (!rec)
        throw Failure{error};
    std::vector<cal::Section> sections = rec->sections;
    if (sections.empty()) {
        if (rec->t.size() < 2 || !(rec->t.back() > rec->t.front()))
            throw Failure{tr("%1 has no position labels and no t column to find them by").arg(path)};
        const double fs = double(rec->t.size() - 1) / (rec->t.back() - rec->t.front());
        sections = cal::detectPositions(rec->acc, fs, std::size_t(std::lround(2.0 * fs))).sections;
    }
    std::vector<cal::PositionStats> stats;
    for (const auto &s : sections)
        stats.push_back(cal::positionStats(s, rec->acc, rec->gyro, rec->temperature));
    cal::SixPositionOptions options;
    if (p.isSet(QStringLiteral("latitude")))
        options.latitude = numberOption(p, QStringLiteral("latitude"), -90, 90) * units::kDegree;
    if (p.isSet(QStringLiteral("g")))
        options.g = numberOption(p, QStringLiteral("g"), 9.7, 9.9);
    else if (options.latitude)
        options.g = units::normalGravity(*options.latitude,
                                         p.isSet(QStringLiteral("altitude")) ? numberOption(p, QStringLiteral("altitude"), -500, 9000) : 0.0);
    const auto six = cal::sixPosition(stats, options, &error);
    if (!six)
        throw Failure{tr("%1: %2").arg(path, error)};
    store::Result r;
    r.kind = store::ResultKind::Calibration;
    r.coefficients = cal::sixPositionResultToJson(*six);
    return r;
}

/// A static CSV's Allan deviation, every acc_* and gyro_* column (OADEV, intervals, the noise fit),
/// on the mean step of its time column.
QVector<allan::AllanCurve> allanFromFile(const QString &path)
{
    QString error;
    auto table = text::readTextTable(path, {}, &error);
    if (!table)
        throw Failure{error};
    const int timeAt = table->findAny({QStringLiteral("t"), QStringLiteral("t_s"), QStringLiteral("time")});
    if (timeAt < 0)
        throw Failure{tr("%1: a static recording needs a time column (t, t_s or time)").arg(path)};
    const auto &t = table->columns[std::size_t(timeAt)].values;
    if (t.size() < 2 || !(t.back() > t.front()))
        throw Failure{tr("%1: too few samples").arg(path)};
    const double tau0 = (t.back() - t.front()) / double(t.size() - 1);
    QVector<allan::AllanCurve> curves;
    for (const auto &c : table->columns) {
        if (!c.numeric || !(c.name.startsWith(QLatin1String("acc_")) || c.name.startsWith(QLatin1String("gyro_"))))
            continue;
        auto r = allan::analyseChannel(path, c.name, c.values, tau0, allan::ChannelSettings{}, &error);
        if (!r)
            throw Failure{error};
        allan::AllanCurve curve;
        curve.channel = c.name;
        curve.label = QStringLiteral("%1 · %2").arg(c.name, QFileInfo(path).fileName());
        curve.quantity = r->quantity;
        curve.rows = r->curve;
        curve.fit = r->fit;
        curve.region = r->region;
        curves << curve;
    }
    if (curves.isEmpty())
        throw Failure{tr("%1: no acc_* or gyro_* column").arg(path)};
    return curves;
}

std::optional<store::Result> resultOption(const QCommandLineParser &p, const QString &option, store::ResultKind kind,
                                          const store::Connection &db)
{
    if (!p.isSet(option) || !fileOption(p, option).isEmpty())
        return std::nullopt;
    const qint64 id = storecli::idOption(p, option);
    QString error;
    auto r = store::ResultRepository(db, store::defaultActor()).byId(id, &error);
    if (!r)
        throw Failure{error.isEmpty() ? tr("--%1: no result %2").arg(option).arg(id) : error};
    if (r->kind != kind)
        throw Failure::usage(tr("--%1: result %2 is not a %3 result").arg(option).arg(id).arg(kind == store::ResultKind::Allan ? "allan" : "calibration"));
    return r;
}

/// A JSON number as text, or "—" when the comparison has none.
QString figure(const QJsonValue &v, double scale, int decimals)
{
    return v.isDouble() ? QString::number(v.toDouble() * scale, 'f', decimals) : QStringLiteral("—");
}

QString text(const QJsonObject &o)
{
    QString out;
    const auto mg = [](double v) { return QString::number(v / units::kMilliG, 'f', 3); };
    if (o.contains(QStringLiteral("calibration"))) {
        const QJsonObject c = o.value(QStringLiteral("calibration")).toObject();
        out += tr("Calibration (Table 6)\n  axis  bias before  bias after  change (mg)   S before  S after  change (%)\n");
        for (const auto &v : c.value(QStringLiteral("axes")).toArray()) {
            const QJsonObject a = v.toObject();
            out += QStringLiteral("  %1  %2  %3  %4   %5  %6  %7\n")
                       .arg(a.value(QStringLiteral("axis")).toString(), 4)
                       .arg(mg(a.value(QStringLiteral("bias_before")).toDouble()), 11)
                       .arg(mg(a.value(QStringLiteral("bias_after")).toDouble()), 10)
                       .arg(mg(a.value(QStringLiteral("bias_change")).toDouble()), 11)
                       .arg(a.value(QStringLiteral("scale_before")).toDouble() * 100, 8, 'f', 3)
                       .arg(a.value(QStringLiteral("scale_after")).toDouble() * 100, 7, 'f', 3)
                       .arg(a.value(QStringLiteral("scale_change")).toDouble() * 100, 10, 'f', 3);
        }
        out += tr("  spread: bias %1 → %2 mg, scale factor %3 → %4 %\n")
                   .arg(mg(c.value(QStringLiteral("bias_spread_before")).toDouble()), mg(c.value(QStringLiteral("bias_spread_after")).toDouble()))
                   .arg(c.value(QStringLiteral("scale_spread_before")).toDouble() * 100, 0, 'f', 3)
                   .arg(c.value(QStringLiteral("scale_spread_after")).toDouble() * 100, 0, 'f', 3);
    }
    if (o.contains(QStringLiteral("gravity"))) {
        const QJsonObject g = o.value(QStringLiteral("gravity")).toObject();
        out += tr("Gravity (mean |a|, first %1 s): before %2 → %3 m/s² corrected, after %4 → %5 m/s² corrected, local %6 m/s²\n")
                   .arg(g.value(QStringLiteral("seconds")).toDouble())
                   .arg(figure(g.value(QStringLiteral("before_raw")), 1, 4), figure(g.value(QStringLiteral("before_corrected")), 1, 4),
                        figure(g.value(QStringLiteral("after_raw")), 1, 4), figure(g.value(QStringLiteral("after_corrected")), 1, 4),
                        figure(g.value(QStringLiteral("local")), 1, 4));
    }
    if (o.contains(QStringLiteral("allan"))) {
        const QJsonObject a = o.value(QStringLiteral("allan")).toObject();
        out += tr("Allan deviation: the region below %1·σ_min\n").arg(a.value(QStringLiteral("c")).toDouble(), 0, 'g', 4);
        for (const auto &v : a.value(QStringLiteral("axes")).toArray()) {
            const QJsonObject x = v.toObject();
            out += tr("  %1  %2 ± %3 s → %4 ± %5 s  (%6 %, z %7)\n")
                       .arg(x.value(QStringLiteral("column")).toString(), -7)
                       .arg(figure(x.value(QStringLiteral("region_before_s")), 1, 0), figure(x.value(QStringLiteral("region_before_sigma_s")), 1, 0),
                            figure(x.value(QStringLiteral("region_after_s")), 1, 0), figure(x.value(QStringLiteral("region_after_sigma_s")), 1, 0),
                            figure(x.value(QStringLiteral("region_change")), 100, 0), figure(x.value(QStringLiteral("region_z")), 1, 1));
        }
        if (a.contains(QStringLiteral("mean_region_before_s")))
            out += tr("  mean of the accelerometer axes: %1 s → %2 s (%3 %)\n")
                       .arg(a.value(QStringLiteral("mean_region_before_s")).toDouble(), 0, 'f', 0)
                       .arg(a.value(QStringLiteral("mean_region_after_s")).toDouble(), 0, 'f', 0)
                       .arg(a.value(QStringLiteral("mean_region_change")).toDouble() * 100, 0, 'f', 0);
    }
    out += tr("Criteria\n");
    for (const auto &v : o.value(QStringLiteral("criteria")).toArray()) {
        const QJsonObject c = v.toObject();
        out += QStringLiteral("  %1  %2\n").arg(c.value(QStringLiteral("outcome")).toString(), -12).arg(c.value(QStringLiteral("text")).toString());
    }
    return out + tr("Verdict: %1\n").arg(o.value(QStringLiteral("verdict")).toString());
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString format = p.isSet(QStringLiteral("format")) ? choiceOption(p, QStringLiteral("format"), {"json", "text"}) : QStringLiteral("json");
    QJsonObject changes;
    for (const QString &kv : p.values(QStringLiteral("criterion"))) {
        const int eq = kv.indexOf(QLatin1Char('='));
        bool ok = false;
        const double v = eq > 0 ? kv.mid(eq + 1).toDouble(&ok) : 0;
        if (!ok)
            throw Failure::usage(tr("--criterion: '%1' is not KEY=NUMBER").arg(kv));
        changes.insert(kv.left(eq), v);
    }
    QString error;
    if (!comparison::Criteria::fromJson(changes, &error))
        throw Failure::usage(tr("--criterion: %1").arg(error));
    auto criteria = comparison::Criteria{};
    double gravitySeconds = 900;
    const bool byResult = p.isSet(QStringLiteral("before-calibration")) || p.isSet(QStringLiteral("after-calibration")) ||
                          p.isSet(QStringLiteral("before-allan")) || p.isSet(QStringLiteral("after-allan"));
    if (p.isSet(QStringLiteral("session")) == byResult)
        throw Failure::usage(tr("say what to compare: --session ID, or --before-calibration A --after-calibration B and/or "
                                "--before-allan A --after-allan B"));
    if (p.isSet(QStringLiteral("before-calibration")) != p.isSet(QStringLiteral("after-calibration")) ||
        p.isSet(QStringLiteral("before-allan")) != p.isSet(QStringLiteral("after-allan")))
        throw Failure::usage(tr("a result before needs its result after, and the other way round"));
    const auto db = storecli::open(p, messages);
    procedure::ComparisonInputs inputs;
    if (byResult) {
        inputs.calibrationBefore = resultOption(p, QStringLiteral("before-calibration"), store::ResultKind::Calibration, *db);
        inputs.calibrationAfter = resultOption(p, QStringLiteral("after-calibration"), store::ResultKind::Calibration, *db);
        inputs.allanBefore = resultOption(p, QStringLiteral("before-allan"), store::ResultKind::Allan, *db);
        inputs.allanAfter = resultOption(p, QStringLiteral("after-allan"), store::ResultKind::Allan, *db);
        // Files instead of results: calibrated or analysed here, not stored.
        if (const QString f = fileOption(p, QStringLiteral("before-calibration")); !f.isEmpty())
            inputs.calibrationBefore = calibrationFromFile(p, f), inputs.calibrationBeforeFile = f;
        if (const QString f = fileOption(p, QStringLiteral("after-calibration")); !f.isEmpty())
            inputs.calibrationAfter = calibrationFromFile(p, f), inputs.calibrationAfterFile = f;
        if (const QString f = fileOption(p, QStringLiteral("before-allan")); !f.isEmpty())
            inputs.allanCurvesBefore = allanFromFile(f), inputs.allanBeforeFile = f;
        if (const QString f = fileOption(p, QStringLiteral("after-allan")); !f.isEmpty())
            inputs.allanCurvesAfter = allanFromFile(f), inputs.allanAfterFile = f;
    } else {
        const qint64 id = storecli::idOption(p, QStringLiteral("session"));
        const auto c = procedure::Campaign::open(*db, id, store::defaultActor(), &error);
        if (!c)
            throw Failure{error};
        inputs = procedure::campaignInputs(*c);
        // The campaign's own criteria (its comparison step's), as the stored verdict used them.
        for (const auto &s : c->steps())
            if (s.kind == store::StepKind::Comparison) {
                const auto own = procedure::stepCriteria(s.parameters, &error);
                if (!own)
                    throw Failure{tr("step %1's criteria: %2").arg(s.position).arg(error)};
                criteria = *own;
                gravitySeconds = s.parameters.value(QStringLiteral("gravity_window_s")).toDouble(gravitySeconds);
            }
    }
    // --criterion over them.
    QJsonObject merged = criteria.toJson();
    for (auto it = changes.begin(); it != changes.end(); ++it)
        merged.insert(it.key(), it.value());
    criteria = *comparison::Criteria::fromJson(merged, &error);
    const auto report = procedure::compareResults(*db, inputs, criteria, &error, gravitySeconds);
    if (!report)
        throw Failure{error};
    QJsonObject o = report->json;
    if (p.isSet(QStringLiteral("session")))
        o.insert(QStringLiteral("session"), storecli::idOption(p, QStringLiteral("session")));
    storecli::writeOutput(p.value(QStringLiteral("output")),
                          format == QLatin1String("text") ? text(o).toUtf8() : QJsonDocument(o).toJson(QJsonDocument::Indented));
    return Ok;
}

} // namespace

/// `imulab-cli compare`: before against after, the criteria and the verdict.
std::unique_ptr<Command> compareCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("compare"), tr("Before against after the vibration: Table 6, the Allan region, the verdict"),
                       tr("(--session ID | --before-calibration A --after-calibration B | --before-allan A --after-allan B) "
                          "[--criterion KEY=VALUE] [--format json|text] [--db FILE] [-o FILE]")},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
