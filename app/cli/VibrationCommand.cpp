#include "analysis/vibration/ControlSpectrum.h"
#include "analysis/vibration/Presets.h"
#include "analysis/vibration/ProfileFigures.h"
#include "analysis/vibration/ProfileJson.h"
#include "cli/Commands.h"
#include "cli/Options.h"
#include "cli/VibrationSchedule.h"
#include "units/Duration.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::VibrationCommand", s); }

namespace vib = imulab::vibration;
using vib::formatFigure;

// One entry per action; `run` dispatches on it.
const QStringList kActions{"profile", "event", "import", "status"};

QString details()
{
    return tr("Vibration step of the procedure (De Pasquale & Somà 2010, §3.2; MIL-STD-810E Method 514.4).\n\n"
              "  profile [--preset NAME | --asd f:P,... | --profile FILE.json] [--band LO:HI]... [--duration D]\n"
              "          [--control FILE.csv] [--format text|json]\n"
              "      The figures of a random profile: overall g-rms (narrow bands as plateaus over their whole\n"
              "      range), the broadband alone, band-limited g-rms, velocity and displacement rms and the 3σ\n"
              "      peak-to-peak displacement, one-way sweep times and sweeps per section, and warnings where\n"
              "      the numbers do not fit together (they are shown as given, never corrected).\n"
              "      Presets: %1.\n"
              "      paper holds both sections; its JSON keys at the top are those of the governing\n"
              "      (highest g-rms) section, with every section under \"profiles\". Without a profile\n"
              "      option: --preset paper.\n"
              "      --control compares a controller's control spectrum (CSV: f Hz, ASD g²/Hz) with one profile:\n"
              "      dB per line against the alarm and abort lines, and the g-rms against its tolerance.\n"
              "  profile --session ID [--store --section functional|endurance (--preset P | --asd … | --profile F)]\n"
              "      The profiles a campaign's vibration step runs (functional, endurance), their sweeps per\n"
              "      section from its plan. --store keeps the profile given as the step's own for those\n"
              "      sections, until its first event is logged.\n")
               .arg(vib::presetNames().join(QStringLiteral(", "))) +
           scheduleDetails() +
           tr("\n"
              "Example: imulab-cli vibration profile --asd 20:0.01,80:0.04,350:0.04,2000:0.007 --format json");
}

void addOptions(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("format"), tr("Output format: text (default) or json."), tr("FORMAT"), QStringLiteral("text")});
    p.addOption({QStringLiteral("preset"),
                 tr("profile: a built-in profile, %1.").arg(vib::presetNames().join(QStringLiteral(", "))), tr("NAME")});
    p.addOption({QStringLiteral("asd"), tr("profile: ASD breakpoints, FREQUENCY:ASD pairs in Hz:g²/Hz, log-log between them."),
                 tr("f:P,...")});
    p.addOption({QStringLiteral("profile"), tr("profile: a profile as JSON (the form a vibration step stores)."), tr("FILE")});
    p.addOption({QStringLiteral("band"), tr("profile: also the g-rms over LO–HI Hz (repeatable)."), tr("LO:HI")});
    p.addOption(
        {QStringLiteral("duration"), tr("profile: the section's duration for sweeps per section (90s, 30min, 5h)."), tr("D")});
    p.addOption(
        {QStringLiteral("control"), tr("profile: a control spectrum to compare, CSV of f (Hz) and ASD (g²/Hz)."), tr("FILE")});
    addScheduleOptions(p);
}

void printText(const QString &text)
{
    const QByteArray b = text.toUtf8();
    std::fwrite(b.constData(), 1, std::size_t(b.size()), stdout);
    std::fflush(stdout);
}

bool json(const QCommandLineParser &p)
{
    return choiceOption(p, QStringLiteral("format"), {"text", "json"}) == QLatin1String("json");
}

// ---- profile ------------------------------------------------------------------------------------

