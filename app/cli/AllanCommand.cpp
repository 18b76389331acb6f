#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"

#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/Coefficients.h"
#include "analysis/allan/NoiseFit.h"
#include "analysis/allan/AllanJson.h"
#include "analysis/allan/ChannelAnalysis.h"
#include "analysis/allan/TimeBase.h"
#include "imulab/version.h"
#include "cli/StoredRecording.h"
#include "text/Numbers.h"
#include "text/TextTable.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imulab::cli {

using namespace allan;

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::AllanCommand", s); }

/// Files beyond this are read one column at a time, so a 24-hour 1 kHz log never sits in memory whole.
constexpr qint64 kWholeFileLimit = 512ll << 20;

/// Every result not finite ("-nan", "inf") reads as "nan".
QString number(double v) { return std::isfinite(v) ? text::shortest(v) : QStringLiteral("nan"); }


QString alphaSourceName(AlphaSource s)
{
    switch (s) {
    case AlphaSource::Measured: return QStringLiteral("lag1");
    case AlphaSource::Carried: return QStringLiteral("carried");
    case AlphaSource::Assumed: return QStringLiteral("assumed");
    case AlphaSource::Given: return QStringLiteral("given");
    }
    return {};
}

struct Settings
{
    QString input;
    QStringList columns;  ///< as the user named them (names or 1-based positions); empty = all
    std::optional<double> tau0;
    bool phase = false;
    AllanOptions analysis;
    bool ci = false;
    bool fit = false;
    double c = std::sqrt(2.0);
    bool json = false;
    QString output;
};

/// One analysed column, ready to print: the computation the GUI's curves come from.
using ColumnResult = ChannelResult;

