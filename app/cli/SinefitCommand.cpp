#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/StoreCli.h"
#include "cli/StoredRecording.h"

#include "analysis/signal/Reference.h"
#include "analysis/signal/SineFit.h"
#include "analysis/signal/Windows.h"
#include "io/ReferenceFile.h"
#include "model/SampleBlock.h"
#include "text/Numbers.h"
#include "text/TextTable.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace imulab::cli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SinefitCommand", s); }

namespace sig = imulab::signaltest;

QString details()
{
    return tr("IEEE Std 1057 sine fits of one column (paper §5.3 signal tests): the 3-parameter fit at a known\n"
              "frequency (--model 3), the 4-parameter fit started from --freq or, without it, from the\n"
              "interpolated DFT (--model 4), or the 3-parameter fit with a known linear sweep law (--model\n"
              "chirp --f0 F0 --rate K --start T: f(t) = F0 + K·(t − T)); with --f1 only the sweep itself is fitted, and\n"
              "--start auto finds where it began when no trigger says so (JSON start, start_estimated).\n"
              "Convention: y ≈ R·cos(2πf·t + θ) + C, t from the first sample; R, C and residuals in the\n"
              "column's unit, f in Hz, θ in rad.\n"
              "  --window S [--overlap 0..0.9]  fits windows of a whole number of cycles (nearest S s) and\n"
              "      their stability: mean, cv, p2p, drift_per_min (% of the mean per minute).\n"
              "  --harmonics H                  THD from a least-squares fit of H harmonics (default 5).\n"
              "  --full-scale X                 ENOB for a full-scale range X in the column's unit.\n"
              "  Always: thd_n (residual rms / (R/sqrt 2)), nrmse (residual rms / the record's range) and\n"
              "      peak_residual (the largest |y - fit|: clipping or a shock shows there first).\n"
              "  --reference COLUMN|FILE[:COLUMN] [--reference-sensitivity MV_PER_G]\n"
              "      the reference accelerometer beside the IMU, a column of the input or a CSV with its own\n"
              "      time column t (any rate, its own start): reference {amplitude, amplitude_error (IMU/ref - 1),\n"
              "      phase_diff (rad, IMU - ref), delay_s (IMU after ref)}; with a chirp also transfer\n"
              "      [{f, gain, phase, coherence}]: H1 = Gxy/Gxx on 2.56 s segments over the sweep.\n"
              "      A DAQ's FILE.wav[:CHANNEL] (PCM or float) needs --reference-full-scale V and\n"
              "      --reference-sensitivity MV_PER_G; it starts at --reference-start T (default: with the input).\n"
              "A text table needs a time column (t, t_s, time or --time NAME) in s; a stored recording\n"
              "(--db FILE --recording ID) names its channel (acc_x … gyro_z).\n\n"
              "Example: imulab-cli sinefit run.csv --column acc_y --freq 6 --model 4 --window 2 --format json");
}

void addOptions(QCommandLineParser &p)
{
    p.addOptions({
        {QStringLiteral("column"), tr("The column to fit, by name or 1-based position (a recording: acc_x … gyro_z)."), tr("C")},
        {QStringLiteral("time"), tr("The time column of a text table, in s (default: t, t_s or time)."), tr("C")},
        {QStringLiteral("freq"), tr("The frequency in Hz (model 3), or the 4-parameter fit's start."), tr("F")},
        {QStringLiteral("model"), tr("3 (default with --freq), 4 (default without), or chirp."), tr("MODEL")},
        {QStringLiteral("f0"), tr("chirp: the sweep's frequency at --start, Hz."), tr("F0")},
        {QStringLiteral("rate"), tr("chirp: the sweep rate, Hz/s (negative sweeps down)."), tr("K")},
        {QStringLiteral("start"), tr("chirp: the time of F0 on the record's clock, s (default: its first sample), or auto: "
                                     "searched for in the record (needs --f1)."),
         tr("T")},
        {QStringLiteral("f1"), tr("chirp: the sweep's last frequency, Hz; only the sweep, from --start for (F1 − F0)/K, is fitted."),
         tr("F1")},
        {QStringLiteral("window"), tr("Window length in s, rounded to whole cycles."), tr("S")},
        {QStringLiteral("overlap"), tr("Window overlap, 0 to 0.9 (default 0)."), tr("O")},
        {QStringLiteral("harmonics"), tr("Harmonics for THD, 2 to 50 (default 5)."), tr("H")},
        {QStringLiteral("full-scale"), tr("Full-scale range for ENOB, in the column's unit."), tr("X")},
        {QStringLiteral("reference"), tr("The reference accelerometer: a COLUMN of the input, or FILE[:COLUMN] on its own clock."),
         tr("REF")},
        {QStringLiteral("reference-full-scale"), tr("A WAV reference: the volts of a full-scale sample (needed: WAV does not say)."),
         tr("V")},
        {QStringLiteral("reference-start"), tr("A WAV reference: the time of its first sample on the input's clock, s (default: the "
                                               "input's first sample)."),
         tr("T")},
        {QStringLiteral("reference-sensitivity"), tr("The reference's values are mV at this many mV/g (default: the column's unit)."),
         tr("MV_PER_G")},
        {QStringLiteral("format"), tr("json (default) or csv (the windows)."), tr("FORMAT"), QStringLiteral("json")},
        outputOption(),
    });
    addStoredRecordingOptions(p);
}

