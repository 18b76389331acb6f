#pragma once

#include "store/Entities.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::procedure {

/// One step of a campaign as planned: its kind and its parameters (SI, the keys below).
///  - six_position[_after]: dwell_s (per face), transition_s, faces ["+x", …];
///  - static_allan[_after]: warmup_s, duration_s, rate_hz, face;
///  - signal_tests[_after]: runs [{name, kind sine|sweep, axis, amplitude_g, frequency_hz | f1_hz, f2_hz,
///    rate_hz_per_s, duration_s}] (a sweep goes once from f1 to f2: the paper's ten runs per axis are
///    four sines at 0.3/0.6 g and 6/8 Hz, two at 0.02 g and 1.5/2 Hz, and 5 → 10 and 10 → 5 Hz at 0.3 and 0.6 g);
///  - vibration: profile, sections [{axis, kind functional|endurance, duration_s}];
///  - comparison: c (the bias-instability region factor), gravity_window_s.
struct StepPlan
{
    store::StepKind kind = store::StepKind::SixPosition;
    QJsonObject parameters;
};

/// The steps a new campaign starts with. Built in: `paper` (De Pasquale & Somà 2010, §3, with the
/// paper's durations) and `quick` (the same steps, short, for a sanity check or a training run).
struct CampaignTemplate
{
    QString name;
    QString description;
    std::vector<StepPlan> steps;
};

QStringList campaignTemplateNames();
std::optional<CampaignTemplate> campaignTemplate(const QString &name);
/// The default parameters of a step kind in template `name` (for a step added to a custom campaign).
QJsonObject defaultParameters(store::StepKind kind, const QString &templateName = QStringLiteral("paper"));

/// What the step takes on the bench clock, s, from its parameters (dwells and turns, warm-up and
/// recording, runs, shaker sections); 0 for the comparison.
double plannedSeconds(store::StepKind kind, const QJsonObject &parameters);
/// "Six-position test, before", "Vibration", … (translated).
QString stepTitle(store::StepKind kind);
/// The characterisation steps that repeat one of before the vibration.
bool isAfterStep(store::StepKind kind);

} // namespace imulab::procedure