Settings parseSettings(const QCommandLineParser &p)
{
    Settings s;
    if (!wantsStoredRecording(p))
        s.input = p.positionalArguments().first();
    if (p.isSet(QStringLiteral("columns")))
        s.columns = p.value(QStringLiteral("columns")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (p.isSet(QStringLiteral("rate")) && p.isSet(QStringLiteral("tau0")))
        throw Failure::usage(tr("give --rate or --tau0, not both"));
    // 1 ns … 31 years: beyond, τ² and the phase sums under- or overflow into nan.
    constexpr double kLow = 1e-9, kHigh = 1e9;
    auto positive = [&](const QString &opt) {
        bool ok = false;
        const double v = p.value(opt).toDouble(&ok);
        if (!ok || !std::isfinite(v) || v <= 0)
            throw Failure::usage(tr("--%1: '%2' is not a positive number").arg(opt, p.value(opt)));
        if (v < kLow || v > kHigh)
            throw Failure::usage(tr("--%1: '%2' is outside %3 … %4").arg(opt, p.value(opt)).arg(kLow).arg(kHigh));
        return v;
    };
    if (p.isSet(QStringLiteral("rate")))
        s.tau0 = 1.0 / positive(QStringLiteral("rate"));
    if (p.isSet(QStringLiteral("tau0")))
        s.tau0 = positive(QStringLiteral("tau0"));
    const QString data = p.value(QStringLiteral("data"));
    if (data != QLatin1String("rate") && data != QLatin1String("phase"))
        throw Failure::usage(tr("--data must be rate or phase, got '%1'").arg(data));
    s.phase = data == QLatin1String("phase");

    s.analysis.estimators.clear();
    for (const auto &name : p.value(QStringLiteral("estimators")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const auto e = parseEstimator(name);
        if (!e)
            throw Failure::usage(tr("--estimators: unknown estimator '%1' (adev, oadev, mdev, tdev, hdev, ohdev, totdev)").arg(name));
        if (std::find(s.analysis.estimators.begin(), s.analysis.estimators.end(), *e) == s.analysis.estimators.end())
            s.analysis.estimators.push_back(*e);
    }
    if (s.analysis.estimators.empty())
        throw Failure::usage(tr("--estimators: none given"));

    s.fit = p.isSet(QStringLiteral("fit"));
    const QString taus = p.isSet(QStringLiteral("taus")) ? p.value(QStringLiteral("taus"))
                                                         : (s.fit ? QStringLiteral("20") : QStringLiteral("octave"));
    QString error;
    const auto grid = TauGrid::parse(taus, &error);
    if (!grid)
        throw Failure::usage(QStringLiteral("--taus: ") + error);
    s.analysis.grid = *grid;

    s.ci = p.isSet(QStringLiteral("ci")) || p.isSet(QStringLiteral("ci-level"));
    if (p.isSet(QStringLiteral("ci-level"))) {
        bool ok = false;
        double level = p.value(QStringLiteral("ci-level")).toDouble(&ok);
        if (ok && level > 1 && level < 100)
            level /= 100; // "--ci 95" means 95 %
        if (!ok || !(level > 0 && level < 1))
            throw Failure::usage(tr("--ci: '%1' is not a confidence level such as 0.683 or 95").arg(p.value(QStringLiteral("ci-level"))));
        s.analysis.confidenceLevel = level;
    }
    // The fit weights every τ by its EDF, so it needs the noise identification and intervals too.
    s.analysis.confidence = s.ci || s.fit;
    if (s.fit && std::find(s.analysis.estimators.begin(), s.analysis.estimators.end(), Estimator::OADEV) ==
                     s.analysis.estimators.end())
        s.analysis.estimators.push_back(Estimator::OADEV);

    if (p.isSet(QStringLiteral("c"))) {
        bool ok = false;
        s.c = p.value(QStringLiteral("c")).toDouble(&ok);
        if (!ok || !(s.c > 1))
            throw Failure::usage(tr("--c: '%1' must be a number greater than 1").arg(p.value(QStringLiteral("c"))));
    }
    const QString format = p.value(QStringLiteral("format"));
    if (format != QLatin1String("csv") && format != QLatin1String("json"))
        throw Failure::usage(tr("--format must be csv or json, got '%1'").arg(format));
    s.json = format == QLatin1String("json");
    s.output = p.value(QStringLiteral("output"));
    return s;
}

/// τ0 and the gap check by the one rule the GUI follows too (allan::timeBase); a gap is a warning.
double checkedTau0(const QString &source, const std::vector<TimeRun> &runs, double nominalPeriod, const Messages &messages)
{
    QString why;
    const auto base = timeBase(runs, nominalPeriod, &why);
    if (!base)
        throw Failure{QStringLiteral("%1: %2").arg(source, why)};
    if (const QString warning = gapWarning(source, *base); !warning.isEmpty())
        messages.say(tr("warning: %1").arg(warning));
    return base->tau0;
}

text::TextTable read(const QString &path, const QStringList &keep, std::size_t maxRows = 0)
{
    QString error;
    text::TextTableOptions o;
    o.keep = keep;
    o.maxRows = maxRows;
    auto t = text::readTextTable(path, o, &error);
    if (!t)
        throw Failure{error};
    return std::move(*t);
}

/// τ0 from the time column by the one rule (allan::timeBase); the time must increase, and where
/// it does not is named by line. Gaps are reported, not hidden.
double tau0FromTime(const text::TextTable &t, int timeColumn, const Messages &messages)
{
    const auto &c = t.columns[std::size_t(timeColumn)];
    if (!c.numeric)
        throw Failure{tr("%1: the time column '%2' is not numeric").arg(t.path, c.name)};
    const auto &v = c.values;
    if (v.size() < 2)
        throw Failure{tr("%1: too few rows to tell the sample rate").arg(t.path)};
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1]))
            throw Failure{tr("%1:%2: time does not increase (%3 after %4)")
                                 .arg(t.path).arg(t.lineOfRow[i]).arg(number(v[i]), number(v[i - 1]))};
    return checkedTau0(t.path, runsOfTimes(v), 0, messages);
}

ColumnResult analyseColumn(const Settings &s, const QString &name, std::vector<double> values, double tau0)
{
    ChannelSettings settings;
    settings.analysis = s.analysis;
    settings.phase = s.phase;
    settings.fit = s.fit ? ChannelSettings::Fit::Required : ChannelSettings::Fit::No;
    settings.c = s.c;
    QString error;
    auto c = analyseChannel(s.input, name, std::move(values), tau0, settings, &error);
    if (!c)
        throw Failure{error};
    return std::move(*c);
}