struct Series
{
    QString source;
    std::vector<double> t, y;
    double firstT = 0; ///< the input's first sample, before any trimming to a sweep's span
};

/// Keeps the samples with t in [span.first, span.second].
void keepSpan(Series &s, std::pair<double, double> span)
{
    const auto lo = std::size_t(std::lower_bound(s.t.begin(), s.t.end(), span.first) - s.t.begin());
    const auto hi = std::size_t(std::upper_bound(s.t.begin(), s.t.end(), span.second) - s.t.begin());
    s.t = std::vector<double>(s.t.begin() + std::ptrdiff_t(lo), s.t.begin() + std::ptrdiff_t(hi));
    s.y = std::vector<double>(s.y.begin() + std::ptrdiff_t(lo), s.y.begin() + std::ptrdiff_t(hi));
}

Series readSeries(const QCommandLineParser &p)
{
    const QString column = p.value(QStringLiteral("column"));
    if (column.isEmpty())
        throw Failure::usage(tr("--column C: the column to fit"));
    Series s;
    if (wantsStoredRecording(p)) {
        const int c = valueChannelIndex(column.trimmed().toLatin1().constData());
        if (c < 0)
            throw Failure::usage(tr("--column: no channel '%1' (acc_x … gyro_z, temp)").arg(column));
        auto stored = loadStoredRecording(p, valueChannelBit(c) | kTimeChannel);
        s.source = stored.description;
        s.t = std::move(stored.samples.t);
        s.y = std::move(stored.samples.values(c));
        if (s.t.size() < 3)
            throw Failure{tr("%1 holds %2 samples of %3: too few to fit").arg(s.source).arg(s.t.size()).arg(column)};
        for (std::size_t i = 1; i < s.t.size(); ++i)
            if (!(s.t[i] > s.t[i - 1]))
                throw Failure{tr("%1: time does not increase at sample %2").arg(s.source).arg(i + 1)};
        return s;
    }
    const QString path = p.positionalArguments().value(0);
    text::TextTableOptions o;
    QString error;
    auto table = text::readTextTable(path, o, &error);
    if (!table)
        throw Failure{error};
    const int timeAt = p.isSet(QStringLiteral("time")) ? table->find(p.value(QStringLiteral("time")))
                                                       : table->findAny({QStringLiteral("t"), QStringLiteral("t_s"), QStringLiteral("time")});
    if (timeAt < 0)
        throw Failure{tr("%1: no time column (t, t_s or time; or name it with --time)").arg(path)};
    const int valueAt = table->find(column);
    if (valueAt < 0)
        throw Failure{tr("%1: no column '%2'").arg(path, column)};
    if (!table->columns[std::size_t(timeAt)].numeric || !table->columns[std::size_t(valueAt)].numeric)
        throw Failure{tr("%1: the time and value columns must hold numbers").arg(path)};
    s.source = path;
    s.t = std::move(table->columns[std::size_t(timeAt)].values);
    s.y = std::move(table->columns[std::size_t(valueAt)].values);
    if (s.t.size() < 3)
        throw Failure{tr("%1 holds %2 rows: too few to fit").arg(path).arg(s.t.size())};
    for (std::size_t i = 1; i < s.t.size(); ++i)
        if (!(s.t[i] > s.t[i - 1]))
            throw Failure{tr("%1:%2: time does not increase").arg(path).arg(table->lineOfRow[i])};
    return s;
}

