#include "procedure/SignalRun.h"

#include "analysis/signal/Reference.h"
#include "procedure/StepParameters.h"
#include "units/Duration.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::SignalRun", s); }

bool failWith(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

constexpr const char *kAxisNames[] = {"x", "y", "z"};

/// Sweep windows: about a second each, half overlapping; short enough that the frequency moves
/// by only the rate × 1 s inside one.
constexpr double kSweepWindowS = 1.0;

std::vector<double> slice(const std::vector<double> &v, std::size_t from, std::size_t to)
{
    return {v.begin() + std::ptrdiff_t(from), v.begin() + std::ptrdiff_t(to)};
}

} // namespace

std::optional<SignalRun> SignalRun::fromJson(const QJsonObject &o, QString *error)
{
    // The step's own check says what is wrong with a run, in its words.
    const QStringList problems =
        checkStepParameters(store::StepKind::SignalTests, {{QStringLiteral("runs"), QJsonArray{o}}});
    SignalRun r;
    r.name = o.value(QStringLiteral("name")).toString();
    r.kind = o.value(QStringLiteral("kind")).toString() == QLatin1String("sweep") ? Kind::Sweep : Kind::Sine;
    r.axis = int(QStringList{"x", "y", "z"}.indexOf(o.value(QStringLiteral("axis")).toString()));
    r.amplitude = o.value(QStringLiteral("amplitude_g")).toDouble() * units::kStandardGravity;
    r.frequencyHz = o.value(QStringLiteral("frequency_hz")).toDouble();
    r.f1Hz = o.value(QStringLiteral("f1_hz")).toDouble();
    r.f2Hz = o.value(QStringLiteral("f2_hz")).toDouble();
    r.rateHzPerS = o.value(QStringLiteral("rate_hz_per_s")).toDouble();
    r.durationS = o.value(QStringLiteral("duration_s")).toDouble();
    // Campaigns planned before sweeps went one way hold f1 → f2 → f1 in twice the time.
    r.sweepBack = r.kind == Kind::Sweep && r.rateHzPerS > 0 && r.f1Hz != r.f2Hz &&
                  std::fabs(r.durationS - 2 * sweepSeconds(r.f1Hz, r.f2Hz, r.rateHzPerS)) < 1e-3;
    QStringList left;
    for (const QString &p : problems)
        if (!(r.sweepBack && p.contains(QStringLiteral("duration_s"))))
            left << p.section(QStringLiteral(": "), 1); // without "run 1: "
    if (!left.isEmpty()) {
        failWith(error, tr("run '%1': %2").arg(r.name, left.join(QStringLiteral("; "))));
        return std::nullopt;
    }
    return r;
}

QString SignalRun::instruction() const
{
    const double g = amplitude / units::kStandardGravity;
    const QString level = tr("%1 g peak (%2 m/s²)").arg(g, 0, 'g', 4).arg(amplitude, 0, 'f', 3);
    const QString along = QLatin1String(kAxisNames[std::clamp(axis, 0, 2)]);
    if (kind == Kind::Sine)
        return tr("Sine along %1: %2 at %3 Hz, for %4").arg(along, level).arg(frequencyHz, 0, 'g', 6).arg(units::formatDuration(durationS));
    return sweepBack ? tr("Linear sweep along %1: %2, %3 → %4 → %3 Hz at %5 Hz/s (%6)")
                           .arg(along, level)
                           .arg(f1Hz, 0, 'g', 6)
                           .arg(f2Hz, 0, 'g', 6)
                           .arg(rateHzPerS, 0, 'g', 6)
                           .arg(units::formatDuration(durationS))
                     : tr("Linear sweep along %1: %2, %3 → %4 Hz at %5 Hz/s (%6)")
                           .arg(along, level)
                           .arg(f1Hz, 0, 'g', 6)
                           .arg(f2Hz, 0, 'g', 6)
                           .arg(rateHzPerS, 0, 'g', 6)
                           .arg(units::formatDuration(durationS));
}