std::vector<vib::Profile> profilesOf(const QCommandLineParser &p)
{
    const int given =
        int(p.isSet(QStringLiteral("preset"))) + int(p.isSet(QStringLiteral("asd"))) + int(p.isSet(QStringLiteral("profile")));
    if (given > 1)
        throw Failure::usage(tr("give one of --preset, --asd and --profile"));
    if (p.isSet(QStringLiteral("asd"))) {
        QString error;
        const auto table = vib::parseBreakpoints(p.value(QStringLiteral("asd")), &error);
        if (!table)
            throw Failure::usage(tr("--asd: %1").arg(error));
        vib::Profile profile;
        profile.name = QStringLiteral("asd");
        profile.breakpoints = *table;
        const QStringList errors = vib::validate(profile);
        if (!errors.isEmpty())
            throw Failure::usage(tr("--asd: %1").arg(errors.join(QStringLiteral("; "))));
        return {profile};
    }
    if (p.isSet(QStringLiteral("profile"))) {
        const QString path = p.value(QStringLiteral("profile"));
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            throw Failure{tr("%1: %2").arg(path, f.errorString())};
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parseError);
        if (!doc.isObject())
            throw Failure{tr("%1: not a JSON object (%2)").arg(path, parseError.errorString())};
        QString error;
        const auto profile = vib::profileFromJson(doc.object(), &error);
        if (!profile)
            throw Failure{tr("%1: %2").arg(path, error.replace(QLatin1Char('\n'), QStringLiteral("; ")))};
        return {*profile};
    }
    const QString name = p.isSet(QStringLiteral("preset")) ? p.value(QStringLiteral("preset")) : QStringLiteral("paper");
    auto profiles = vib::preset(name);
    if (profiles.empty())
        throw Failure::usage(tr("--preset: '%1' is not one of %2").arg(name, vib::presetNames().join(QStringLiteral(", "))));
    return profiles;
}

std::vector<std::pair<double, double>> extraBands(const QCommandLineParser &p)
{
    std::vector<std::pair<double, double>> bands;
    for (const QString &b : p.values(QStringLiteral("band"))) {
        const QStringList parts = b.split(QLatin1Char(':'));
        bool okLo = false, okHi = false;
        const double lo = parts.size() == 2 ? parts[0].toDouble(&okLo) : 0, hi = parts.size() == 2 ? parts[1].toDouble(&okHi) : 0;
        if (!okLo || !okHi || !(lo > 0) || !(hi > lo))
            throw Failure::usage(tr("--band: '%1' is not LO:HI with 0 < LO < HI (Hz)").arg(b));
        bands.emplace_back(lo, hi);
    }
    return bands;
}

QString kindKeyword(vib::SweepFigure::Kind k)
{
    switch (k) {
    case vib::SweepFigure::Kind::Broadband: return QStringLiteral("broadband");
    case vib::SweepFigure::Kind::NarrowBand: return QStringLiteral("narrow_band");
    case vib::SweepFigure::Kind::Sine: return QStringLiteral("sine");
    }
    return {};
}

QString verdictKeyword(vib::LineCheck::Verdict v)
{
    switch (v) {
    case vib::LineCheck::Verdict::Within: return QStringLiteral("within");
    case vib::LineCheck::Verdict::Alarm: return QStringLiteral("alarm");
    case vib::LineCheck::Verdict::Abort: return QStringLiteral("abort");
    case vib::LineCheck::Verdict::Outside: return QStringLiteral("outside");
    }
    return {};
}

/// A profile's figures with the bands asked for on the command line.
struct Report
{
    vib::Profile profile;
    vib::ProfileFigures figures;
};

Report reportOf(const vib::Profile &profile, const QCommandLineParser &p)
{
    std::optional<double> duration;
    if (p.isSet(QStringLiteral("duration")))
        duration = durationOption(p, QStringLiteral("duration"));
    if (duration && !(*duration > 0))
        throw Failure::usage(tr("--duration: a section lasts longer than 0 s"));
    Report r{profile, vib::computeFigures(profile, duration)};
    for (const auto &[lo, hi] : extraBands(p))
        r.figures.bands.push_back({lo, hi, vib::bandGrms(profile, lo, hi)});
    return r;
}