/// The reference accelerometer's record, in the IMU column's unit (m/s²): a column of the input
/// (its time base), or a file of its own (io::readReferenceFile: a table, or a DAQ's WAV on the
/// IMU's clock from --reference-start, by default the IMU record's first sample); mV at
/// --reference-sensitivity mV/g when given.
Series readReference(const QCommandLineParser &p, const Series &imu)
{
    const QString spec = p.value(QStringLiteral("reference"));
    io::ReferenceFileOptions o;
    if (p.isSet(QStringLiteral("reference-sensitivity")))
        o.mvPerG = numberOption(p, QStringLiteral("reference-sensitivity"), 1e-9, 1e9);
    if (p.isSet(QStringLiteral("reference-full-scale")))
        o.fullScaleV = numberOption(p, QStringLiteral("reference-full-scale"), 1e-9, 1e6);
    o.wavStartS = p.isSet(QStringLiteral("reference-start")) ? numberOption(p, QStringLiteral("reference-start"), -1e12, 1e12) : imu.firstT;
    QString path;
    const bool sameFile = !wantsStoredRecording(p) && !QFileInfo(spec).isFile() && !spec.contains(QLatin1Char(':'));
    if (sameFile) {
        path = p.positionalArguments().value(0); // a column of the input
        o.column = spec;
    } else {
        const int colon = spec.lastIndexOf(QLatin1Char(':'));
        const bool named = colon > 0 && !QFileInfo(spec).isFile();
        path = named ? spec.left(colon) : spec;
        if (!QFileInfo(path).isFile())
            throw Failure::usage(tr("--reference: '%1' is neither a column of %2 nor a file").arg(path, imu.source));
        o.column = named ? spec.mid(colon + 1) : QString();
        if (path.endsWith(QLatin1String(".wav"), Qt::CaseInsensitive) && (!o.mvPerG || !o.fullScaleV))
            throw Failure::usage(tr("--reference %1: a WAV file holds fractions of full scale; give --reference-full-scale V "
                                    "(volts at full scale) and --reference-sensitivity MV_PER_G")
                                     .arg(path));
    }
    Series r;
    QString error;
    auto series = io::readReferenceFile(path, o, &r.source, &error);
    if (!series)
        throw Failure{error};
    if (sameFile)
        r.source = tr("column %1").arg(spec);
    r.t = std::move(series->t);
    r.y = std::move(series->y);
    return r;
}