sim::SineMotion SignalRun::motion(double t0) const
{
    sim::SineMotion m;
    m.axis = axis;
    m.amplitude = amplitude;
    m.frequency = kind == Kind::Sine ? frequencyHz : f1Hz;
    // The phase makes the motion start at zero crossing at t0 (as a shaker starts).
    if (kind == Kind::Sweep) {
        m.sweepRateHzPerS = rateHzPerS;
        m.sweepToHz = f2Hz;
        m.sweepBack = sweepBack;
        m.sweepStartS = t0;
    }
    m.phase = -2 * units::kPi * m.frequency * t0;
    return m;
}

namespace {

std::optional<ReferenceFigures> sineAgainstReference(const SignalRunFigures &f, double t0, const TimeSeries &ref, QString *error)
{
    const auto c = signaltest::compareWithReference(f.fit, t0, signaltest::Model::FourParameter, {}, ref.t, ref.y, error);
    if (!c)
        return std::nullopt;
    return ReferenceFigures{c->reference.amplitude, c->amplitudeError * 100, c->phaseDiffRad, c->delayS};
}

/// The reference's own sweep (its start found as the unit's), window by window with the same law:
/// the amplitudes compared on average, the lag as the difference of the two starts.
std::optional<ReferenceFigures> sweepAgainstReference(const SignalRun &run, const SignalRunFigures &f, const TimeSeries &ref,
                                                      QString *error)
{
    namespace sig = signaltest;
    const double sign = run.f2Hz >= run.f1Hz ? 1.0 : -1.0, oneWay = sweepSeconds(run.f1Hz, run.f2Hz, run.rateHzPerS);
    const auto start = sig::estimateChirpStart(ref.t, ref.y, run.f1Hz, sign * run.rateHzPerS, oneWay, error);
    if (!start)
        return std::nullopt;
    const auto lo = std::size_t(std::lower_bound(ref.t.begin(), ref.t.end(), *start) - ref.t.begin());
    const auto hi = std::size_t(std::upper_bound(ref.t.begin(), ref.t.end(), *start + oneWay) - ref.t.begin());
    const auto w = sig::windowFits(slice(ref.t, lo, hi), slice(ref.y, lo, hi), sig::Model::Chirp, run.f1Hz,
                                   {run.f1Hz, sign * run.rateHzPerS, *start}, kSweepWindowS, 0.5, error);
    if (!w || w->empty())
        return std::nullopt;
    double sum = 0;
    for (const auto &x : *w)
        sum += x.fit.amplitude;
    ReferenceFigures r;
    r.amplitude = sum / double(w->size());
    r.amplitudeErrorPercent = (f.fit.amplitude / r.amplitude - 1) * 100;
    r.delayS = f.sweepStartS - *start;
    r.phaseDiffRad = std::remainder(-2 * units::kPi * 0.5 * (run.f1Hz + run.f2Hz) * r.delayS, 2 * units::kPi);
    return r;
}

} // namespace

