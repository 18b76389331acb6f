#include "analysis/vibration/Profile.h"

#include <QCoreApplication>

#include <cmath>

namespace imulab::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::vibration", s); }

bool positive(double v) { return std::isfinite(v) && v > 0; }
} // namespace

QStringList validate(const Profile &p)
{
    QStringList errors;
    const auto &bp = p.breakpoints;
    if (bp.size() < 2)
        errors << tr("a profile needs at least two ASD breakpoints, it has %1").arg(bp.size());
    for (std::size_t i = 0; i < bp.size(); ++i) {
        const int row = int(i) + 1;
        if (!positive(bp[i].frequencyHz))
            errors << tr("breakpoint %1: the frequency %2 Hz is not positive").arg(row).arg(bp[i].frequencyHz);
        else if (i > 0 && positive(bp[i - 1].frequencyHz) && !(bp[i].frequencyHz > bp[i - 1].frequencyHz))
            errors << tr("breakpoint %1: %2 Hz does not follow %3 Hz (frequencies must increase)")
                          .arg(row)
                          .arg(bp[i].frequencyHz)
                          .arg(bp[i - 1].frequencyHz);
        if (!positive(bp[i].asd))
            errors << tr("breakpoint %1: the ASD %2 g²/Hz is not positive").arg(row).arg(bp[i].asd);
    }
    if (p.broadbandSweepRateHzPerS && !positive(*p.broadbandSweepRateHzPerS))
        errors << tr("the broadband sweep rate %1 Hz/s is not positive").arg(*p.broadbandSweepRateHzPerS);
    for (std::size_t i = 0; i < p.narrowBands.size(); ++i) {
        const NarrowBand &b = p.narrowBands[i];
        const QString which = tr("narrow band %1").arg(i + 1);
        if (!positive(b.fLoHz) || !positive(b.fHiHz) || !(b.fHiHz > b.fLoHz))
            errors << tr("%1: %2–%3 Hz is not a band of positive, increasing frequencies").arg(which).arg(b.fLoHz).arg(b.fHiHz);
        else if (bp.size() >= 2 && (b.fLoHz < p.fMinHz() || b.fHiHz > p.fMaxHz()))
            errors << tr("%1: %2–%3 Hz is outside the profile's %4–%5 Hz")
                          .arg(which)
                          .arg(b.fLoHz)
                          .arg(b.fHiHz)
                          .arg(p.fMinHz())
                          .arg(p.fMaxHz());
        if (!positive(b.asd))
            errors << tr("%1: the ASD %2 g²/Hz is not positive").arg(which).arg(b.asd);
        if (!positive(b.sweepRateHzPerS))
            errors << tr("%1: the sweep rate %2 Hz/s is not positive").arg(which).arg(b.sweepRateHzPerS);
        for (std::size_t j = 0; j < i; ++j) {
            const NarrowBand &o = p.narrowBands[j];
            if (b.fLoHz < o.fHiHz && o.fLoHz < b.fHiHz)
                errors << tr("%1 (%2–%3 Hz) overlaps narrow band %4 (%5–%6 Hz)")
                              .arg(which)
                              .arg(b.fLoHz)
                              .arg(b.fHiHz)
                              .arg(j + 1)
                              .arg(o.fLoHz)
                              .arg(o.fHiHz);
        }
    }
    for (std::size_t i = 0; i < p.sineSweeps.size(); ++i) {
        const SineSweep &s = p.sineSweeps[i];
        const QString which = tr("sine sweep %1").arg(i + 1);
        if (!positive(s.f1Hz) || !positive(s.f2Hz) || s.f1Hz == s.f2Hz)
            errors << tr("%1: %2 → %3 Hz is not a sweep between two different positive frequencies")
                          .arg(which)
                          .arg(s.f1Hz)
                          .arg(s.f2Hz);
        if (!positive(s.amplitudeG))
            errors << tr("%1: the amplitude %2 g is not positive").arg(which).arg(s.amplitudeG);
        if (!positive(s.rate))
            errors << tr("%1: the sweep rate %2 %3 is not positive")
                          .arg(which)
                          .arg(s.rate)
                          .arg(s.mode == SweepMode::Linear ? tr("Hz/s") : tr("oct/min"));
    }
    const Tolerances &t = p.tolerances;
    if (!positive(t.alarmDb) || !positive(t.abortDb) || t.abortDb < t.alarmDb)
        errors << tr("the tolerances need 0 < alarm ≤ abort, got alarm ±%1 dB and abort ±%2 dB").arg(t.alarmDb).arg(t.abortDb);
    if (!positive(t.grmsFraction) || !(t.grmsFraction < 1))
        errors << tr("the g-rms tolerance ±%1 % is not between 0 and 100 %").arg(100 * t.grmsFraction);
    if (p.sectionDurationS && !positive(*p.sectionDurationS))
        errors << tr("the section duration %1 s is not positive").arg(*p.sectionDurationS);
    return errors;
}

std::optional<std::vector<Breakpoint>> parseBreakpoints(const QString &text, QString *error)
{
    std::vector<Breakpoint> out;
    const QStringList items = text.split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (qsizetype i = 0; i < items.size(); ++i) {
        const QStringList parts = items[i].trimmed().split(QLatin1Char(':'));
        bool okF = false, okP = false;
        const double f = parts.size() == 2 ? parts[0].trimmed().toDouble(&okF) : 0;
        const double p = parts.size() == 2 ? parts[1].trimmed().toDouble(&okP) : 0;
        if (!okF || !okP) {
            if (error)
                *error = tr("item %1, '%2', is not FREQUENCY:ASD (Hz:g²/Hz, e.g. 20:0.04)").arg(i + 1).arg(items[i].trimmed());
            return std::nullopt;
        }
        out.push_back({f, p});
    }
    if (out.empty()) {
        if (error)
            *error = tr("no breakpoints: give FREQUENCY:ASD pairs, e.g. 20:0.01,80:0.04,2000:0.04");
        return std::nullopt;
    }
    return out;
}

} // namespace imulab::vibration