QByteArray renderJson(const Settings &s, const std::vector<ColumnResult> &columns, double tau0)
{
    QJsonArray cols;
    for (const auto &c : columns) {
        QJsonArray rows;
        for (const auto &r : c.result.rows) {
            QJsonObject row{{QStringLiteral("estimator"), estimatorName(r.estimator)}, {QStringLiteral("m"), qint64(r.m)},
                            {QStringLiteral("tau"), r.tau}, {QStringLiteral("n"), qint64(r.n)}, {QStringLiteral("dev"), jsonNumber(r.dev)}};
            if (s.ci) {
                row[QStringLiteral("alpha")] = r.alpha;
                row[QStringLiteral("alpha_source")] = alphaSourceName(r.alphaSource);
                row[QStringLiteral("edf")] = jsonNumber(r.edf);
                row[QStringLiteral("lo")] = jsonNumber(r.lo);
                row[QStringLiteral("hi")] = jsonNumber(r.hi);
            }
            rows.append(row);
        }
        QJsonObject o{{QStringLiteral("name"), c.name}, {QStringLiteral("quantity"), quantityName(c.quantity)},
                      {QStringLiteral("unit"), signalUnit(c.quantity)}, {QStringLiteral("rows"), rows}};
        if (c.fit)
            o[QStringLiteral("fit")] = noiseFitToJson(*c.fit, c.quantity);
        if (c.region)
            o[QStringLiteral("bias_instability_region")] = regionToJson(*c.region);
        cols.append(o);
    }
    const QJsonObject root{{QStringLiteral("input"), s.input},
                           {QStringLiteral("tau0"), tau0},
                           {QStringLiteral("data"), s.phase ? QStringLiteral("phase") : QStringLiteral("rate")},
                           {QStringLiteral("confidence_level"), s.analysis.confidenceLevel},
                           {QStringLiteral("software"), QStringLiteral("imulab %1").arg(QLatin1String(kVersion))},
                           {QStringLiteral("columns"), cols}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QByteArray renderCsv(const Settings &s, const std::vector<ColumnResult> &columns)
{
    QString out = QStringLiteral("column,estimator,m,tau,n,dev");
    if (s.ci)
        out += QStringLiteral(",alpha,edf,lo,hi");
    out += QLatin1Char('\n');
    for (const auto &c : columns)
        for (const auto &r : c.result.rows) {
            out += QStringLiteral("%1,%2,%3,%4,%5,%6").arg(c.name, estimatorName(r.estimator)).arg(r.m).arg(number(r.tau)).arg(r.n).arg(number(r.dev));
            if (s.ci)
                out += QStringLiteral(",%1,%2,%3,%4").arg(r.alpha).arg(number(r.edf), number(r.lo), number(r.hi));
            out += QLatin1Char('\n');
        }
    if (s.fit) {
        out += QStringLiteral("\ncolumn,coefficient,value,sigma,unit\n");
        for (const auto &c : columns) {
            const NoiseFit &f = *c.fit;
            auto row = [&](const QString &name, double v, double sd, const QString &unit) {
                out += QStringLiteral("%1,%2,%3,%4,%5\n").arg(c.name, name, number(v), number(sd), unit);
            };
            const std::pair<char, const Coefficient *> terms[] = {{'Q', &f.Q}, {'N', &f.N}, {'B', &f.B}, {'K', &f.K}, {'R', &f.R}};
            for (const auto &[t, k] : terms)
                row(QString(QLatin1Char(t)), k->value, k->sigma, coefficientUnit(t, c.quantity));
            row(QStringLiteral("tau_B"), f.tauMin, std::nan(""), QStringLiteral("s"));
            for (const auto &d : datasheetValues(f, c.quantity))
                row(d.key, d.value, d.sigma, d.unit);
            if (c.region) {
                row(QStringLiteral("bias_instability_region_tau_lo"), c.region->tauLo, std::nan(""), QStringLiteral("s"));
                row(QStringLiteral("bias_instability_region_tau_hi"), c.region->tauHi, std::nan(""), QStringLiteral("s"));
                row(QStringLiteral("bias_instability_region_width"), c.region->width, std::nan(""), QStringLiteral("s"));
            }
        }
    }
    return out.toUtf8();
}

int writeOutput(const Settings &s, const std::vector<ColumnResult> &results, double tau0)
{
    storecli::writeOutput(s.output, s.json ? renderJson(s, results, tau0) : renderCsv(s, results));
    return Ok;
}

QStringList normalizeArguments(const QStringList &args)
{
    QStringList out;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--ci") && i + 1 < args.size()) {
            bool ok = false;
            args[i + 1].toDouble(&ok);
            if (ok && !QFileInfo::exists(args[i + 1])) {
                out << QStringLiteral("--ci-level=") + args[++i];
                continue;
            }
        }
        if (args[i].startsWith(QLatin1String("--ci="))) {
            out << QStringLiteral("--ci-level=") + args[i].mid(5);
            continue;
        }
        out << args[i];
    }
    return out;
}

