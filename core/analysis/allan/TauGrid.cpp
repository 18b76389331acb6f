#include "analysis/allan/TauGrid.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace imulab::allan {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::allan::TauGrid", s); }
}

std::optional<TauGrid> TauGrid::parse(const QString &text, QString *error)
{
    TauGrid g;
    const QString t = text.trimmed().toLower();
    if (t == QLatin1String("octave"))
        return g;
    if (t == QLatin1String("decade")) {
        g.kind = Kind::Decade;
        return g;
    }
    if (t == QLatin1String("all")) {
        g.kind = Kind::All;
        return g;
    }
    bool isInt = false;
    const int n = t.toInt(&isInt);
    if (isInt && !t.contains(QLatin1Char(','))) {
        if (n < 1 || n > 1000) {
            if (error)
                *error = tr("points per decade must be between 1 and 1000, got %1").arg(n);
            return std::nullopt;
        }
        g.kind = Kind::PerDecade;
        g.perDecade = n;
        return g;
    }
    g.kind = Kind::Explicit;
    for (const auto &part : t.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double tau = part.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(tau) || tau <= 0) {
            if (error)
                *error = tr("'%1' is not octave, decade, all, a number of points per decade or a list of "
                            "positive τ values in seconds").arg(text);
            return std::nullopt;
        }
        g.taus.push_back(tau);
    }
    if (g.taus.empty()) {
        if (error)
            *error = tr("empty τ list");
        return std::nullopt;
    }
    return g;
}

std::vector<std::size_t> TauGrid::averagingFactors(Estimator e, std::size_t phasePoints, double tau0,
                                                   QString *error) const
{
    const std::size_t maxM = maxAveragingFactor(e, phasePoints);
    std::vector<std::size_t> m;
    switch (kind) {
    case Kind::Octave:
        for (std::size_t v = 1; v <= maxM; v *= 2)
            m.push_back(v);
        break;
    case Kind::Decade:
        for (std::size_t decade = 1; decade <= maxM; decade *= 10)
            for (std::size_t f : {1, 2, 4})
                if (f * decade <= maxM)
                    m.push_back(f * decade);
        break;
    case Kind::All:
        for (std::size_t v = 1; v <= maxM; ++v)
            m.push_back(v);
        break;
    case Kind::PerDecade:
        for (int k = 0;; ++k) {
            const double v = std::round(std::pow(10.0, static_cast<double>(k) / perDecade));
            if (v > static_cast<double>(maxM))
                break;
            m.push_back(static_cast<std::size_t>(v));
        }
        break;
    case Kind::Explicit:
        for (double tau : taus) {
            const double ratio = tau / tau0;
            const double r = std::round(ratio);
            if (r < 1 || std::abs(ratio - r) > 1e-6 * std::max(1.0, r)) {
                if (error)
                    *error = tr("τ = %1 s is not a whole multiple of τ0 = %2 s").arg(tau).arg(tau0);
                return {};
            }
            if (r > static_cast<double>(maxM)) {
                if (error)
                    *error = tr("τ = %1 s needs more data: %2 allows at most τ = %3 s with %4 samples")
                                 .arg(tau).arg(estimatorName(e)).arg(double(maxM) * tau0).arg(phasePoints);
                return {};
            }
            m.push_back(static_cast<std::size_t>(r));
        }
        break;
    }
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
    if (m.empty() && error)
        *error = (phasePoints == 1 ? tr("1 phase point is too few for %2 (it needs at least %3)")
                                   : tr("%1 phase points are too few for %2 (it needs at least %3)").arg(phasePoints))
                     .arg(estimatorName(e))
                     .arg(stopRatio(e));
    return m;
}

} // namespace imulab::allan
