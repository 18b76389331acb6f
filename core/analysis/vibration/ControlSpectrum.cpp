#include "analysis/vibration/ControlSpectrum.h"

#include "analysis/vibration/Asd.h"
#include "analysis/vibration/Log.h"
#include "analysis/vibration/ProfileFigures.h"
#include "text/TextTable.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace imulab::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::vibration", s); }

bool positive(double v) { return std::isfinite(v) && v > 0; }
} // namespace

std::optional<ControlSpectrum> readControlSpectrum(const QString &path, QString *error)
{
    auto fail = [&](const QString &what) {
        if (error)
            *error = what;
        return std::nullopt;
    };
    QString readError;
    const auto table = text::readTextTable(path, {}, &readError);
    if (!table)
        return fail(readError);
    int fCol = table->findAny({"f", "freq", "frequency", "f_hz", "hz", "frequency_hz"});
    int aCol = table->findAny({"asd", "psd", "asd_g2_per_hz", "g2/hz", "g²/hz", "g^2/hz", "asd_g2hz"});
    if (fCol < 0 || aCol < 0) {
        fCol = 0;
        aCol = 1;
    }
    if (table->columns.size() < 2)
        return fail(tr("%1: a control spectrum needs two columns, f (Hz) and ASD (g²/Hz); the file has %2")
                        .arg(path)
                        .arg(table->columns.size()));
    const auto &fc = table->columns[std::size_t(fCol)], &ac = table->columns[std::size_t(aCol)];
    if (!fc.numeric || !ac.numeric)
        return fail(tr("%1: the columns '%2' and '%3' must hold numbers").arg(path, fc.name, ac.name));
    ControlSpectrum out;
    out.path = path;
    QStringList problems;
    for (std::size_t i = 0; i < table->rowCount(); ++i) {
        const double f = fc.values[i], a = ac.values[i];
        const qint64 line = table->lineOfRow[i];
        const QString at = QStringLiteral("%1:%2: ").arg(path).arg(line);
        if (!positive(f))
            problems << at + tr("the frequency %1 Hz is not positive").arg(f);
        else if (!out.lines.empty() && !(f > out.lines.back().frequencyHz))
            problems
                << at + tr("%1 Hz does not follow %2 Hz (frequencies must increase)").arg(f).arg(out.lines.back().frequencyHz);
        if (!positive(a))
            problems << at + tr("the ASD %1 g²/Hz is not positive").arg(a);
        if (positive(f) && (out.lines.empty() || f > out.lines.back().frequencyHz)) {
            out.lines.push_back({f, a});
            out.fileLines.push_back(line);
        }
    }
    if (out.lines.size() < 2 && problems.isEmpty())
        problems << tr("%1: a control spectrum needs at least two lines, it has %2").arg(path).arg(out.lines.size());
    if (!problems.isEmpty())
        return fail(problems.join(QLatin1Char('\n')));
    qCDebug(lcVibration) << "control spectrum" << path << out.lines.size() << "lines";
    return out;
}

ControlComparison compareControl(const Profile &profile, const ControlSpectrum &control)
{
    ControlComparison c;
    const Tolerances &t = profile.tolerances;
    for (std::size_t i = 0; i < control.lines.size(); ++i) {
        LineCheck l;
        l.frequencyHz = control.lines[i].frequencyHz;
        l.asd = control.lines[i].asd;
        l.fileLine = i < control.fileLines.size() ? control.fileLines[i] : 0;
        if (l.frequencyHz < profile.fMinHz() || l.frequencyHz > profile.fMaxHz()) {
            l.verdict = LineCheck::Verdict::Outside;
            ++c.outsideLines;
            c.lines.push_back(l);
            continue;
        }
        l.lowerAsd = asdAt(profile.breakpoints, l.frequencyHz);
        l.upperAsd = std::max(l.lowerAsd, envelopeAsdAt(profile, l.frequencyHz));
        l.lowerAsd = std::min(l.lowerAsd, envelopeAsdAt(profile, l.frequencyHz));
        l.deviationDb = l.asd > l.upperAsd   ? 10 * std::log10(l.asd / l.upperAsd)
                        : l.asd < l.lowerAsd ? 10 * std::log10(l.asd / l.lowerAsd)
                                             : 0.0;
        const double off = std::abs(l.deviationDb);
        if (off > t.abortDb) {
            l.verdict = LineCheck::Verdict::Abort;
            ++c.abortLines;
        } else if (off > t.alarmDb) {
            l.verdict = LineCheck::Verdict::Alarm;
            ++c.alarmLines;
        }
        if (off > std::abs(c.worstDeviationDb)) {
            c.worstDeviationDb = l.deviationDb;
            c.worstFrequencyHz = l.frequencyHz;
        }
        c.lines.push_back(l);
    }
    c.overlapLoHz = std::max(profile.fMinHz(), control.lines.front().frequencyHz);
    c.overlapHiHz = std::min(profile.fMaxHz(), control.lines.back().frequencyHz);
    if (c.overlapHiHz > c.overlapLoHz) {
        c.controlGrms = std::sqrt(weightedIntegral(control.lines, c.overlapLoHz, c.overlapHiHz, 0));
        c.referenceGrmsLow = std::sqrt(weightedIntegral(profile.breakpoints, c.overlapLoHz, c.overlapHiHz, 0));
        c.referenceGrmsHigh = bandGrms(profile, c.overlapLoHz, c.overlapHiHz);
        c.referenceGrmsLow = std::min(c.referenceGrmsLow, c.referenceGrmsHigh);
        c.grmsLowLimit = c.referenceGrmsLow * (1 - t.grmsFraction);
        c.grmsHighLimit = c.referenceGrmsHigh * (1 + t.grmsFraction);
        c.grmsWithin = c.controlGrms >= c.grmsLowLimit && c.controlGrms <= c.grmsHighLimit;
        if (c.overlapLoHz > profile.fMinHz() || c.overlapHiHz < profile.fMaxHz())
            c.notes << tr("the control spectrum covers %1–%2 Hz of the profile's %3–%4 Hz; the g-rms compares that range only")
                           .arg(formatFigure(c.overlapLoHz), formatFigure(c.overlapHiHz), formatFigure(profile.fMinHz()),
                                formatFigure(profile.fMaxHz()));
    } else {
        c.notes << tr("the control spectrum (%1–%2 Hz) does not overlap the profile (%3–%4 Hz)")
                       .arg(formatFigure(control.lines.front().frequencyHz), formatFigure(control.lines.back().frequencyHz),
                            formatFigure(profile.fMinHz()), formatFigure(profile.fMaxHz()));
    }
    return c;
}

} // namespace imulab::vibration