QString details()
{
    return tr("INPUT is a text table: comma, semicolon, tab or whitespace separated, '#' comments, an optional "
              "header row. Without a header, columns are numbered from 1. A column named t or time gives the "
              "sample rate when --rate and --tau0 are absent; the other numeric columns are analysed unless "
              "--columns picks some (a text column, with no number in it, is named on stderr and left out). A cell "
              "that is not a number in a column of numbers is an error naming its row and column, wherever it is.\n\n"
              "--data rate (default): the columns are sensor outputs (m/s², rad/s, fractional frequency); they "
              "are integrated to phase once, after removing the mean, in extended precision.\n"
              "--data phase: the columns are already phase (time error, angle, velocity).\n\n"
              "Estimators: adev oadev mdev tdev hdev ohdev totdev (default oadev). τ grids: octave (default), "
              "decade (1, 2, 4 × 10^k), all, N points per decade, or explicit τ in seconds. The largest τ "
              "follows Stable32's stop ratios: N/5 for adev and hdev, N/4 for oadev, mdev, tdev and ohdev, "
              "N/2 for totdev.\n\n"
              "--ci adds, for every τ, the noise type α (lag-1 autocorrelation; where fewer than 30 decimated "
              "points remain, the α of the nearest shorter τ), the equivalent degrees of freedom (Greenhall's "
              "algorithm; SP 1065 for totdev) and the exact χ² interval, two-sided, at LEVEL (default 0.683).\n\n"
              "--fit fits the IEEE 952 model σ²(τ) = 3Q²/τ² + N²/τ + (2 ln2/π)B² + K²τ/3 + R²τ²/2 to the oadev "
              "curve (20 points per decade unless --taus says otherwise) by weighted non-negative least squares, "
              "and reports each coefficient with its 1σ uncertainty in SI units of the input, the datasheet "
              "units (accelerometers: VRW m/s/√h, bias instability m/s² and µg, random walk m/s²/√s; gyros: "
              "ARW °/√h, bias instability °/h, RRW °/h/√h), and the classic readings. Bias instability (B) is "
              "the flat floor; random walk (K) is the +½ slope: they are different terms. Columns named acc* "
              "are taken as m/s², gyr*/gyro* as rad/s.\n\n"
              "The paper's bias-instability region (§6) is the τ interval where the curve stays below "
              "c·σ_min (--c, default √2); its ends are interpolated on the log-log curve.\n\n"
              "Output: CSV with header column,estimator,m,tau,n,dev (plus alpha,edf,lo,hi with --ci) and, with "
              "--fit, a second table column,coefficient,value,sigma,unit; or --format json.\n\n"
              "--db FILE --recording ID analyses a recording of the lab database instead of an INPUT file "
              "(channels acc_x … gyro_z, temp; τ0 from its sample rate).\n\n"
              "Example: imulab-cli allan static_12h.csv --columns acc_x,acc_y,acc_z --fit --format json");
}

void addOptions(QCommandLineParser &p)
{
    p.addOptions({
        {QStringLiteral("columns"), tr("Columns to analyse, by name or 1-based position."), tr("LIST")},
        {QStringLiteral("rate"), tr("Sample rate in Hz."), tr("HZ")},
        {QStringLiteral("tau0"), tr("Sample period in s."), tr("S")},
        {QStringLiteral("data"), tr("rate (default) or phase."), tr("TYPE"), QStringLiteral("rate")},
        {QStringLiteral("estimators"), tr("Comma-separated estimators (default oadev)."), tr("LIST"), QStringLiteral("oadev")},
        {QStringLiteral("taus"), tr("τ grid: octave, decade, all, points per decade, or τ list."), tr("GRID")},
        {QStringLiteral("ci"), tr("Noise type, EDF and confidence interval for every τ; optional LEVEL.")},
        {QStringLiteral("ci-level"), tr("Confidence level, as --ci LEVEL."), tr("LEVEL")},
        {QStringLiteral("fit"), tr("Fit the IEEE 952 five-term noise model.")},
        {QStringLiteral("c"), tr("Bias-instability region factor (default √2)."), tr("FACTOR")},
        {QStringLiteral("format"), tr("csv (default) or json."), tr("FORMAT"), QStringLiteral("csv")},
        outputOption(),
    });
    addStoredRecordingOptions(p);
}