QJsonObject controlJson(const vib::ControlSpectrum &c, const vib::ControlComparison &r)
{
    QJsonArray out;
    for (const auto &l : r.lines)
        if (l.verdict == vib::LineCheck::Verdict::Alarm || l.verdict == vib::LineCheck::Verdict::Abort)
            out.append(QJsonObject{{"f_hz", l.frequencyHz},
                                   {"asd_g2_per_hz", l.asd},
                                   {"deviation_db", l.deviationDb},
                                   {"verdict", verdictKeyword(l.verdict)},
                                   {"line", l.fileLine}});
    return {{"path", c.path},
            {"lines", int(c.lines.size())},
            {"f_lo_hz", r.overlapLoHz},
            {"f_hi_hz", r.overlapHiHz},
            {"grms", r.controlGrms},
            {"grms_low_limit", r.grmsLowLimit},
            {"grms_high_limit", r.grmsHighLimit},
            {"grms_within", r.grmsWithin},
            {"alarm_lines", r.alarmLines},
            {"abort_lines", r.abortLines},
            {"outside_lines", r.outsideLines},
            {"worst_db", r.worstDeviationDb},
            {"worst_f_hz", r.worstFrequencyHz},
            {"out_of_tolerance", out},
            {"notes", QJsonArray::fromStringList(r.notes)}};
}

QJsonObject reportJson(const Report &r)
{
    const auto &f = r.figures;
    QJsonArray bands, sweepTimes, sweeps, sines;
    for (const auto &b : f.bands)
        bands.append(QJsonObject{{"f_lo", b.fLoHz}, {"f_hi", b.fHiHz}, {"grms", b.grms}});
    for (const auto &s : f.sweeps) {
        sweepTimes.append(s.oneWaySeconds);
        sweeps.append(QJsonObject{{"kind", kindKeyword(s.kind)},
                                  {"f1_hz", s.f1Hz},
                                  {"f2_hz", s.f2Hz},
                                  {"rate", s.rate},
                                  {"rate_unit", s.octavesPerMinute ? QStringLiteral("oct/min") : QStringLiteral("Hz/s")},
                                  {"one_way_s", s.oneWaySeconds},
                                  {"sweeps_per_section", s.sweepsPerSection ? QJsonValue(*s.sweepsPerSection) : QJsonValue()}});
    }
    for (const auto &s : f.sines)
        sines.append(QJsonObject{{"rms_g", s.rmsG}, {"peak_displacement_m", s.peakDisplacementM}});
    return {{"profile", r.profile.name},
            {"description", r.profile.description},
            {"f_min_hz", r.profile.fMinHz()},
            {"f_max_hz", r.profile.fMaxHz()},
            {"grms", f.grms},
            {"grms_broadband", f.grmsBroadband},
            {"bands", bands},
            {"velocity_rms", f.velocityRmsMPerS},
            {"displacement_rms", f.displacementRmsM},
            {"displacement_pp_3sigma", f.displacementPeakToPeakM},
            {"sweep_times", sweepTimes},
            {"sweeps", sweeps},
            {"sines", sines},
            {"section_duration_s", f.sectionDurationS ? QJsonValue(*f.sectionDurationS) : QJsonValue()},
            {"warnings", QJsonArray::fromStringList(f.warnings)},
            {"definition", vib::toJson(r.profile)}};
}

QString row(const QString &label, const QString &value)
{
    return QStringLiteral("  %1 %2\n").arg(label.leftJustified(28), value);
}

QString hz(double f) { return formatFigure(f) + tr(" Hz"); }