QJsonValue finite(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonObject windowJson(const sig::WindowFit &w)
{
    return {{QStringLiteral("t"), w.tStart},
            {QStringLiteral("frequency"), w.fit.frequencyHz},
            {QStringLiteral("amplitude"), w.fit.amplitude},
            {QStringLiteral("phase"), w.fit.phaseRad},
            {QStringLiteral("offset"), w.fit.offset},
            {QStringLiteral("residual_rms"), w.fit.residualRms}};
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString modelText = p.isSet(QStringLiteral("model")) ? p.value(QStringLiteral("model"))
                              : p.isSet(QStringLiteral("freq")) ? QStringLiteral("3")
                                                                : QStringLiteral("4");
    const sig::Model model = modelText == QLatin1String("3")       ? sig::Model::ThreeParameter
                             : modelText == QLatin1String("4")     ? sig::Model::FourParameter
                             : modelText == QLatin1String("chirp") ? sig::Model::Chirp
                                                                   : throw Failure::usage(tr("--model: 3, 4 or chirp, not '%1'").arg(modelText));
    const QString format = choiceOption(p, QStringLiteral("format"), {"json", "csv"});
    std::optional<double> freq;
    if (p.isSet(QStringLiteral("freq")))
        freq = numberOption(p, QStringLiteral("freq"), 1e-9, 1e9);
    if (model == sig::Model::ThreeParameter && !freq)
        throw Failure::usage(tr("--model 3 fits at a known frequency: --freq F"));
    Series s = readSeries(p);
    s.firstT = s.t.empty() ? 0.0 : s.t.front();
    sig::ChirpLaw law;
    std::optional<std::pair<double, double>> sweepSpan; // with --f1: the sweep's span on the record's clock
    bool startEstimated = false;
    if (model == sig::Model::Chirp) {
        if (!p.isSet(QStringLiteral("f0")) || !p.isSet(QStringLiteral("rate")))
            throw Failure::usage(tr("--model chirp needs the sweep law: --f0 F0 --rate K [--start T]"));
        law.f0Hz = numberOption(p, QStringLiteral("f0"), 1e-9, 1e9);
        law.rateHzPerS = numberOption(p, QStringLiteral("rate"), -1e9, 1e9);
        const bool automatic = p.value(QStringLiteral("start")) == QLatin1String("auto");
        if (automatic && !p.isSet(QStringLiteral("f1")))
            throw Failure::usage(tr("--start auto searches the record for the sweep: give its last frequency, --f1 F1"));
        law.startS = automatic ? 0 : p.isSet(QStringLiteral("start")) ? numberOption(p, QStringLiteral("start"), -1e12, 1e12) : s.t.front();
        if (p.isSet(QStringLiteral("f1"))) {
            const double f1 = numberOption(p, QStringLiteral("f1"), 1e-9, 1e9), duration = (f1 - law.f0Hz) / law.rateHzPerS;
            if (!(duration > 0))
                throw Failure::usage(tr("--f1 %1 Hz is not reached from --f0 %2 Hz at --rate %3 Hz/s").arg(f1).arg(law.f0Hz).arg(law.rateHzPerS));
            QString why;
            if (automatic) {
                const auto start = sig::estimateChirpStart(s.t, s.y, law.f0Hz, law.rateHzPerS, duration, &why);
                if (!start)
                    throw Failure{tr("%1: the sweep's start: %2").arg(s.source, why)};
                law.startS = *start;
            }
            sweepSpan = {law.startS, law.startS + duration};
            keepSpan(s, *sweepSpan);
            if (s.t.size() < 16)
                throw Failure{tr("%1: only %2 samples between %3 and %4 s, where the sweep is").arg(s.source).arg(s.t.size())
                                  .arg(sweepSpan->first).arg(sweepSpan->second)};
        }
        startEstimated = automatic;
    }
    QString error;
    std::optional<sig::SineFit> fit;
    switch (model) {
    case sig::Model::ThreeParameter: fit = sig::fit3(s.t, s.y, *freq, &error); break;
    case sig::Model::FourParameter: fit = sig::fit4(s.t, s.y, freq, &error); break;
    case sig::Model::Chirp: fit = sig::fitChirp(s.t, s.y, law, &error); break;
    }
    if (!fit)
        throw Failure{tr("%1: %2").arg(s.source, error)};
    QJsonObject o{{QStringLiteral("source"), s.source},
                  {QStringLiteral("model"), modelText},
                  {QStringLiteral("samples"), qint64(s.t.size())},
                  {QStringLiteral("frequency"), fit->frequencyHz},
                  {QStringLiteral("amplitude"), fit->amplitude},
                  {QStringLiteral("phase"), fit->phaseRad},
                  {QStringLiteral("offset"), fit->offset},
                  {QStringLiteral("residual_rms"), fit->residualRms},
                  {QStringLiteral("sinad_db"), finite(sig::sinadDb(fit->amplitude, fit->residualRms))},
                  {QStringLiteral("iterations"), fit->iterations}};
    if (model == sig::Model::Chirp) {
        o.insert(QStringLiteral("start"), law.startS);
        o.insert(QStringLiteral("start_estimated"), startEstimated);
    }
    const auto left = sig::residualFigures(s.t, s.y, *fit, model == sig::Model::Chirp ? &law : nullptr);
    o.insert(QStringLiteral("thd_n"), left.thdPlusNoise);
    o.insert(QStringLiteral("nrmse"), left.nrmse);
    o.insert(QStringLiteral("peak_residual"), left.peak);
    if (freq && model == sig::Model::FourParameter)
        o.insert(QStringLiteral("frequency_error_ppm"), (fit->frequencyHz / *freq - 1) * 1e6);
    const auto bits = p.isSet(QStringLiteral("full-scale"))
                          ? sig::enob(numberOption(p, QStringLiteral("full-scale"), 1e-300, 1e300), fit->residualRms)
                          : std::nullopt;
    o.insert(QStringLiteral("enob"), bits ? QJsonValue(*bits) : QJsonValue(QJsonValue::Null));
    if (model != sig::Model::Chirp) {
        const int h = p.isSet(QStringLiteral("harmonics")) ? int(numberOption(p, QStringLiteral("harmonics"), 2, 50)) : 5;
        const auto harmonics = sig::harmonics(s.t, s.y, fit->frequencyHz, h, &error);
        if (!harmonics)
            messages.say(tr("warning: no THD: %1").arg(error));
        o.insert(QStringLiteral("thd"), harmonics ? QJsonValue(harmonics->thd) : QJsonValue(QJsonValue::Null));
        if (harmonics)
            o.insert(QStringLiteral("harmonics"), QJsonArray::fromVariantList([&] {
                         QVariantList l;
                         for (double r : harmonics->amplitudes)
                             l << r;
                         return l;
                     }()));
    } else {
        o.insert(QStringLiteral("thd"), QJsonValue(QJsonValue::Null));
    }
    std::vector<sig::WindowFit> windows;
    if (p.isSet(QStringLiteral("window"))) {
        const double overlap = p.isSet(QStringLiteral("overlap")) ? numberOption(p, QStringLiteral("overlap"), 0, 0.9) : 0.0;
        auto w = sig::windowFits(s.t, s.y, model, fit->frequencyHz, law, numberOption(p, QStringLiteral("window"), 1e-9, 1e9), overlap,
                                 &error);
        if (!w)
            throw Failure{tr("%1: %2").arg(s.source, error)};
        windows = std::move(*w);
        QJsonArray list;
        for (const auto &x : windows)
            list.append(windowJson(x));
        o.insert(QStringLiteral("windows"), list);
        const auto st = sig::stability(windows);
        o.insert(QStringLiteral("stability"), QJsonObject{{QStringLiteral("mean"), st.mean},
                                                          {QStringLiteral("cv"), st.cv},
                                                          {QStringLiteral("p2p"), st.peakToPeak},
                                                          {QStringLiteral("drift_per_min"), st.driftPercentPerMin},
                                                          {QStringLiteral("phase_drift_rad_per_min"), st.phaseDriftRadPerMin},
                                                          {QStringLiteral("offset_std"), st.offsetStd}});
    }
    if (p.isSet(QStringLiteral("reference"))) {
        Series ref = readReference(p, s);
        if (sweepSpan)
            keepSpan(ref, *sweepSpan);
        const auto c = sig::compareWithReference(*fit, s.t.front(), model, law, ref.t, ref.y, &error);
        if (!c)
            throw Failure{tr("%1: %2").arg(s.source, error)};
        QJsonObject r{{QStringLiteral("source"), ref.source},
                      {QStringLiteral("amplitude"), c->reference.amplitude},
                      {QStringLiteral("amplitude_error"), c->amplitudeError},
                      {QStringLiteral("phase_diff"), c->phaseDiffRad},
                      {QStringLiteral("delay_s"), c->delayS}};
        if (model == sig::Model::Chirp) {
            const double ends[] = {law.frequencyAt(s.t.front()), law.frequencyAt(s.t.back())};
            const auto h = sig::transferFunction(s.t, s.y, ref.t, ref.y, 2.56, std::min(ends[0], ends[1]), std::max(ends[0], ends[1]),
                                                 &error);
            if (!h)
                throw Failure{tr("%1: the transfer function: %2").arg(s.source, error)};
            QJsonArray list;
            for (const auto &x : *h)
                list.append(QJsonObject{{QStringLiteral("f"), x.frequencyHz},
                                        {QStringLiteral("gain"), x.gain},
                                        {QStringLiteral("phase"), x.phaseRad},
                                        {QStringLiteral("coherence"), x.coherence}});
            r.insert(QStringLiteral("transfer"), list);
        }
        o.insert(QStringLiteral("reference"), r);
    }
    if (format == QLatin1String("csv")) {
        if (windows.empty())
            throw Failure::usage(tr("--format csv writes the windows: give --window S"));
        QByteArray csv = "t,frequency,amplitude,phase,offset,residual_rms\n";
        for (const auto &w : windows)
            csv += QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                       .arg(text::shortest(w.tStart), text::shortest(w.fit.frequencyHz), text::shortest(w.fit.amplitude),
                            text::shortest(w.fit.phaseRad), text::shortest(w.fit.offset), text::shortest(w.fit.residualRms))
                       .toUtf8();
        storecli::writeOutput(p.value(QStringLiteral("output")), csv);
        return Ok;
    }
    storecli::writeOutput(p.value(QStringLiteral("output")), QJsonDocument(o).toJson(QJsonDocument::Indented));
    return Ok;
}

} // namespace

/// `imulab-cli sinefit`: IEEE 1057 sine fits of a column, for the signal tests.
std::unique_ptr<Command> sinefitCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("sinefit"), tr("IEEE 1057 sine fits (3- and 4-parameter, chirp), windows, THD, SINAD and ENOB"),
                       tr("(INPUT | --db FILE --recording ID) --column C [--freq F] [--model 3|4|chirp] [--f0 F0 --rate K --start T|auto [--f1 F1]] "
                          "[--window S] [--overlap O] [--harmonics H] [--full-scale X] [--reference COLUMN|FILE[:COLUMN] "
                          "[--reference-sensitivity MV_PER_G] [--reference-full-scale V] [--reference-start T]] [--format json|csv] [-o FILE]"),
                       {{QStringLiteral("INPUT"), tr("Text table with a time column."), tr("missing INPUT file (or --db FILE --recording ID)"),
                         QStringLiteral("recording")}}},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
