#include "analysis/vibration/ProfileFigures.h"

#include "analysis/vibration/Asd.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace imulab::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::vibration", s); }

constexpr double kPi = 3.14159265358979323846;

/// ∫ over [lo, hi] of envelope(f)·f^k df: the background's integral, with each narrow band's
/// plateau put in place of the background over the band's overlap with [lo, hi].
double envelopeMoment(const Profile &p, double lo, double hi, double k)
{
    double sum = weightedIntegral(p.breakpoints, lo, hi, k);
    for (const NarrowBand &b : p.narrowBands) {
        const double a = std::max(lo, b.fLoHz), z = std::min(hi, b.fHiHz);
        if (!(z > a))
            continue;
        sum += b.asd * powerLawIntegral(a, std::pow(a, k), z, k) - weightedIntegral(p.breakpoints, a, z, k);
    }
    return sum;
}

/// The largest background level over [lo, hi]: a power law peaks at an end, so the ends and the
/// breakpoints between them are enough.
double maxBackground(const Profile &p, double lo, double hi)
{
    double m = std::max(asdAt(p.breakpoints, lo), asdAt(p.breakpoints, hi));
    for (const Breakpoint &b : p.breakpoints)
        if (b.frequencyHz > lo && b.frequencyHz < hi)
            m = std::max(m, b.asd);
    return m;
}

QString hz(double f) { return formatFigure(f) + tr(" Hz"); }
QString seconds(double s) { return formatFigure(s) + tr(" s"); }
QString hours(double s) { return QLocale::c().toString(s / 3600.0, 'f', 2) + tr(" h"); }
QString rateText(const SweepFigure &s) { return formatFigure(s.rate) + (s.octavesPerMinute ? tr(" oct/min") : tr(" Hz/s")); }

QString elementName(const SweepFigure &s)
{
    switch (s.kind) {
    case SweepFigure::Kind::Broadband: return tr("broadband %1–%2").arg(hz(s.f1Hz), hz(s.f2Hz));
    case SweepFigure::Kind::NarrowBand: return tr("narrow band %1–%2").arg(hz(s.f1Hz), hz(s.f2Hz));
    case SweepFigure::Kind::Sine: return tr("sine sweep %1 → %2").arg(hz(s.f1Hz), hz(s.f2Hz));
    }
    return {};
}

/// What the section does to one sweep: it does not fit, or it ends part-way through a pass.
void sweepWarnings(const SweepFigure &s, double duration, QStringList &warnings)
{
    if (!s.sweepsPerSection)
        return;
    const double n = *s.sweepsPerSection;
    const QString broadbandNote = s.kind == SweepFigure::Kind::Broadband
                                      ? tr(" Random broadband is not normally swept; the rate is kept as given, not corrected.")
                                      : QString();
    if (n < 1) {
        // The rate a whole pass would need, rounded up, and how far the given rate gets.
        const double scale = std::pow(10.0, 3 - std::floor(std::log10(s.rate)));
        QString need, reached;
        if (s.octavesPerMinute) {
            const double octaves = std::abs(std::log2(s.f2Hz / s.f1Hz));
            need = formatFigure(std::ceil(octaves / (duration / 60.0) * scale) / scale) + tr(" oct/min");
            reached = hz(s.f1Hz * std::pow(2.0, (s.f2Hz > s.f1Hz ? 1 : -1) * s.rate * duration / 60.0));
        } else {
            need = formatFigure(std::ceil(std::abs(s.f2Hz - s.f1Hz) / duration * scale) / scale) + tr(" Hz/s");
            reached = hz(s.f1Hz + (s.f2Hz > s.f1Hz ? 1 : -1) * s.rate * duration);
        }
        warnings << tr("%1 at %2: one pass takes %3 (%4), longer than the %5 (%6) section, which holds only %7 of a pass; "
                       "a whole pass needs at least %8, and at the given rate the section ends at %9.%10")
                        .arg(elementName(s), rateText(s), seconds(s.oneWaySeconds), hours(s.oneWaySeconds), seconds(duration),
                             hours(duration), QLocale::c().toString(n, 'f', 2), need, reached)
                        .arg(broadbandNote);
    } else if (std::abs(n - std::round(n)) / n > 0.05) {
        // A section that ends part-way through a pass exposes part of the range less; below 5 % of
        // the section (the paper's narrow bands: 80.4 passes in 5 h) that is not worth a warning.
        warnings << tr("%1 at %2: the %3 section holds %4 one-way passes of %5, not a whole number: the partial pass is "
                       "%6 % of the section.%7")
                        .arg(elementName(s), rateText(s), seconds(duration), QLocale::c().toString(n, 'f', 2),
                             seconds(s.oneWaySeconds), QLocale::c().toString(100 * std::abs(n - std::round(n)) / n, 'f', 0))
                        .arg(broadbandNote);
    }
}
} // namespace

