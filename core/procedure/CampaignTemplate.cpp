#include "procedure/CampaignTemplate.h"

#include "analysis/comparison/Verdict.h"
#include "procedure/StepParameters.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <cmath>

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::CampaignTemplate", s); }

using store::StepKind;

/// Durations of one template; the paper's are §3 and §5.3 of De Pasquale & Somà (2010).
struct Plan
{
    double dwell, transition;                 ///< six-position: s per face, s per turn
    double warmup, staticDuration;            ///< static recording: s
    double functional, endurance;             ///< vibration sections: s
    double sineDuration;                      ///< signal tests: s per sine run
    bool fullSignalSet;                       ///< every level and frequency of §5.3, or one of each kind
};

constexpr Plan kPaper{1200, 30, 3600, 43200, 1800, 18000, 30, true};
constexpr Plan kQuick{20, 5, 60, 1200, 60, 300, 10, false};

QJsonObject sixPosition(const Plan &p)
{
    return {{QStringLiteral("dwell_s"), p.dwell},
            {QStringLiteral("transition_s"), p.transition},
            {QStringLiteral("faces"), QJsonArray{"+x", "-x", "+y", "-y", "+z", "-z"}}};
}

QJsonObject staticAllan(const Plan &p)
{
    return {{QStringLiteral("warmup_s"), p.warmup},
            {QStringLiteral("duration_s"), p.staticDuration},
            {QStringLiteral("rate_hz"), 100.0},
            {QStringLiteral("face"), QStringLiteral("+z")}};
}

QJsonObject sine(const QString &axis, double g, double hz, double seconds)
{
    return {{QStringLiteral("name"), QStringLiteral("sine %1 %2 g %3 Hz").arg(axis).arg(g).arg(hz)},
            {QStringLiteral("kind"), QStringLiteral("sine")},
            {QStringLiteral("axis"), axis},
            {QStringLiteral("amplitude_g"), g},
            {QStringLiteral("frequency_hz"), hz},
            {QStringLiteral("duration_s"), seconds}};
}

QJsonObject sweep(const QString &axis, double g, bool up)
{
    // 5 → 10 Hz, then 10 → 5 Hz, at 0.5 Hz/s: two runs of 10 s (the paper's Fig. 9 a and b).
    const double from = up ? 5.0 : 10.0, to = up ? 10.0 : 5.0;
    return {{QStringLiteral("name"), QStringLiteral("sweep %1 %2 g %3-%4 Hz").arg(axis).arg(g).arg(from).arg(to)},
            {QStringLiteral("kind"), QStringLiteral("sweep")},
            {QStringLiteral("axis"), axis},
            {QStringLiteral("amplitude_g"), g},
            {QStringLiteral("f1_hz"), from},
            {QStringLiteral("f2_hz"), to},
            {QStringLiteral("rate_hz_per_s"), 0.5},
            {QStringLiteral("duration_s"), sweepSeconds(from, to, 0.5)}};
}

QJsonObject signalTests(const Plan &p)
{
    QJsonArray runs;
    for (const char *a : {"x", "y", "z"}) {
        const QString axis = QLatin1String(a);
        if (p.fullSignalSet) {
            for (double g : {0.3, 0.6})
                for (double hz : {6.0, 8.0})
                    runs.append(sine(axis, g, hz, p.sineDuration)); // output stability
            for (double hz : {1.5, 2.0})
                runs.append(sine(axis, 0.02, hz, p.sineDuration)); // low frequency
            for (double g : {0.3, 0.6})
                for (bool up : {true, false})
                    runs.append(sweep(axis, g, up));
        } else {
            runs.append(sine(axis, 0.3, 6.0, p.sineDuration));
            runs.append(sine(axis, 0.02, 2.0, p.sineDuration));
            runs.append(sweep(axis, 0.3, true));
        }
    }
    return {{QStringLiteral("runs"), runs}};
}

QJsonObject vibration(const Plan &p)
{
    QJsonArray sections;
    for (const char *a : {"x", "y", "z"})
        for (const auto &[kind, seconds] : {std::pair{"functional", p.functional}, std::pair{"endurance", p.endurance},
                                            std::pair{"functional", p.functional}})
            sections.append(QJsonObject{{QStringLiteral("axis"), QLatin1String(a)},
                                        {QStringLiteral("kind"), QLatin1String(kind)},
                                        {QStringLiteral("duration_s"), seconds}});
    const QJsonObject mapping{{QStringLiteral("x"), QStringLiteral("+x")}, {QStringLiteral("y"), QStringLiteral("+y")},
                              {QStringLiteral("z"), QStringLiteral("+z")}};
    return {{QStringLiteral("profile"), QStringLiteral("paper")}, {QStringLiteral("sections"), sections},
            {QStringLiteral("axis_mapping"), mapping}};
}