std::optional<SignalRunFigures> analyseSignalRun(const SignalRun &run, const SampleBlock &b, QString *error,
                                                 const TimeSeries *reference)
{
    namespace sig = signaltest;
    const QString axis = QLatin1String(kAxisNames[std::clamp(run.axis, 0, 2)]);
    const auto fail = [&](const QString &why) -> std::optional<SignalRunFigures> {
        failWith(error, tr("run '%1': %2").arg(run.name, why));
        return std::nullopt;
    };
    const std::vector<double> &t = b.t, &y = b.acc[std::size_t(std::clamp(run.axis, 0, 2))];
    const double span = t.size() > 1 ? t.back() - t.front() : 0;
    const double lowest = run.kind == SignalRun::Kind::Sine ? run.frequencyHz : std::min(run.f1Hz, run.f2Hz);
    if (t.size() < 16 || y.size() != t.size() || span * lowest < 3)
        return fail(tr("%1 samples over %2 are too few for a fit at %3 Hz (three cycles at least)")
                        .arg(t.size())
                        .arg(units::formatDuration(span))
                        .arg(lowest));
    SignalRunFigures f;
    QString why;
    if (run.kind == SignalRun::Kind::Sine) {
        const auto fit = sig::fit4(t, y, run.frequencyHz, &why);
        if (!fit)
            return fail(tr("no steady sine near %1 Hz on axis %2: %3").arg(run.frequencyHz).arg(axis, why));
        f.fit = *fit;
        f.residual = sig::residualFigures(t, y, *fit);
        f.frequencyErrorPpm = (fit->frequencyHz - run.frequencyHz) / run.frequencyHz * 1e6;
        if (const auto h = sig::harmonics(t, y, fit->frequencyHz, 5, &why))
            f.thd = h->thd;
        const auto w = sig::windowFits(t, y, sig::Model::ThreeParameter, fit->frequencyHz, {}, std::max(1.0, 5 / fit->frequencyHz), 0, &why);
        if (w)
            f.windows = *w;
        for (int k = 0; k < 3; ++k)
            if (k != run.axis)
                if (const auto other = sig::fit3(t, b.acc[std::size_t(k)], fit->frequencyHz, &why))
                    f.crossAxis[std::size_t(k)] = other->amplitude / std::max(fit->amplitude, 1e-300);
    } else {
        // Where the sweep began is estimated (the technician starts the shaker by hand, there is no
        // trigger); then windows of about a second are fitted with the sweep's law, which has no
        // bias where a sine fitted at a window's centre frequency reads 1 % low (doc §8).
        const double sign = run.f2Hz >= run.f1Hz ? 1.0 : -1.0, oneWay = sweepSeconds(run.f1Hz, run.f2Hz, run.rateHzPerS);
        const auto start = sig::estimateChirpStart(t, y, run.f1Hz, sign * run.rateHzPerS, oneWay, &why);
        if (!start)
            return fail(tr("no sweep from %1 to %2 Hz on axis %3: %4").arg(run.f1Hz).arg(run.f2Hz).arg(axis, why));
        f.sweepStartS = *start;
        std::vector<sig::ChirpLaw> legs{{run.f1Hz, sign * run.rateHzPerS, *start}};
        if (run.sweepBack)
            legs.push_back({run.f2Hz, -sign * run.rateHzPerS, *start + oneWay});
        std::array<double, 3> cross{};
        for (const auto &law : legs) {
            const auto lo = std::size_t(std::lower_bound(t.begin(), t.end(), law.startS) - t.begin());
            const auto hi = std::size_t(std::upper_bound(t.begin(), t.end(), law.startS + oneWay) - t.begin());
            const auto tl = slice(t, lo, hi), yl = slice(y, lo, hi);
            const auto w = sig::windowFits(tl, yl, sig::Model::Chirp, run.f1Hz, law, kSweepWindowS, 0.5, &why);
            const auto whole = sig::fitChirp(tl, yl, law, &why);
            if (!w || !whole)
                return fail(tr("the sweep from %1 Hz on axis %2 cannot be fitted: %3").arg(law.f0Hz).arg(axis, why));
            f.windows.insert(f.windows.end(), w->begin(), w->end());
            for (int k = 0; k < 3; ++k)
                if (k != run.axis)
                    if (const auto other = sig::fitChirp(tl, slice(b.acc[std::size_t(k)], lo, hi), law, &why))
                        cross[std::size_t(k)] += other->amplitude / std::max(whole->amplitude, 1e-300) / double(legs.size());
        }
        if (f.windows.size() < 3)
            return fail(tr("no sweep between %1 and %2 Hz on axis %3 (%4 windows of 1 s fitted)")
                            .arg(run.f1Hz)
                            .arg(run.f2Hz)
                            .arg(axis)
                            .arg(f.windows.size()));
        double lo = 1e300, hi = 0, sum = 0, fsum = 0, rsum = 0;
        for (const auto &w : f.windows) {
            lo = std::min(lo, w.fit.amplitude);
            hi = std::max(hi, w.fit.amplitude);
            sum += w.fit.amplitude;
            fsum += w.fit.frequencyHz;
            rsum += w.fit.residualRms * w.fit.residualRms;
        }
        const double n = double(f.windows.size());
        f.fit.amplitude = sum / n;
        f.fit.frequencyHz = fsum / n;
        f.fit.residualRms = std::sqrt(rsum / n);
        f.flatnessDb = 20 * std::log10(hi / lo);
        f.crossAxis = cross;
    }
    f.amplitudeErrorPercent = (f.fit.amplitude - run.amplitude) / run.amplitude * 100;
    f.sinadDb = sig::sinadDb(f.fit.amplitude, f.fit.residualRms);
    if (f.sinadDb < 0)
        return fail(tr("the unit did not see the motion on axis %1: %2 m/s² fitted under %3 m/s² rms of noise")
                        .arg(axis)
                        .arg(f.fit.amplitude, 0, 'g', 3)
                        .arg(f.fit.residualRms, 0, 'g', 3));
    f.stability = sig::stability(f.windows);
    if (reference && !reference->empty()) {
        // Only the run's own span of the reference (a DAQ file may hold more), which must cover most of it.
        const auto lo = std::size_t(std::lower_bound(reference->t.begin(), reference->t.end(), t.front()) - reference->t.begin());
        const auto hi = std::size_t(std::upper_bound(reference->t.begin(), reference->t.end(), t.back()) - reference->t.begin());
        const TimeSeries ref{slice(reference->t, lo, hi), slice(reference->y, lo, hi)};
        const double covered = ref.size() > 1 ? ref.t.back() - ref.t.front() : 0.0;
        if (covered < 0.9 * span)
            return fail(tr("the reference accelerometer's record covers %1 of the run's %2 (from %3 s to %4 s on the unit's clock): "
                           "is its start right?")
                            .arg(units::formatDuration(covered), units::formatDuration(span))
                            .arg(t.front(), 0, 'f', 3)
                            .arg(t.back(), 0, 'f', 3));
        auto r = run.kind == SignalRun::Kind::Sine ? sineAgainstReference(f, t.front(), ref, &why) : sweepAgainstReference(run, f, ref, &why);
        if (!r)
            return fail(tr("the reference accelerometer: %1").arg(why));
        f.reference = r;
    }
    return f;
}