QString reportText(const Report &r)
{
    const auto &f = r.figures;
    const auto &t = r.profile.tolerances;
    QString out = tr("profile %1").arg(r.profile.name);
    if (!r.profile.description.isEmpty())
        out += QStringLiteral(": ") + r.profile.description;
    out += QLatin1Char('\n');
    out += row(tr("range"),
               tr("%1–%2, %3 breakpoints").arg(hz(r.profile.fMinHz()), hz(r.profile.fMaxHz())).arg(r.profile.breakpoints.size()));
    out += row(tr("overall"), tr("%1 g rms (%2 g²)").arg(formatFigure(f.grms), formatFigure(f.grms * f.grms)));
    if (!r.profile.narrowBands.empty())
        out += row(tr("broadband alone"),
                   tr("%1 g rms (%2 g²)").arg(formatFigure(f.grmsBroadband), formatFigure(f.grmsBroadband * f.grmsBroadband)));
    for (const auto &b : f.bands)
        out += row(tr("band %1–%2").arg(hz(b.fLoHz), hz(b.fHiHz)), tr("%1 g rms").arg(formatFigure(b.grms)));
    out += row(tr("velocity"), tr("%1 m/s rms").arg(formatFigure(f.velocityRmsMPerS)));
    out +=
        row(tr("displacement"), tr("%1 mm rms, 3σ peak-to-peak %2 mm (6 × rms)")
                                    .arg(formatFigure(f.displacementRmsM * 1e3), formatFigure(f.displacementPeakToPeakM * 1e3)));
    out += row(tr("tolerances"), tr("ASD alarm ±%1 dB, abort ±%2 dB; g-rms ±%3 %")
                                     .arg(formatFigure(t.alarmDb), formatFigure(t.abortDb), formatFigure(100 * t.grmsFraction)));
    if (f.sectionDurationS)
        out += row(tr("section"),
                   tr("%1 s (%2)").arg(formatFigure(*f.sectionDurationS, 6), units::formatDuration(*f.sectionDurationS)));
    for (const auto &s : f.sweeps) {
        const QString what = s.kind == vib::SweepFigure::Kind::Broadband    ? tr("broadband sweep")
                             : s.kind == vib::SweepFigure::Kind::NarrowBand ? tr("narrow-band sweep")
                                                                            : tr("sine sweep");
        QString value =
            tr("%1 → %2 at %3: %4 s one way")
                .arg(hz(s.f1Hz), hz(s.f2Hz), formatFigure(s.rate) + (s.octavesPerMinute ? tr(" oct/min") : tr(" Hz/s")),
                     formatFigure(s.oneWaySeconds));
        if (s.sweepsPerSection)
            value += tr(", %1 per section").arg(formatFigure(*s.sweepsPerSection, 3));
        out += row(what, value);
    }
    for (std::size_t i = 0; i < f.sines.size(); ++i)
        out += row(tr("sine %1").arg(i + 1),
                   tr("%1 g rms, %2 mm peak displacement at its lowest frequency")
                       .arg(formatFigure(f.sines[i].rmsG), formatFigure(f.sines[i].peakDisplacementM * 1e3)));
    for (const QString &w : f.warnings)
        out += tr("  warning: %1\n").arg(w);
    return out;
}

QString controlText(const vib::ControlSpectrum &c, const vib::ControlComparison &r, const vib::Tolerances &t)
{
    QString out = tr("control spectrum %1: %2 lines, %3–%4\n")
                      .arg(c.path)
                      .arg(c.lines.size())
                      .arg(hz(c.lines.front().frequencyHz), hz(c.lines.back().frequencyHz));
    out +=
        row(tr("g-rms"), tr("%1 g rms over %2–%3; within %4–%5 g rms: %6")
                             .arg(formatFigure(r.controlGrms), hz(r.overlapLoHz), hz(r.overlapHiHz), formatFigure(r.grmsLowLimit),
                                  formatFigure(r.grmsHighLimit), r.grmsWithin ? tr("yes") : tr("no")));
    out += row(tr("lines beyond alarm ±%1 dB").arg(formatFigure(t.alarmDb)), QString::number(r.alarmLines));
    out += row(tr("lines beyond abort ±%1 dB").arg(formatFigure(t.abortDb)), QString::number(r.abortLines));
    if (r.outsideLines)
        out += row(tr("lines outside the profile"), QString::number(r.outsideLines));
    if (r.worstDeviationDb != 0)
        out += row(tr("worst line"), tr("%1 dB at %2").arg(QString::number(r.worstDeviationDb, 'f', 2), hz(r.worstFrequencyHz)));
    for (const auto &l : r.lines)
        if (l.verdict == vib::LineCheck::Verdict::Alarm || l.verdict == vib::LineCheck::Verdict::Abort)
            out += tr("  line %1: %2, %3 g²/Hz, %4 dB (%5)\n")
                       .arg(l.fileLine)
                       .arg(hz(l.frequencyHz), formatFigure(l.asd), QString::number(l.deviationDb, 'f', 2),
                            l.verdict == vib::LineCheck::Verdict::Abort ? tr("beyond abort") : tr("beyond alarm"));
    for (const QString &n : r.notes)
        out += tr("  note: %1\n").arg(n);
    return out;
}