QJsonObject comparison()
{
    QJsonObject criteria = comparison::Criteria{}.toJson();
    criteria.remove(QStringLiteral("region_factor")); // the step's c
    return {{QStringLiteral("c"), std::sqrt(2.0)}, {QStringLiteral("gravity_window_s"), 900.0}, {QStringLiteral("criteria"), criteria}};
}

QJsonObject parametersFor(StepKind kind, const Plan &p)
{
    switch (kind) {
    case StepKind::SixPosition:
    case StepKind::SixPositionAfter: return sixPosition(p);
    case StepKind::StaticAllan:
    case StepKind::StaticAllanAfter: return staticAllan(p);
    case StepKind::SignalTests:
    case StepKind::SignalTestsAfter: return signalTests(p);
    case StepKind::Vibration: return vibration(p);
    case StepKind::Comparison: return comparison();
    }
    return {};
}

const Plan *planOf(const QString &name)
{
    if (name == QLatin1String("paper"))
        return &kPaper;
    if (name == QLatin1String("quick"))
        return &kQuick;
    return nullptr;
}

double number(const QJsonObject &o, const char *key) { return o.value(QLatin1String(key)).toDouble(); }

} // namespace

QStringList campaignTemplateNames() { return {QStringLiteral("paper"), QStringLiteral("quick")}; }

std::optional<CampaignTemplate> campaignTemplate(const QString &name)
{
    const Plan *p = planOf(name);
    if (!p)
        return std::nullopt;
    CampaignTemplate t;
    t.name = name;
    t.description = name == QLatin1String("paper")
                        ? tr("The procedure of De Pasquale & Somà (2010) with the paper's durations: 20 min per face, "
                             "1 h warm-up and 12 h static at 100 Hz, 18 h of vibration")
                        : tr("The same steps, short: a sanity check or a training run (20 s per face, 20 min static, "
                             "21 min of vibration)");
    for (const StepKind k : {StepKind::SixPosition, StepKind::StaticAllan, StepKind::SignalTests, StepKind::Vibration,
                             StepKind::SixPositionAfter, StepKind::StaticAllanAfter, StepKind::SignalTestsAfter,
                             StepKind::Comparison})
        t.steps.push_back({k, parametersFor(k, *p)});
    return t;
}

QJsonObject defaultParameters(StepKind kind, const QString &templateName)
{
    const Plan *p = planOf(templateName);
    return parametersFor(kind, p ? *p : kPaper);
}

double plannedSeconds(StepKind kind, const QJsonObject &o)
{
    switch (kind) {
    case StepKind::SixPosition:
    case StepKind::SixPositionAfter: {
        const auto faces = o.value(QStringLiteral("faces")).toArray().size();
        return faces * number(o, "dwell_s") + std::max<qsizetype>(0, faces - 1) * number(o, "transition_s");
    }
    case StepKind::StaticAllan:
    case StepKind::StaticAllanAfter: return number(o, "warmup_s") + number(o, "duration_s");
    case StepKind::SignalTests:
    case StepKind::SignalTestsAfter: {
        double total = 0;
        for (const auto &r : o.value(QStringLiteral("runs")).toArray())
            total += r.toObject().value(QStringLiteral("duration_s")).toDouble();
        return total;
    }
    case StepKind::Vibration: {
        double total = 0;
        for (const auto &s : o.value(QStringLiteral("sections")).toArray())
            total += s.toObject().value(QStringLiteral("duration_s")).toDouble();
        return total;
    }
    case StepKind::Comparison: return 0;
    }
    return 0;
}

QString stepTitle(StepKind kind)
{
    switch (kind) {
    case StepKind::SixPosition: return tr("Six-position test, before");
    case StepKind::StaticAllan: return tr("Static recording (Allan), before");
    case StepKind::SignalTests: return tr("Signal tests, before");
    case StepKind::Vibration: return tr("Vibration");
    case StepKind::SixPositionAfter: return tr("Six-position test, after");
    case StepKind::StaticAllanAfter: return tr("Static recording (Allan), after");
    case StepKind::SignalTestsAfter: return tr("Signal tests, after");
    case StepKind::Comparison: return tr("Comparison and verdict");
    }
    return {};
}

bool isAfterStep(StepKind kind)
{
    return kind == StepKind::SixPositionAfter || kind == StepKind::StaticAllanAfter || kind == StepKind::SignalTestsAfter;
}

} // namespace imulab::procedure