namespace {

/// A sweep's amplitude at `hz`, linear between its windows; nullopt outside them.
std::optional<double> amplitudeAt(const std::vector<signaltest::WindowFit> &windows, double hz)
{
    for (std::size_t i = 1; i < windows.size(); ++i) {
        const auto &a = windows[i - 1].fit, &b = windows[i].fit;
        const double lo = std::min(a.frequencyHz, b.frequencyHz), hi = std::max(a.frequencyHz, b.frequencyHz);
        if (hz < lo || hz > hi || hi == lo)
            continue;
        return a.amplitude + (b.amplitude - a.amplitude) * (hz - a.frequencyHz) / (b.frequencyHz - a.frequencyHz);
    }
    return std::nullopt;
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); }

} // namespace

QString SignalComparison::describe() const
{
    const QString along = QLatin1String(kAxisNames[std::clamp(axis, 0, 2)]);
    switch (kind) {
    case Kind::Linearity:
        return tr("linearity %1 (%2 / %3): %4 %").arg(along, second, first).arg(value * 100, 0, 'f', 3);
    case Kind::FrequencyDependence:
        return tr("frequency dependence %1 (%2 / %3): %4 dB").arg(along, second, first).arg(value, 0, 'f', 2);
    case Kind::Hysteresis:
        return tr("up/down hysteresis %1 (%2, %3): %4 dB at most").arg(along, first, second).arg(value, 0, 'f', 2);
    }
    return {};
}

std::vector<SignalComparison> compareSignalRuns(const std::vector<SignalRun> &runs,
                                                const std::vector<const SignalRunFigures *> &figures)
{
    std::vector<SignalComparison> out;
    const std::size_t n = std::min(runs.size(), figures.size());
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const SignalRun &a = runs[i], &b = runs[j];
            const SignalRunFigures *fa = figures[i], *fb = figures[j];
            if (!fa || !fb || a.axis != b.axis || a.kind != b.kind)
                continue;
            if (a.kind == SignalRun::Kind::Sine) {
                if (same(a.frequencyHz, b.frequencyHz) && !same(a.amplitude, b.amplitude)) {
                    const bool up = a.amplitude < b.amplitude;
                    const auto &lo = up ? *fa : *fb, &hi = up ? *fb : *fa;
                    const auto &rl = up ? a : b, &rh = up ? b : a;
                    out.push_back({SignalComparison::Kind::Linearity, a.axis, rl.name, rh.name,
                                   (hi.fit.amplitude / lo.fit.amplitude) / (rh.amplitude / rl.amplitude) - 1});
                } else if (same(a.amplitude, b.amplitude) && !same(a.frequencyHz, b.frequencyHz)) {
                    const bool up = a.frequencyHz < b.frequencyHz;
                    const auto &lo = up ? *fa : *fb, &hi = up ? *fb : *fa;
                    out.push_back({SignalComparison::Kind::FrequencyDependence, a.axis, up ? a.name : b.name, up ? b.name : a.name,
                                   20 * std::log10(hi.fit.amplitude / lo.fit.amplitude)});
                }
            } else if (same(a.amplitude, b.amplitude) && same(a.f1Hz, b.f2Hz) && same(a.f2Hz, b.f1Hz)) {
                double worst = -1;
                for (const auto &w : fa->windows)
                    if (const auto other = amplitudeAt(fb->windows, w.fit.frequencyHz))
                        worst = std::max(worst, std::fabs(20 * std::log10(w.fit.amplitude / *other)));
                if (worst >= 0)
                    out.push_back({SignalComparison::Kind::Hysteresis, a.axis, a.name, b.name, worst});
            }
        }
    return out;
}

