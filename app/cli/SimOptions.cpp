#include "cli/SimOptions.h"

#include "cli/Command.h"
#include "cli/Options.h"
#include "sim/ModelOverrides.h"
#include "sim/Presets.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCoreApplication>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::SimulateCommand", s); }
} // namespace

QString simOptionsSynopsis()
{
    return tr("[--preset NAME] [--seed N] [--rate HZ] [--duration D] [--position FACE | --sequence FACE:D,...] "
              "[--transition D] [--tilt DEG] [--latitude DEG] [--altitude M] [--gravity M/S2] [--damaged] "
              "[--set KEY=VALUE]...");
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
              "--damaged applies the changes the paper measured after vibration (Table 6).\n\n"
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
    const double tilt = numberOption(p, QStringLiteral("tilt"), -45, 45) * units::kDegree;
    for (auto &d : s.sequence.dwells)
        d.pose.tiltEast = tilt;
    return s;
}

} // namespace imulab::cli
