#include "cli/SimOptions.h"

#include "cli/Command.h"
#include "cli/Options.h"
#include "sim/ModelOverrides.h"
#include "sim/Presets.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCoreApplication>

#include <cmath>
#include <optional>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SimulateCommand", s); }
/// A number with an optional unit among `units` (the first is the default and factor 1).
std::optional<double> withUnit(QString text, const std::vector<std::pair<QString, double>> &units)
{
    text = text.trimmed();
    for (const auto &[suffix, factor] : units)
        if (!suffix.isEmpty() && text.endsWith(suffix, Qt::CaseInsensitive)) {
            bool ok = false;
            const double v = text.chopped(suffix.size()).toDouble(&ok);
            return ok && std::isfinite(v) ? std::optional<double>(v * factor) : std::nullopt;
        }
    bool ok = false;
    const double v = text.toDouble(&ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

} // namespace

std::optional<sim::SineMotion> parseExcitation(const QString &spec, QString *why)
{
    const QStringList f = spec.split(QLatin1Char(':'));
    const auto fail = [&](const QString &w) -> std::optional<sim::SineMotion> {
        *why = w;
        return std::nullopt;
    };
    if (f.size() < 4)
        return fail(tr("AXIS:sine:A:F or AXIS:chirp:A:F1:F2:RATE[:up]"));
    sim::SineMotion m;
    const QString axis = f[0].trimmed().toLower();
    if (axis != QLatin1String("x") && axis != QLatin1String("y") && axis != QLatin1String("z"))
        return fail(tr("the axis is x, y or z, not '%1'").arg(f[0]));
    m.axis = axis == QLatin1String("x") ? 0 : axis == QLatin1String("y") ? 1 : 2;
    const auto amplitude = withUnit(f[2], {{QStringLiteral("m/s2"), 1.0}, {QStringLiteral("g"), units::kStandardGravity}});
    if (!amplitude || *amplitude <= 0)
        return fail(tr("the amplitude '%1' is not a positive number of g or m/s2").arg(f[2]));
    m.amplitude = *amplitude;
    const std::vector<std::pair<QString, double>> hz{{QStringLiteral("Hz"), 1.0}};
    const auto f1 = withUnit(f[3], hz);
    if (!f1 || *f1 <= 0)
        return fail(tr("the frequency '%1' is not a positive number of Hz").arg(f[3]));
    m.frequency = *f1;
    const QString kind = f[1].trimmed().toLower();
    if (kind == QLatin1String("sine")) {
        if (f.size() != 4)
            return fail(tr("a sine is AXIS:sine:A:F"));
        return m;
    }
    if (kind != QLatin1String("chirp"))
        return fail(tr("the kind is sine or chirp, not '%1'").arg(f[1]));
    if (f.size() < 6 || f.size() > 7 || (f.size() == 7 && f[6].trimmed() != QLatin1String("up")))
        return fail(tr("a sweep is AXIS:chirp:A:F1:F2:RATE[:up] (RATE in Hz/s)"));
    const auto f2 = withUnit(f[4], hz);
    const auto rate = withUnit(f[5], {{QStringLiteral("Hz/s"), 1.0}});
    if (!f2 || *f2 <= 0 || *f2 == *f1)
        return fail(tr("the sweep's end '%1' is a positive frequency other than its start").arg(f[4]));
    if (!rate || *rate <= 0)
        return fail(tr("the sweep rate '%1' is not a positive number of Hz/s").arg(f[5]));
    m.sweepToHz = *f2;
    m.sweepRateHzPerS = *rate;
    m.sweepBack = f.size() == 6;
    return m;
}

QString simOptionsSynopsis()
{
    return tr("[--preset NAME] [--seed N] [--rate HZ] [--duration D] [--position FACE | --sequence FACE:D,...] "
              "[--transition D] [--tilt DEG] [--latitude DEG] [--altitude M] [--gravity M/S2] [--damaged] "
              "[--set KEY=VALUE]... [--excite AXIS:sine:A:F | AXIS:chirp:A:F1:F2:RATE[:up]]...");
}

QString simOptionsDetails()
{
    QString presets;
    for (const auto &n : sim::presetNames())
        presets += QStringLiteral("  %1  %2\n").arg(n.leftJustified(9), sim::preset(n)->description);
    return tr("Presets:\n%1\n"
              "Durations: 250ms, 90s, 20min, 12h, 2d, or plain seconds.\n"
              "Faces: +x -x +y -y +z -z (the sensor axis that points up).\n"
              "--sequence runs positions in order, e.g. the six-position test:\n"
              "  --sequence +x:20min,-x:20min,+y:20min,-y:20min,+z:20min,-z:20min --transition 10s\n"
              "--damaged applies the changes the paper measured after vibration (Table 6).\n"
              "--excite puts the unit on a shaker (the paper's §5.3 signal tests), e.g. y:sine:0.3g:6Hz, or\n"
              "  y:chirp:0.3g:5Hz:10Hz:0.5 for a sweep 5 → 10 → 5 Hz at 0.5 Hz/s (:up for one way); the\n"
              "  amplitude in g or m/s2, peak. The unit reads it through its bandwidth (paper: 5 Hz).\n\n"
              "Parameters for --set (SI units: m/s² and rad/s based; Q in u·s, N in u/√Hz, B in u, "
              "K in u/√s, R in u/s):\n  %2")
        .arg(presets, sim::overrideKeys().join(QStringLiteral("\n  ")));
}

void addSimOptions(QCommandLineParser &p, const QString &defaultDuration)
{
    p.addOptions({
        {QStringLiteral("preset"), tr("Virtual unit: paper (default) or consumer."), tr("NAME"), sim::defaultPresetName()},
        {QStringLiteral("seed"), tr("Random seed; the same seed gives the same recording (default 1)."), tr("N"), QStringLiteral("1")},
        {QStringLiteral("rate"), tr("Sample rate, 1 to 2000 Hz (default: the preset's)."), tr("HZ")},
        {QStringLiteral("duration"), tr("Length of a single-position recording (default %1).").arg(defaultDuration), tr("D"), defaultDuration},
        {QStringLiteral("position"), tr("Face up for a single-position recording (default +z)."), tr("FACE"), QStringLiteral("+z")},
        {QStringLiteral("sequence"), tr("Positions with dwell times, FACE:D,FACE:D,..."), tr("LIST")},
        {QStringLiteral("transition"), tr("Time to turn between positions of a sequence (default 5s)."), tr("D"), QStringLiteral("5s")},
        {QStringLiteral("tilt"), tr("Levelling error of the fixture, degrees about East (default 0)."), tr("DEG"), QStringLiteral("0")},
        {QStringLiteral("latitude"), tr("Latitude for Earth rate and normal gravity, degrees (default 45.0628, Torino)."), tr("DEG"),
         QString::number(units::kTorinoLatitudeDeg)},
        {QStringLiteral("altitude"), tr("Height for normal gravity, m (default 240)."), tr("M"), QString::number(units::kTorinoHeightM)},
        {QStringLiteral("gravity"), tr("Local gravity in m/s², instead of the normal-gravity formula."), tr("M/S2")},
        {QStringLiteral("damaged"), tr("Simulate the unit after the vibration test (paper Table 6 changes).")},
        {QStringLiteral("set"), tr("Override a model parameter, SI units; repeatable."), tr("KEY=VALUE")},
        {QStringLiteral("excite"), tr("A sine or a sweep along an axis, AXIS:sine:A:F or AXIS:chirp:A:F1:F2:RATE[:up]; repeatable."),
         tr("SPEC")},
    });
}

SimSetup parseSimOptions(const QCommandLineParser &p, bool zeroDurationMeansForever)
{
    SimSetup s;
    auto model = sim::preset(p.value(QStringLiteral("preset")));
    if (!model)
        throw Failure::usage(tr("--preset: unknown preset '%1' (%2)")
                                 .arg(p.value(QStringLiteral("preset")), sim::presetNames().join(QStringLiteral(", "))));
    s.damaged = p.isSet(QStringLiteral("damaged"));
    if (s.damaged)
        model = sim::DamageModel::paperVibration().apply(*model);
    if (p.isSet(QStringLiteral("rate")))
        model->sampleRate = numberOption(p, QStringLiteral("rate"), 1, 2000);
    for (const auto &assignment : p.values(QStringLiteral("set")))
        if (const QString e = sim::applyOverride(*model, assignment); !e.isEmpty())
            throw Failure::usage(QStringLiteral("--set: ") + e);
    s.model = *model;

    bool seedOk = false;
    s.seed = p.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk)
        throw Failure::usage(tr("--seed: '%1' is not a non-negative integer").arg(p.value(QStringLiteral("seed"))));

    s.env.latitude = numberOption(p, QStringLiteral("latitude"), -90, 90) * units::kDegree;
    s.env.gravity = p.isSet(QStringLiteral("gravity"))
                        ? numberOption(p, QStringLiteral("gravity"), 9.7, 9.9)
                        : units::normalGravity(s.env.latitude, numberOption(p, QStringLiteral("altitude"), -500, 9000));

    if (p.isSet(QStringLiteral("sequence"))) {
        // A sequence has its own faces and dwells: a --position beside it would be ignored.
        if (p.isSet(QStringLiteral("position")))
            throw Failure::usage(tr("give --position or --sequence, not both (a sequence names its own faces)"));
        if (p.isSet(QStringLiteral("duration")) && !zeroDurationMeansForever) // record and emulate: how long to run
            throw Failure::usage(tr("give --duration or --sequence, not both (a sequence gives each dwell its own duration)"));
        QString error;
        const auto parsed = sim::PoseSequence::parse(p.value(QStringLiteral("sequence")), &error);
        if (!parsed)
            throw Failure::usage(QStringLiteral("--sequence: ") + error);
        s.sequence = *parsed;
        s.sequence.transition = durationOption(p, QStringLiteral("transition"));
    } else {
        if (p.isSet(QStringLiteral("transition")))
            throw Failure::usage(tr("--transition is the turn between the positions of a --sequence; there is none here"));
        const auto face = sim::parseFace(p.value(QStringLiteral("position")));
        if (!face)
            throw Failure::usage(tr("--position: '%1' is not one of +x -x +y -y +z -z").arg(p.value(QStringLiteral("position"))));
        double d = durationOption(p, QStringLiteral("duration"));
        if (d == 0 && zeroDurationMeansForever)
            d = 1e12; // ~30 000 years: "until stopped"
        if (d <= 0)
            throw Failure::usage(tr("--duration must be positive"));
        s.sequence.dwells.push_back({sim::Pose{*face}, d});
    }
    for (const QString &spec : p.values(QStringLiteral("excite"))) {
        QString why;
        const auto motion = parseExcitation(spec, &why);
        if (!motion)
            throw Failure::usage(tr("--excite '%1': %2").arg(spec, why));
        s.excitation.push_back(*motion);
    }
    const double tilt = numberOption(p, QStringLiteral("tilt"), -45, 45) * units::kDegree;
    for (auto &d : s.sequence.dwells)
        d.pose.tiltEast = tilt;
    return s;
}

} // namespace imulab::cli