QJsonObject SignalRunFigures::toJson(const SignalRun &run) const
{
    QJsonArray list;
    for (const auto &w : windows)
        list.append(QJsonObject{{QStringLiteral("t"), w.tCentre},
                                {QStringLiteral("frequency"), w.fit.frequencyHz},
                                {QStringLiteral("amplitude"), w.fit.amplitude}});
    QJsonObject o{{QStringLiteral("name"), run.name},
                  {QStringLiteral("kind"), run.kind == SignalRun::Kind::Sine ? QStringLiteral("sine") : QStringLiteral("sweep")},
                  {QStringLiteral("axis"), QLatin1String(kAxisNames[std::clamp(run.axis, 0, 2)])},
                  {QStringLiteral("commanded_amplitude"), run.amplitude},
                  {QStringLiteral("amplitude"), fit.amplitude},
                  {QStringLiteral("amplitude_error_percent"), amplitudeErrorPercent},
                  {QStringLiteral("frequency"), fit.frequencyHz},
                  {QStringLiteral("residual_rms"), fit.residualRms},
                  {QStringLiteral("sinad_db"), sinadDb},
                  {QStringLiteral("stability"),
                   QJsonObject{{QStringLiteral("mean"), stability.mean},
                               {QStringLiteral("cv"), stability.cv},
                               {QStringLiteral("p2p"), stability.peakToPeak},
                               {QStringLiteral("drift_per_min"), stability.driftPercentPerMin}}},
                  {QStringLiteral("cross_axis"), QJsonObject{{QStringLiteral("x"), crossAxis[0]},
                                                             {QStringLiteral("y"), crossAxis[1]},
                                                             {QStringLiteral("z"), crossAxis[2]}}},
                  {QStringLiteral("windows"), list}};
    if (reference)
        o.insert(QStringLiteral("reference"), QJsonObject{{QStringLiteral("amplitude"), reference->amplitude},
                                                          {QStringLiteral("amplitude_error_percent"), reference->amplitudeErrorPercent},
                                                          {QStringLiteral("phase_diff"), reference->phaseDiffRad},
                                                          {QStringLiteral("delay_s"), reference->delayS}});
    if (run.kind == SignalRun::Kind::Sine) {
        o.insert(QStringLiteral("commanded_frequency"), run.frequencyHz);
        o.insert(QStringLiteral("frequency_error_ppm"), frequencyErrorPpm);
        o.insert(QStringLiteral("phase"), fit.phaseRad);
        o.insert(QStringLiteral("offset"), fit.offset);
        o.insert(QStringLiteral("thd"), thd);
        o.insert(QStringLiteral("thd_n"), residual.thdPlusNoise);
        o.insert(QStringLiteral("nrmse"), residual.nrmse);
        o.insert(QStringLiteral("peak_residual"), residual.peak);
    } else {
        o.insert(QStringLiteral("f1"), run.f1Hz);
        o.insert(QStringLiteral("sweep_start"), sweepStartS);
        o.insert(QStringLiteral("f2"), run.f2Hz);
        o.insert(QStringLiteral("rate"), run.rateHzPerS);
        o.insert(QStringLiteral("flatness_db"), flatnessDb);
    }
    return o;
}

} // namespace imulab::procedure