QString formatFigure(double v, int significant)
{
    if (!std::isfinite(v) || v == 0)
        return QLocale::c().toString(v, 'f', 0);
    const int decimals = std::max(0, significant - 1 - int(std::floor(std::log10(std::abs(v)))));
    QString t = QLocale::c().toString(v, 'f', decimals);
    if (t.contains(QLatin1Char('.'))) {
        while (t.endsWith(QLatin1Char('0')))
            t.chop(1);
        if (t.endsWith(QLatin1Char('.')))
            t.chop(1);
    }
    return t;
}

double sweepSeconds(double f1Hz, double f2Hz, double rate, bool octavesPerMinute)
{
    return octavesPerMinute ? std::abs(std::log2(f2Hz / f1Hz)) / rate * 60.0 : std::abs(f2Hz - f1Hz) / rate;
}

double envelopeMeanSquare(const Profile &p, double lo, double hi) { return envelopeMoment(p, lo, hi, 0); }

double bandGrms(const Profile &p, double lo, double hi) { return std::sqrt(std::max(0.0, envelopeMeanSquare(p, lo, hi))); }

double envelopeAsdAt(const Profile &p, double f)
{
    for (const NarrowBand &b : p.narrowBands)
        if (f >= b.fLoHz && f <= b.fHiHz)
            return b.asd;
    return asdAt(p.breakpoints, f);
}

double instantaneousGrms(const Profile &p, double bandwidthHz)
{
    double ms = weightedIntegral(p.breakpoints, p.fMinHz(), p.fMaxHz(), 0);
    for (const NarrowBand &b : p.narrowBands) {
        const double width = b.fHiHz - b.fLoHz;
        const double excess = b.asd * width - weightedIntegral(p.breakpoints, b.fLoHz, b.fHiHz, 0);
        ms += std::min(bandwidthHz, width) / width * excess;
    }
    return std::sqrt(std::max(0.0, ms));
}

ProfileFigures computeFigures(const Profile &p, std::optional<double> sectionDurationS)
{
    ProfileFigures out;
    out.sectionDurationS = sectionDurationS ? sectionDurationS : p.sectionDurationS;
    const double lo = p.fMinHz(), hi = p.fMaxHz();
    const double g = units::kStandardGravity;
    out.grms = std::sqrt(envelopeMoment(p, lo, hi, 0));
    out.grmsBroadband = std::sqrt(weightedIntegral(p.breakpoints, lo, hi, 0));
    // P in g²/Hz → (m/s²)²/Hz with g²; /(2πf)² per integration to velocity, again to displacement.
    out.velocityRmsMPerS = std::sqrt(g * g / std::pow(2 * kPi, 2) * envelopeMoment(p, lo, hi, -2));
    out.displacementRmsM = std::sqrt(g * g / std::pow(2 * kPi, 4) * envelopeMoment(p, lo, hi, -4));
    out.displacementPeakToPeakM = 6.0 * out.displacementRmsM;

    const auto section = out.sectionDurationS;
    auto add = [&](SweepFigure s) {
        s.oneWaySeconds = sweepSeconds(s.f1Hz, s.f2Hz, s.rate, s.octavesPerMinute);
        if (section)
            s.sweepsPerSection = *section / s.oneWaySeconds;
        out.sweeps.push_back(s);
    };
    if (p.broadbandSweepRateHzPerS)
        add({SweepFigure::Kind::Broadband, lo, hi, *p.broadbandSweepRateHzPerS, false, 0, {}});
    for (const NarrowBand &b : p.narrowBands) {
        out.bands.push_back({b.fLoHz, b.fHiHz, bandGrms(p, b.fLoHz, b.fHiHz)});
        add({SweepFigure::Kind::NarrowBand, b.fLoHz, b.fHiHz, b.sweepRateHzPerS, false, 0, {}});
        const double background = maxBackground(p, b.fLoHz, b.fHiHz);
        if (background > b.asd)
            out.warnings << tr("narrow band %1–%2 at %3 g²/Hz is below the broadband level (up to %4 g²/Hz) in its range: "
                               "the envelope takes the band's level there")
                                .arg(hz(b.fLoHz), hz(b.fHiHz), formatFigure(b.asd), formatFigure(background));
    }
    for (const SineSweep &s : p.sineSweeps) {
        const bool log = s.mode == SweepMode::Logarithmic;
        add({SweepFigure::Kind::Sine, s.f1Hz, s.f2Hz, s.rate, log, 0, {}});
        const double fLow = std::min(s.f1Hz, s.f2Hz);
        out.sines.push_back({s.amplitudeG / std::sqrt(2.0), s.amplitudeG * g / std::pow(2 * kPi * fLow, 2)});
    }
    if (section)
        for (const SweepFigure &s : out.sweeps)
            sweepWarnings(s, *section, out.warnings);
    return out;
}

} // namespace imulab::vibration
