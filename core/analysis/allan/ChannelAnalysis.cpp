#include "analysis/allan/ChannelAnalysis.h"

#include "analysis/allan/PhaseData.h"
#include "text/Numbers.h"

#include <QCoreApplication>

#include <cmath>

namespace imulab::allan {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::allan::ChannelAnalysis", s); }
} // namespace

std::optional<ChannelResult> analyseChannel(const QString &source, const QString &name, std::vector<double> values,
                                            double tau0, const ChannelSettings &s, QString *error,
                                            const ProgressCallback &progress)
{
    auto fail = [&](const QString &why) -> std::optional<ChannelResult> {
        if (error)
            *error = tr("%1: column '%2': %3").arg(source, name, why);
        return std::nullopt;
    };
    ChannelResult c;
    c.name = name;
    c.quantity = quantityForColumn(name);
    if (!s.phase) {
        // Counted in the samples given, not in the phase points they become (one more).
        for (Estimator e : s.analysis.estimators)
            if (values.size() + 1 < std::size_t(stopRatio(e)))
                return fail(tr("%1 too few for %2 (it needs at least %3)")
                                .arg(values.size() == 1 ? tr("1 sample is") : tr("%1 samples are").arg(values.size()),
                                     estimatorName(e))
                                .arg(stopRatio(e) - 1));
        values.reserve(values.size() + 1);
        rateToPhaseInPlace(values, tau0);
    }
    c.result = analyzePhase(values, tau0, s.analysis, progress);
    if (c.result.cancelled) {
        if (error)
            error->clear();
        return std::nullopt;
    }
    if (!c.result.error.isEmpty())
        return fail(c.result.error);
    for (const auto &r : c.result.rows)
        if (!std::isfinite(r.dev)) // never a nan as a result
            return fail(tr("the deviation at τ = %1 s is not finite (values or τ0 out of range)").arg(text::shortest(r.tau)));
    const Estimator fitted = [&] {
        for (const auto &r : c.result.rows)
            if (r.estimator == Estimator::OADEV)
                return Estimator::OADEV;
        return c.result.rows.front().estimator;
    }();
    for (const auto &r : c.result.rows)
        if (r.estimator == fitted)
            c.curve.push_back(r);
    c.region = biasInstabilityRegion(c.curve, s.c);
    if (s.fit != ChannelSettings::Fit::No) {
        QString why;
        c.fit = fitNoiseModel(c.curve, &why);
        if (!c.fit && s.fit == ChannelSettings::Fit::Required)
            return fail(why);
    }
    return c;
}

} // namespace imulab::allan
