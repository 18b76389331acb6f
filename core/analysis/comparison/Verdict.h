#pragma once

#include "analysis/comparison/AllanComparison.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace imulab::comparison {

/// What the verdict judges by, each editable in the campaign and stored with the result. Defaults:
/// the paper's where it gives one (the ±50 % of the bias-instability region that is "physiological",
/// §7; c = √2; the AIS402's static precision of ±20 mg, Table 5), else the lab's: a spread across
/// axes may grow threefold (the paper's unit grew ×11.7 for the biases and ×3.5 for the scale
/// factors, and was damaged), a change beyond its uncertainty is one of more than 2σ for the region
/// and 3σ for a coefficient (for the whole family of coefficients compared: with m of them, each
/// must pass the Bonferroni threshold whose false-alarm chance is 1/m of 3σ's), and a signal-test
/// run may change its amplitude by 3 % and end with 1 % THD.
struct Criteria
{
    double regionFactor = 1.4142135623730951; ///< c of the region c·σ_min
    double biasSpreadRatio = 3;
    double scaleSpreadRatio = 3;
    double staticPrecision = 20e-3 * 9.80665; ///< m/s², the largest per-axis bias change allowed
    double regionChange = 0.5;                ///< fraction, ± (the paper's "physiological" band)
    double regionSigmas = 2;                  ///< a region change beyond the band must also be beyond this many σ
    double coefficientSigmas = 3;
    double signalAmplitudeChange = 0.03; ///< fraction, ±, a run after against before
    double signalThd = 0.01;             ///< fraction, a run's THD after

    [[nodiscard]] QJsonObject toJson() const;
    /// The defaults with the keys of `o` over them; nullopt with why for an unknown key or a value
    /// out of range.
    static std::optional<Criteria> fromJson(const QJsonObject &o, QString *error);
};

enum class Outcome { Pass, Fail, Inconclusive };
QString outcomeKeyword(Outcome o); ///< "pass", "fail", "inconclusive"

struct CriterionResult
{
    QString name;       ///< the JSON key: bias_spread_ratio, …
    double value = 0;   ///< SI or a fraction (NaN when an input is missing)
    double threshold = 0;
    Outcome outcome = Outcome::Inconclusive;
    QString text; ///< for people, with units: "bias spread ×11.7 (limit ×3)"
};

/// The six-position results before and after, per axis (m/s² and fractions), with the biases' 1σ.
struct CalibrationInputs
{
    Eigen::Vector3d biasBefore, biasAfter, scaleBefore, scaleAfter;
    Eigen::Vector3d sigmaBefore = Eigen::Vector3d::Zero(), sigmaAfter = Eigen::Vector3d::Zero();
};

/// One signal-test run after the vibration against the same run before.
struct SignalRunChange
{
    QString run;
    double amplitudeBefore = 0, amplitudeAfter = 0; ///< m/s²
    std::optional<double> thdBefore, thdAfter;      ///< a sine's
    [[nodiscard]] double change() const { return amplitudeBefore > 0 ? amplitudeAfter / amplitudeBefore - 1 : 0; }
};

struct Assessment
{
    std::vector<CriterionResult> criteria;
    Outcome overall = Outcome::Inconclusive;
    QString verdict; ///< one line: "degraded: bias spread ×11.7; bias-instability region +125 % (significant)"
};

/// Judges what there is: a part that is missing leaves its criteria inconclusive, as does a region
/// that runs off its curve or whose uncertainty is unknown while it changed beyond the band. Degraded
/// when any criterion fails; no significant change when none fails and the spreads and the region
/// are decided; inconclusive otherwise, naming what could not be decided.
Assessment assess(const Criteria &criteria, const std::optional<CalibrationInputs> &calibration,
                  const std::vector<AllanChannelComparison> &allan, const std::vector<SignalRunChange> &signal);

} // namespace imulab::comparison