int runProfile(const QCommandLineParser &p, const Messages &messages)
{
    const bool asJson = json(p);
    std::vector<vib::Profile> profiles;
    if (p.isSet(QStringLiteral("session"))) {
        std::optional<vib::Profile> toStore;
        if (p.isSet(QStringLiteral("store"))) {
            const auto given = profilesOf(p);
            if (given.size() != 1 || !(p.isSet(QStringLiteral("asd")) || p.isSet(QStringLiteral("profile")) || p.isSet(QStringLiteral("preset"))))
                throw Failure::usage(tr("--store keeps one profile: --preset paper-functional|paper-endurance, --asd or --profile"));
            toStore = given.front();
        } else if (p.isSet(QStringLiteral("asd")) || p.isSet(QStringLiteral("profile")) || p.isSet(QStringLiteral("preset"))) {
            throw Failure::usage(tr("with --session the step's profiles are shown; to change them add --store --section"));
        }
        profiles = sessionProfiles(p, messages, toStore);
    } else {
        if (p.isSet(QStringLiteral("store")))
            throw Failure::usage(tr("--store keeps a profile in a campaign's vibration step: --session ID"));
        profiles = profilesOf(p);
    }
    std::vector<Report> reports;
    for (const auto &profile : profiles)
        reports.push_back(reportOf(profile, p));
    // The governing section: the highest overall level.
    const auto governing = std::max_element(reports.begin(), reports.end(),
                                            [](const Report &a, const Report &b) { return a.figures.grms < b.figures.grms; });
    std::optional<vib::ControlSpectrum> control;
    std::optional<vib::ControlComparison> comparison;
    if (p.isSet(QStringLiteral("control"))) {
        if (reports.size() != 1)
            throw Failure::usage(tr("--control compares with one profile: choose one section (%1)")
                                     .arg(vib::presetNames().mid(0, 2).join(QStringLiteral(", "))));
        QString error;
        control = vib::readControlSpectrum(p.value(QStringLiteral("control")), &error);
        if (!control)
            throw Failure{error};
        comparison = vib::compareControl(reports.front().profile, *control);
    }
    QStringList warnings;
    for (const auto &r : reports)
        for (const QString &w : r.figures.warnings)
            warnings << (reports.size() > 1 ? r.profile.name + QStringLiteral(": ") + w : w);
    if (asJson) {
        QJsonObject o = reportJson(*governing);
        o.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(warnings));
        if (reports.size() > 1) {
            QJsonArray all;
            for (const auto &r : reports)
                all.append(reportJson(r));
            o.insert(QStringLiteral("profiles"), all);
        }
        if (comparison)
            o.insert(QStringLiteral("control"), controlJson(*control, *comparison));
        printText(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
        for (const QString &w : warnings)
            messages.say(tr("warning: %1").arg(w));
        return Ok;
    }
    QString text;
    for (const auto &r : reports)
        text += reportText(r) + QLatin1Char('\n');
    if (comparison)
        text += controlText(*control, *comparison, reports.front().profile.tolerances);
    printText(text);
    return Ok;
}

int run(const QCommandLineParser &p, Messages &messages)
{
    const QString action = p.positionalArguments().first();
    if (!kActions.contains(action))
        throw Failure::usage(tr("'%1' is not one of %2").arg(action, kActions.join(QStringLiteral(", "))));
    if (action != QLatin1String("import") && p.positionalArguments().size() > 1)
        throw Failure::usage(tr("unexpected argument '%1'").arg(p.positionalArguments().at(1)));
    messages.speakAs(QStringLiteral("vibration ") + action);
    if (action == QLatin1String("profile"))
        return runProfile(p, messages);
    if (action == QLatin1String("event"))
        return runScheduleEvent(p, messages);
    if (action == QLatin1String("import"))
        return runScheduleImport(p, messages);
    if (action == QLatin1String("status"))
        return runScheduleStatus(p, messages);
    throw Failure::usage(tr("'%1' is not one of %2").arg(action, kActions.join(QStringLiteral(", "))));
}
} // namespace

/// `imulab-cli vibration ACTION`: the vibration step's profiles, its event log and the schedule it makes.
std::unique_ptr<Command> vibrationCommand()
{
    Command::About about{QStringLiteral("vibration"),
                         tr("Vibration step: profile figures, control-spectrum checks, the schedule's event log and status"),
                         tr("profile|event|import|status [options]")};
    about.positionals = {{QStringLiteral("ACTION"), {}, tr("say what to do: %1").arg(kActions.join(QStringLiteral(", ")))},
                         {QStringLiteral("LOG"), {}, {}}}; // import's file; the action checks it is there
    return std::make_unique<Command>(std::move(about), Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
