#include "analysis/vibration/Presets.h"

#include <QCoreApplication>

namespace imulab::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::vibration", s); }

/// Table 2's rows for one section; only the 300–400 and 1400–1600 Hz levels and the broadband rate differ.
Profile paperSection(const QString &name, const QString &description, double upperBandsAsd, double broadbandRate,
                     double durationS)
{
    Profile p;
    p.name = name;
    p.description = description;
    p.breakpoints = {{15.0, 0.040}, {2000.0, 0.040}};
    p.broadbandSweepRateHzPerS = broadbandRate;
    p.narrowBands = {{45.0, 60.0, 0.100, 0.067}, {300.0, 400.0, upperBandsAsd, 0.445}, {1400.0, 1600.0, upperBandsAsd, 0.890}};
    p.sectionDurationS = durationS;
    return p;
}
} // namespace

QStringList presetNames()
{
    return {QStringLiteral("paper-functional"), QStringLiteral("paper-endurance"), QStringLiteral("paper")};
}

Profile paperFunctional()
{
    return paperSection(
        QStringLiteral("paper-functional"),
        tr("De Pasquale & Somà 2010, Table 2, functional section (30 min per axis, before and after the endurance)"), 0.172,
        3.684, 30 * 60.0);
}

Profile paperEndurance()
{
    return paperSection(QStringLiteral("paper-endurance"),
                        tr("De Pasquale & Somà 2010, Table 2, endurance section (5 h per axis)"), 0.266, 0.100, 5 * 3600.0);
}

std::vector<Profile> preset(const QString &name)
{
    if (name == QLatin1String("paper-functional"))
        return {paperFunctional()};
    if (name == QLatin1String("paper-endurance"))
        return {paperEndurance()};
    if (name == QLatin1String("paper"))
        return {paperFunctional(), paperEndurance()};
    return {};
}

} // namespace imulab::vibration