int run(const QCommandLineParser &p, Messages &messages)
{
    Settings s = parseSettings(p);
    if (wantsStoredRecording(p)) {
        // Only the channels asked for are read (by default the motion channels the recording
        // has), each straight into the array the analysis keeps.
        std::vector<int> channels;
        ChannelMask mask = s.columns.isEmpty() ? kMotionChannels : 0;
        for (const auto &name : s.columns) {
            const int c = valueChannelIndex(name.trimmed().toLatin1().constData());
            if (c < 0)
                throw Failure::usage(tr("--columns: no channel '%1' (acc_x … gyro_z, temp)").arg(name));
            channels.push_back(c);
            mask |= valueChannelBit(c);
        }
        auto stored = loadStoredRecording(p, mask);
        s.input = stored.description;
        std::vector<TimeRun> runs;
        for (const auto &span : stored.spans)
            runs.push_back({span.t0, span.t1, span.n});
        const double tau0 = checkedTau0(s.input, runs, s.tau0 ? *s.tau0 : 1.0 / stored.sampleRate, messages);
        if (s.columns.isEmpty())
            for (int c = 0; c < 6; ++c)
                if (!stored.samples.values(c).empty())
                    channels.push_back(c);
        std::vector<ColumnResult> results;
        for (int c : channels) {
            auto &values = stored.samples.values(c);
            if (values.empty()) // a channel the recording does not have (or named twice)
                throw Failure{tr("%1: no samples of channel '%2'").arg(s.input, QLatin1String(valueChannelName(c)))};
            results.push_back(analyseColumn(s, QLatin1String(valueChannelName(c)), std::move(values), tau0));
        }
        return writeOutput(s, results, tau0);
    }
    // Look at the header first; huge files are then read one column at a time.
    const text::TextTable head = read(s.input, {}, 2);
    const int timeAt = head.findAny({QStringLiteral("t"), QStringLiteral("time")});
    QStringList names;
    if (s.columns.isEmpty()) {
        QStringList text;
        for (std::size_t i = 0; i < head.columns.size(); ++i)
            if (int(i) != timeAt)
                (head.columns[i].numeric ? names : text) << head.columns[i].name;
        if (names.isEmpty())
            throw Failure{text.isEmpty() ? tr("%1: no numeric data column").arg(s.input)
                                            : tr("%1: no numeric data column (text: %2)").arg(s.input, text.join(QStringLiteral(", ")))};
        // A label column is left out, but not silently.
        for (const auto &t : text)
            messages.say(tr("note: %1: column '%2' holds text, not analysed").arg(s.input, t));
    } else {
        for (const auto &c : s.columns) {
            const int at = head.find(c.trimmed());
            if (at < 0) // the option names what the file does not have: a command-line error
                throw Failure::usage(tr("--columns: %1 has no column '%2' (columns: %3)").arg(s.input, c.trimmed(), [&] {
                    QStringList all;
                    for (const auto &col : head.columns)
                        all << col.name;
                    return all.join(QStringLiteral(", "));
                }()));
            if (!head.columns[std::size_t(at)].numeric)
                throw Failure{tr("%1: column '%2' is not numeric").arg(s.input, c.trimmed())};
            names << head.columns[std::size_t(at)].name;
        }
    }
    const bool byColumn = QFileInfo(s.input).size() > kWholeFileLimit;
    QStringList keep = names;
    if (timeAt >= 0 && !s.tau0)
        keep.prepend(head.columns[std::size_t(timeAt)].name);
    std::optional<text::TextTable> whole;
    if (!byColumn)
        whole = read(s.input, keep);

    double tau0 = 0;
    if (s.tau0) {
        tau0 = *s.tau0;
    } else if (timeAt >= 0) {
        const QString timeName = head.columns[std::size_t(timeAt)].name;
        const text::TextTable t = byColumn ? read(s.input, {timeName}) : *whole;
        tau0 = tau0FromTime(t, t.find(timeName), messages);
    } else {
        throw Failure::usage(tr("%1 has no t or time column: give --rate or --tau0").arg(s.input));
    }

    std::vector<ColumnResult> results;
    for (const auto &name : names) {
        if (byColumn) {
            text::TextTable one = read(s.input, {name});
            results.push_back(analyseColumn(s, name, std::move(one.columns[0].values), tau0));
        } else {
            auto &col = whole->columns[std::size_t(whole->find(name))];
            results.push_back(analyseColumn(s, name, std::move(col.values), tau0));
        }
    }

    return writeOutput(s, results, tau0);
}

} // namespace

/// `imulab-cli allan`: Allan-family deviations, confidence intervals and IEEE 952 coefficients of
/// the columns of a text table or of a stored recording.
std::unique_ptr<Command> allanCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("allan"), tr("Allan-family deviations with confidence intervals and IEEE 952 noise coefficients"),
                       tr("(INPUT | --db FILE --recording ID) [--columns a,b|1,2] [--rate HZ | --tau0 S] [--data rate|phase] "
                          "[--estimators oadev,mdev,...] [--taus octave|decade|all|N|t1,t2,...] [--ci [LEVEL]] [--fit] "
                          "[--c FACTOR] [--format csv|json] [-o FILE]"),
                       {{QStringLiteral("INPUT"), tr("Text table to analyse."), tr("missing INPUT file (or --db FILE --recording ID)"),
                         QStringLiteral("recording")}}},
        Command::Parts{details, addOptions, run, normalizeArguments});
}

} // namespace imulab::cli
