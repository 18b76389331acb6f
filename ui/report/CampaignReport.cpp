#include "report/CampaignReport.h"

#include "analysis/allan/AllanJson.h"
#include "analysis/vibration/ProfileFigures.h"
#include "imulab/version.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignTemplate.h"
#include "procedure/vibration/StepProfiles.h"
#include "procedure/vibration/Tracker.h"
#include "report/AnalysisReport.h"
#include "report/ComparisonTables.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"
#include "units/Duration.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QHash>
#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <map>

namespace imulab::report {

namespace {

using store::ResultKind;
using store::StepKind;

QString tr(const char *s, const char *c = nullptr, int n = -1)
{
    return QCoreApplication::translate("imulab::report::CampaignReport", s, c, n);
}

const QColor kBefore(0x1f, 0x5f, 0xbf), kAfter(0xc8, 0x3a, 0x1e);

/// "2026-12-22T14:27:14.430Z" → "2026-12-22 14:27:14 UTC"; "—" when empty.
QString when(const QString &iso)
{
    if (iso.isEmpty())
        return QStringLiteral("—");
    return iso.left(19).replace(QLatin1Char('T'), QLatin1Char(' ')) + QStringLiteral(" UTC");
}

QString fixed(double v, int decimals) { return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("—"); }
QString fixed(const QJsonValue &v, double scale, int decimals)
{
    return v.isDouble() ? fixed(v.toDouble() * scale, decimals) : QStringLiteral("—");
}
QString g4(double v) { return std::isfinite(v) ? QString::number(v, 'g', 4) : QStringLiteral("—"); }

/// What the report reads of the campaign, once.
struct Campaign
{
    const store::Connection &db;
    procedure::Campaign campaign;
    store::Unit unit;
    QString databasePath;
    mutable QStringList errors; ///< what could not be read: the report is then refused, never wrong

    [[nodiscard]] std::vector<store::Result> results(int position) const
    {
        QString e;
        auto r = campaign.results(position, &e);
        if (!e.isEmpty())
            errors << e;
        return r;
    }
    [[nodiscard]] std::vector<store::Recording> recordings(int position) const
    {
        QString e;
        auto r = campaign.recordings(position, &e);
        if (!e.isEmpty())
            errors << e;
        return r;
    }
    /// A result's (first) input recording; a read error is kept in `errors`.
    [[nodiscard]] std::optional<store::Recording> inputRecording(const store::Result &r) const
    {
        if (r.inputs.empty())
            return std::nullopt;
        QString e;
        auto rec = store::RecordingRepository(db, store::defaultActor()).byId(r.inputs.front().recordingId, &e);
        if (!rec && !e.isEmpty())
            errors << e;
        return rec;
    }

    [[nodiscard]] const store::Step *stepOf(StepKind kind) const
    {
        for (const auto &s : campaign.steps())
            if (s.kind == kind)
                return &s;
        return nullptr;
    }
    [[nodiscard]] std::optional<store::Result> result(StepKind kind, ResultKind r) const
    {
        const auto *s = stepOf(kind);
        return s ? campaign.currentResult(s->position, r) : std::nullopt;
    }
    /// "Six-position test, before (step 1) is pending" and the like, for a part that has nothing.
    [[nodiscard]] QString missing(StepKind kind) const
    {
        const auto *s = stepOf(kind);
        if (!s)
            return tr("Missing: this campaign has no step “%1”.").arg(procedure::stepTitle(kind));
        const QString status = store::keyword(s->status);
        return s->reason.isEmpty() ? tr("Missing: step %1, %2, is %3; it stored no result.").arg(s->position).arg(procedure::stepTitle(kind), status)
                                   : tr("Missing: step %1, %2, is %3 (%4); it stored no result.")
                                         .arg(s->position)
                                         .arg(procedure::stepTitle(kind), status, s->reason);
    }
};

QJsonArray arrayAt(const QJsonObject &o, const char *key) { return o.value(QLatin1String(key)).toArray(); }

void titlePage(ReportDocument &doc, const Campaign &c, const std::optional<store::Result> &comparison, const CampaignReportOptions &o)
{
    const auto &s = c.campaign.session();
    doc.paragraph(tr("Reliability report"), Paragraph::Style::Title);
    doc.paragraph(tr("Qualification of a MEMS inertial measurement unit for vibrating environments: static characterisation, "
                     "vibration after MIL-STD-810E and the same characterisation again (De Pasquale & Somà, 2010)."));
    Table t = provenanceTable();
    const auto range = [](const std::optional<double> &v, double unit, const QString &name, const QString &si) {
        return v ? tr("±%1 %2 (±%3 %4)").arg(g4(*v / unit), name, g4(*v), si) : QStringLiteral("—");
    };
    QSet<QString> operators;
    if (!s.operatorName.isEmpty())
        operators.insert(s.operatorName);
    for (const auto &step : s.steps)
        if (!step.operatorName.isEmpty())
            operators.insert(step.operatorName);
    QStringList ops = operators.values();
    ops.sort();
    QSet<QString> versions;
    for (const auto &step : s.steps)
        for (const auto &r : c.results(step.position))
            versions.insert(r.softwareVersion);
    QStringList vs = versions.values();
    vs.sort();
    const QString dash = QStringLiteral("—");
    t.add({tr("Unit serial"), c.unit.serial});
    t.add({tr("Model"), c.unit.model.isEmpty() ? dash : c.unit.model});
    t.add({tr("Manufacturer"), c.unit.manufacturer.isEmpty() ? dash : c.unit.manufacturer});
    t.add({tr("Accelerometer range"), range(c.unit.accelRange, units::kStandardGravity, tr("g"), tr("m/s²"))});
    t.add({tr("Gyroscope range"), range(c.unit.gyroRange, units::kDegreePerSecond, tr("°/s"), tr("rad/s"))});
    t.add({tr("Lab"), o.lab.isEmpty() ? dash : o.lab});
    t.add({tr("Bench"), o.bench.isEmpty() ? dash : o.bench});
    t.add({tr("Operators"), ops.isEmpty() ? dash : ops.join(QStringLiteral(", "))});
    t.add({tr("Campaign"), tr("session %1, template “%2”, procedure %3").arg(s.id).arg(s.templateName.isEmpty() ? dash : s.templateName, s.procedure)});
    t.add({tr("Status"), tr("%1 (%2)").arg(store::keyword(s.status), c.campaign.summary())});
    t.add({tr("Started"), when(s.startedAt)});
    t.add({tr("Ended"), when(s.endedAt)});
    t.add({tr("Results computed with"), vs.isEmpty() ? dash : vs.join(QStringLiteral(", "))});
    t.add({tr("Report made with"), QStringLiteral("imulab %1").arg(QLatin1String(kVersion))});
    t.add({tr("Report made"), tr("%1 by %2").arg(o.madeAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'")), o.preparedBy)});
    t.add({tr("Lab database"), c.databasePath});
    doc.table(t);
    if (comparison)
        doc.paragraph(tr("Verdict: %1").arg(comparison->coefficients.value(QStringLiteral("verdict")).toString()), Paragraph::Style::Verdict);
    else
        doc.paragraph(tr("Verdict: none. %1").arg(c.missing(StepKind::Comparison)), Paragraph::Style::Verdict);
    doc.blocks.emplace_back(Signature{{tr("Prepared by"), tr("Reviewed by")}});
}

void procedureSummary(ReportDocument &doc, const Campaign &c)
{
    doc.heading(tr("1  Procedure"), 1, true);
    Table t;
    t.header = {tr("#"), tr("Step"), tr("Status"), tr("Start"), tr("End"), tr("Duration"), tr("Operator"), tr("Reason")};
    for (const auto &s : c.campaign.steps()) {
        const QDateTime a = QDateTime::fromString(s.startedAt, Qt::ISODateWithMs), b = QDateTime::fromString(s.endedAt, Qt::ISODateWithMs);
        const QString duration = a.isValid() && b.isValid() ? units::formatDuration(double(a.msecsTo(b)) / 1000.0) : QStringLiteral("—");
        t.add({QString::number(s.position), procedure::stepTitle(s.kind), store::keyword(s.status), when(s.startedAt), when(s.endedAt), duration,
               s.operatorName.isEmpty() ? QStringLiteral("—") : s.operatorName, s.reason},
              s.status == store::StepStatus::Done ? QColor() : outcomeColour(QString()));
    }
    doc.table(t);
    const auto &notes = c.campaign.session().notes;
    if (!notes.isEmpty())
        doc.paragraph(tr("Notes: %1").arg(notes));
}

/// One six-position result: biases, scale factors, the matrix and angles, gyro biases, the read-back.
void calibrationTables(ReportDocument &doc, const store::Result &r)
{
    const QJsonObject &k = r.coefficients;
    const double mg = 1 / units::kMilliG;
    Table axes;
    axes.header = {tr("Axis"), tr("Bias (mg)"), tr("± 1σ (mg)"), tr("Scale factor S (%)"), tr("Misalignment (°)"), tr("Gyro bias (°/h)")};
    for (int i = 0; i < 3; ++i)
        axes.add({QString(QLatin1Char("xyz"[i])), fixed(arrayAt(k, "bias").at(i), mg, 3), fixed(arrayAt(k, "sigma_bias").at(i), mg, 3),
                  fixed(arrayAt(k, "scale_factor").at(i), 100, 3), fixed(arrayAt(k, "misalignment_deg").at(i), 1, 4),
                  fixed(arrayAt(k, "gyro_bias").at(i), 180 / M_PI * 3600, 2)});
    doc.table(axes);
    Table m;
    m.header = {tr("M (sensitivity matrix)"), tr("x"), tr("y"), tr("z"), tr("1σ x"), tr("1σ y"), tr("1σ z")};
    for (int i = 0; i < 3; ++i) {
        QStringList row{QString(QLatin1Char("xyz"[i]))};
        for (int j = 0; j < 3; ++j)
            row << fixed(arrayAt(k, "M").at(i).toArray().at(j), 1, 6);
        for (int j = 0; j < 3; ++j)
            row << fixed(arrayAt(k, "sigma_M").at(i).toArray().at(j), 1, 6);
        m.add(row);
    }
    doc.table(m);
    Table positions;
    positions.header = {tr("Position"), tr("Samples"), tr("Tilt (°)"), tr("Mean a (m/s²)"), tr("Read-back error (m/s²)")};
    const QJsonObject readBack = k.value(QStringLiteral("read_back")).toObject();
    for (const auto &v : arrayAt(k, "positions")) {
        const QJsonObject p = v.toObject();
        QStringList mean;
        for (int j = 0; j < 3; ++j)
            mean << fixed(p.value(QStringLiteral("mean")).toArray().at(j), 1, 4);
        const QString label = p.value(QStringLiteral("label")).toString();
        positions.add({label, QString::number(p.value(QStringLiteral("n")).toInteger()), fixed(p.value(QStringLiteral("tilt_deg")), 1, 3),
                       mean.join(QStringLiteral(", ")), g4(readBack.value(label).toDouble(NAN))});
    }
    doc.table(positions);
    doc.paragraph(tr("Non-orthogonality xy, xz, yz: %1 °. Residual of the fit: %2 m/s². Local g used: %3 m/s². Result %4, %5, by %6, "
                     "imulab %7.")
                      .arg(QStringList{fixed(arrayAt(k, "non_orthogonality_deg").at(0), 1, 4), fixed(arrayAt(k, "non_orthogonality_deg").at(1), 1, 4),
                                       fixed(arrayAt(k, "non_orthogonality_deg").at(2), 1, 4)}
                               .join(QStringLiteral(", ")))
                      .arg(g4(k.value(QStringLiteral("residual")).toDouble(NAN)))
                      .arg(fixed(k.value(QStringLiteral("g")), 1, 5))
                      .arg(r.id)
                      .arg(when(r.createdAt), r.createdBy, r.softwareVersion),
                  Paragraph::Style::Small);
}

void staticCalibration(ReportDocument &doc, const Campaign &c, const std::optional<ComparisonTables> &tables)
{
    doc.heading(tr("2  Static calibration (six positions)"), 1, true);
    for (const auto &[kind, name] : {std::pair{StepKind::SixPosition, tr("Before the vibration")}, std::pair{StepKind::SixPositionAfter, tr("After the vibration")}}) {
        doc.heading(name, 2);
        if (const auto r = c.result(kind, ResultKind::Calibration))
            calibrationTables(doc, *r);
        else
            doc.paragraph(c.missing(kind));
    }
    doc.heading(tr("Before and after (the paper's Table 6)"), 2);
    if (!tables) {
        doc.paragraph(c.missing(StepKind::Comparison));
        return;
    }
    doc.table(tables->calibration);
    doc.table(tables->matrix);
    doc.paragraph(tables->gravity);
}

void allanSection(ReportDocument &doc, const Campaign &c, const std::optional<ComparisonTables> &tables)
{
    doc.heading(tr("3  Allan deviation"), 1, true);
    std::map<QString, std::vector<std::pair<allan::AllanCurve, QColor>>> byChannel;
    QStringList order;
    for (const auto &[kind, colour, phase] : {std::tuple{StepKind::StaticAllan, kBefore, tr("before")}, std::tuple{StepKind::StaticAllanAfter, kAfter, tr("after")}}) {
        const auto r = c.result(kind, ResultKind::Allan);
        if (!r) {
            doc.paragraph(c.missing(kind));
            continue;
        }
        for (const auto &v : arrayAt(r->coefficients, "curves")) {
            allan::AllanCurve curve = allan::curveFromJson(v.toObject());
            curve.label = tr("%1 %2").arg(curve.channel, phase);
            if (!order.contains(curve.channel))
                order << curve.channel;
            byChannel[curve.channel].push_back({std::move(curve), colour});
        }
    }
    if (!order.isEmpty())
        doc.paragraph(tr("Overlapping Allan deviation with its confidence band, before (blue) and after (red) the vibration; the shaded "
                         "span of each curve is its region below c·σ_min (the paper's bias-instability region)."),
                      Paragraph::Style::Small);
    // Accelerometer and gyroscope of one axis side by side.
    for (const char axis : {'x', 'y', 'z'}) {
        std::vector<Plot> row;
        for (const QString &channel : {QStringLiteral("acc_%1").arg(axis), QStringLiteral("gyro_%1").arg(axis)})
            if (byChannel.count(channel))
                row.push_back(allanPlot(channel, byChannel[channel]));
        if (!row.empty())
            doc.plots(std::move(row));
    }
    if (!tables) {
        doc.paragraph(c.missing(StepKind::Comparison));
        return;
    }
    doc.heading(tr("Bias-instability region and IEEE 952 coefficients"), 2);
    doc.table(tables->allan);
    doc.table(tables->coefficients);
}

Plot asdPlot(const vibration::Profile &p)
{
    Plot plot;
    plot.title = p.name;
    plot.xLabel = tr("frequency (Hz)");
    plot.yLabel = tr("ASD (g²/Hz)");
    plot.logX = plot.logY = true;
    plot.heightPt = 170;
    PlotSeries s;
    s.name = tr("envelope");
    s.colour = kBefore;
    const double lo = p.fMinHz(), hi = p.fMaxHz();
    for (int i = 0; i <= 400 && lo > 0 && hi > lo; ++i) {
        const double f = std::clamp(lo * std::pow(hi / lo, i / 400.0), lo, hi);
        s.x.push_back(f);
        s.y.push_back(vibration::envelopeAsdAt(p, f));
    }
    plot.series.push_back(std::move(s));
    return plot;
}

void vibrationSection(ReportDocument &doc, const Campaign &c)
{
    doc.heading(tr("4  Vibration"), 1, true);
    const store::Step *step = c.stepOf(StepKind::Vibration);
    if (!step) {
        doc.paragraph(c.missing(StepKind::Vibration));
        return;
    }
    QString why;
    // The profiles as the step holds them, with the figures they imply.
    Table figures;
    figures.header = {tr("Sections"), tr("Profile"), tr("Band (Hz)"), tr("g rms"), tr("g rms, background"), tr("Velocity rms (m/s)"),
                      tr("Displacement p-p (mm)")};
    std::vector<Plot> asd;
    for (const auto &[kind, name] : {std::pair{procedure::vibration::SectionKind::Functional1, tr("functional")},
                                     std::pair{procedure::vibration::SectionKind::Endurance, tr("endurance")}}) {
        const auto p = procedure::vibration::sectionProfile(step->parameters, kind, &why);
        if (!p) {
            doc.paragraph(tr("The profile of the %1 sections cannot be read from the step: %2").arg(name, why));
            continue;
        }
        const auto f = vibration::computeFigures(*p);
        figures.add({name, p->name, tr("%1–%2").arg(vibration::formatFigure(p->fMinHz()), vibration::formatFigure(p->fMaxHz())),
                     vibration::formatFigure(f.grms), vibration::formatFigure(f.grmsBroadband), vibration::formatFigure(f.velocityRmsMPerS),
                     vibration::formatFigure(f.displacementPeakToPeakM * 1000)});
        asd.push_back(asdPlot(*p));
    }
    doc.table(figures);
    if (!asd.empty())
        doc.plots(std::move(asd));
    const auto tracker = procedure::vibration::Tracker::open(c.db, step->id, step->parameters, store::defaultActor(), &why);
    if (!tracker) {
        doc.paragraph(tr("The vibration log cannot be read: %1").arg(why));
        return;
    }
    const QDateTime end = QDateTime::fromString(step->endedAt, Qt::ISODateWithMs);
    const QDateTime asOf = end.isValid() ? end : QDateTime::currentDateTimeUtc();
    const auto state = tracker->state(asOf);
    doc.heading(tr("Sections: planned and credited"), 2);
    if (!end.isValid())
        doc.paragraph(tr("The step has not ended: the credited time is as of %1 UTC, when this report was made.")
                          .arg(asOf.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))));
    Table sections;
    sections.header = {tr("Axis"), tr("Section"), tr("Profile"), tr("Planned"), tr("Credited"), tr("Runs"), tr("Interruptions"), tr("Status")};
    for (const auto &s : state.sections)
        sections.add({procedure::vibration::axisName(s.section.axis), procedure::vibration::sectionName(s.section.kind), s.section.profile,
                      units::formatDuration(s.section.plannedSeconds), units::formatDuration(s.creditedSeconds), QString::number(s.runs),
                      QString::number(s.interruptions), procedure::vibration::sectionStatusName(s.status)},
                     s.status == procedure::vibration::SectionStatus::Complete ? QColor() : outcomeColour(QString()));
    sections.add({tr("all"), QString(), QString(), units::formatDuration(state.plannedSeconds), units::formatDuration(state.creditedSeconds),
                  QString(), QString(), state.stopped ? tr("stopped") : QString()},
                 summaryColour());
    doc.table(sections);
    for (const auto &w : state.warnings)
        doc.paragraph(tr("Warning: %1").arg(w));
    doc.heading(tr("The shaker's log"), 2);
    Table events;
    events.header = {tr("Time"), tr("Axis"), tr("Section"), tr("Event"), tr("Classification"), tr("Level (dB)"), tr("Text"), tr("Operator")};
    using procedure::vibration::EventType;
    for (const auto &e : tracker->events()) {
        QStringList kind;
        if (e.type == EventType::Abort)
            kind << (procedure::vibration::isOvertest(e) ? tr("overtest: needs a decision") : tr("undertest: resumes"));
        if (e.reason != procedure::vibration::Reason::None)
            kind << procedure::vibration::reasonName(e.reason);
        const QString text = e.corrects ? tr("%1 (corrects event %2)").arg(e.text).arg(*e.corrects).trimmed() : e.text;
        const bool notable = e.type != EventType::Start && e.type != EventType::Complete;
        events.add({e.utc.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'")), procedure::vibration::axisName(e.axis),
                    procedure::vibration::sectionName(e.section), procedure::vibration::eventTypeName(e.type), kind.join(QStringLiteral("; ")),
                    e.levelDb ? fixed(*e.levelDb, 1) : QString(), text, e.operatorName},
                   notable ? outcomeColour(QString()) : QColor());
    }
    if (events.empty())
        doc.paragraph(tr("No shaker event was logged."));
    doc.table(events);
}

/// A sine run's first three cycles as recorded (its axis, in g) and the fit stored with its result:
/// R·cos(2πf·(t − t₀) + θ) + C, t₀ the recording's first sample (the fit's own clock, SineFit.h).
/// Empty, or why the waveform could not be drawn.
QString addWaveform(Plot &p, const Campaign &c, const store::Result &r, const std::optional<store::Recording> &rec, const QColor &colour)
{
    const QJsonObject &k = r.coefficients;
    const double f = k.value(QStringLiteral("frequency")).toDouble(), g = units::kStandardGravity;
    const int axis = QStringLiteral("xyz").indexOf(k.value(QStringLiteral("axis")).toString());
    if (f <= 0 || axis < 0)
        return tr("result %1 holds no fitted frequency or axis").arg(r.id);
    if (!rec || !rec->tFirst)
        return tr("result %1: its recording cannot be read").arg(r.id);
    QString why;
    const double t0 = *rec->tFirst, t1 = t0 + 3 / f;
    const auto samples = store::readRecording(c.db, rec->id, &why, nullptr, valueChannelBit(axis) | kTimeChannel, nullptr, t0, t1);
    if (!samples || samples->t.empty())
        return tr("recording %1: %2").arg(rec->id).arg(why.isEmpty() ? tr("no samples in its first cycles") : why);
    const double R = k.value(QStringLiteral("amplitude")).toDouble(), theta = k.value(QStringLiteral("phase")).toDouble(),
                 C = k.value(QStringLiteral("offset")).toDouble();
    PlotSeries data, fit;
    const bool before = colour == kBefore;
    data.name = before ? tr("recorded before") : tr("recorded after");
    fit.name = before ? tr("fit before") : tr("fit after");
    data.colour = colour.lighter(150);
    fit.colour = colour;
    fit.dashed = true;
    for (std::size_t i = 0; i < samples->t.size(); ++i) {
        data.x.push_back(samples->t[i] - t0);
        data.y.push_back(samples->acc[std::size_t(axis)][i] / g);
    }
    for (int i = 0; i <= 300; ++i) {
        const double t = (t1 - t0) * i / 300.0;
        fit.x.push_back(t);
        fit.y.push_back((R * std::cos(2 * M_PI * f * t + theta) + C) / g);
    }
    p.series.push_back(std::move(data));
    p.series.push_back(std::move(fit));
    return {};
}

void signalSection(ReportDocument &doc, const Campaign &c, const std::optional<ComparisonTables> &tables)
{
    doc.heading(tr("5  Signal tests"), 1, true);
    const double g = units::kStandardGravity;
    std::map<QString, std::vector<std::pair<store::Result, QColor>>> byRun;
    QStringList order;
    for (const auto &[kind, colour, phase] : {std::tuple{StepKind::SignalTests, kBefore, tr("Before the vibration")},
                                              std::tuple{StepKind::SignalTestsAfter, kAfter, tr("After the vibration")}}) {
        doc.heading(phase, 2);
        const store::Step *step = c.stepOf(kind);
        const std::vector<store::Result> runs = step ? c.campaign.currentResults(step->position, ResultKind::SignalTest) : std::vector<store::Result>{};
        if (runs.empty()) {
            doc.paragraph(c.missing(kind));
            continue;
        }
        Table t;
        t.header = {tr("Run"), tr("Amplitude (g)"), tr("vs commanded (%)"), tr("Frequency (Hz)"), tr("THD (%)"), tr("SINAD (dB)"), tr("CV (%)"),
                    tr("vs reference (%)"), tr("Delay (ms)"), tr("Result")};
        for (const auto &r : runs) {
            const QJsonObject &k = r.coefficients;
            const QJsonObject ref = k.value(QStringLiteral("reference")).toObject();
            const QString name = k.value(QStringLiteral("name")).toString();
            t.add({name, fixed(k.value(QStringLiteral("amplitude")), 1 / g, 5), fixed(k.value(QStringLiteral("amplitude_error_percent")), 1, 2),
                   fixed(k.value(QStringLiteral("frequency")), 1, 4), fixed(k.value(QStringLiteral("thd")), 100, 3),
                   fixed(k.value(QStringLiteral("sinad_db")), 1, 1), fixed(k.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv")), 100, 4),
                   fixed(ref.value(QStringLiteral("amplitude_error_percent")), 1, 2), fixed(ref.value(QStringLiteral("delay_s")), 1000, 2),
                   QString::number(r.id)});
            if (!order.contains(name))
                order << name;
            byRun[name].push_back({r, colour});
        }
        doc.table(t);
    }
    // Per run, before and after: a sine's first cycles with its stored fit beside its amplitude over
    // time; a sweep's amplitude against frequency.
    if (!order.isEmpty())
        doc.heading(tr("The runs, before (blue) and after (red)"), 2);
    for (const auto &name : order) {
        Plot amplitude;
        amplitude.title = name;
        amplitude.heightPt = 150;
        amplitude.yLabel = tr("amplitude (g)");
        Plot wave;
        wave.title = tr("%1: the first cycles and the fit").arg(name);
        wave.heightPt = 150;
        wave.xLabel = tr("time from the run's first sample (s)");
        wave.yLabel = tr("acceleration (g)");
        bool sine = false;
        QStringList problems;
        for (const auto &[r, colour] : byRun[name]) {
            const QJsonObject &k = r.coefficients;
            const bool sweep = k.value(QStringLiteral("kind")).toString() != QLatin1String("sine");
            sine = sine || !sweep;
            amplitude.xLabel = sweep ? tr("frequency (Hz)") : tr("time from the run's first sample (s)");
            // A window's time is on the recording's clock (a device's may start anywhere).
            const std::optional<store::Recording> rec = sweep ? std::nullopt : c.inputRecording(r);
            const double t0 = rec && rec->tFirst ? *rec->tFirst : 0.0;
            PlotSeries s;
            s.name = colour == kBefore ? tr("before") : tr("after");
            s.colour = colour;
            for (const auto &w : arrayAt(k, "windows")) {
                const QJsonObject o = w.toObject();
                s.x.push_back(sweep ? o.value(QStringLiteral("frequency")).toDouble() : o.value(QStringLiteral("t")).toDouble() - t0);
                s.y.push_back(o.value(QStringLiteral("amplitude")).toDouble() / g);
            }
            amplitude.series.push_back(std::move(s));
            if (!sweep)
                if (const QString why = addWaveform(wave, c, r, rec, colour); !why.isEmpty())
                    problems << why;
        }
        if (sine)
            doc.plots({wave, amplitude});
        else
            doc.plots({amplitude});
        for (const auto &why : problems)
            doc.paragraph(tr("No waveform: %1").arg(why), Paragraph::Style::Small);
    }
    if (tables && !tables->signal.empty()) {
        doc.heading(tr("Before and after"), 2);
        doc.table(tables->signal);
    }
}

void verdictSection(ReportDocument &doc, const Campaign &c, const std::optional<store::Result> &comparison,
                    const std::optional<ComparisonTables> &tables)
{
    doc.heading(tr("6  Verdict"), 1, true);
    if (!comparison || !tables) {
        doc.paragraph(c.missing(StepKind::Comparison));
        return;
    }
    doc.paragraph(comparison->coefficients.value(QStringLiteral("verdict")).toString(), Paragraph::Style::Verdict);
    doc.table(tables->criteria);
    Table used;
    used.header = {tr("Criterion setting"), tr("Value"), tr("Unit")};
    used.alignFigures = false;
    const QHash<QString, QString> unit{{QStringLiteral("region_factor"), tr("× σ_min")},
                                       {QStringLiteral("bias_spread_ratio"), tr("× (after/before)")},
                                       {QStringLiteral("scale_spread_ratio"), tr("× (after/before)")},
                                       {QStringLiteral("static_precision"), tr("m/s²")},
                                       {QStringLiteral("region_change"), tr("fraction of the width before")},
                                       {QStringLiteral("region_sigmas"), tr("σ")},
                                       {QStringLiteral("coefficient_sigmas"), tr("σ")},
                                       {QStringLiteral("signal_amplitude_change"), tr("fraction of the amplitude before")},
                                       {QStringLiteral("signal_thd"), tr("fraction")}};
    const QJsonObject criteria = comparison->coefficients.value(QStringLiteral("criteria_used")).toObject();
    for (auto it = criteria.begin(); it != criteria.end(); ++it)
        used.add({it.key(), QString::number(it.value().toDouble(), 'g', 10), unit.value(it.key())});
    doc.table(used);
    doc.paragraph(comparison->coefficients.value(QStringLiteral("method")).toString(), Paragraph::Style::Small);
}

QString compact(const QJsonObject &o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); }

void evidence(ReportDocument &doc, const Campaign &c)
{
    doc.heading(tr("Appendix: evidence"), 1, true);
    doc.paragraph(tr("Every recording and result this report shows, as stored. A recording's content hash is the SHA-256 over its "
                     "chunks' SHA-256 digests; a result's inputs hash is the SHA-256 over its inputs' content hashes. "
                     "`imulab-cli db check` verifies every recording's chunks against their digests and its content hash; a result's inputs "
                     "hash follows from the content hashes listed here."),
                  Paragraph::Style::Small);
    Table recordings, hashes;
    recordings.header = {tr("Recording"), tr("Step"), tr("Source"), tr("Rate (Hz)"), tr("Samples"), tr("Gaps"), tr("Missing samples"), tr("Start"),
                         tr("End"), tr("Status")};
    hashes.header = {tr("Recording"), tr("SHA-256 content hash")};
    hashes.monoColumns = {1};
    Table results, inputs, parameters, commands;
    results.header = {tr("Result"), tr("Kind"), tr("Step"), tr("Computed"), tr("By"), tr("Software"), tr("Supersedes")};
    inputs.header = {tr("Result"), tr("SHA-256 inputs hash")};
    inputs.monoColumns = {1};
    parameters.header = {tr("Result"), tr("Parameters (JSON, SI)")};
    parameters.monoColumns = {1};
    commands.header = {tr("Number"), tr("imulab-cli command that gives it again")};
    commands.monoColumns = {1};
    // Quoted for a shell when the path needs it (spaces, quotes).
    static const QRegularExpression kPlain(QStringLiteral("^[A-Za-z0-9_./:+,-]+$"));
    const QString db = kPlain.match(c.databasePath).hasMatch() ? c.databasePath
                                                               : QStringLiteral("'%1'").arg(QString(c.databasePath).replace(QLatin1Char('\''), QStringLiteral("'\\''")));
    commands.add({tr("every hash"), QStringLiteral("imulab-cli db check --db %1").arg(db)});
    for (const auto &step : c.campaign.steps()) {
        for (const auto &r : c.recordings(step.position)) {
            QString source = store::keyword(r.sourceKind);
            if (r.source.contains(QStringLiteral("preset")))
                source += QStringLiteral(" %1").arg(r.source.value(QStringLiteral("preset")).toString());
            if (r.source.contains(QStringLiteral("reference_for")))
                source += tr(" (reference)");
            recordings.add({QString::number(r.id), QString::number(step.position), source, g4(r.sampleRate), QString::number(r.sampleCount),
                            QString::number(r.counters.gaps), QString::number(r.counters.missingSamples), when(r.startedAt), when(r.endedAt),
                            store::keyword(r.status)});
            hashes.add({QString::number(r.id), r.contentHash.isEmpty() ? tr("none (not complete)") : r.contentHash});
            commands.add({tr("recording %1, raw samples").arg(r.id), QStringLiteral("imulab-cli export --db %1 --recording %2 -o rec-%2.csv").arg(db).arg(r.id)});
        }
        for (const auto &r : c.results(step.position)) {
            results.add({QString::number(r.id), store::keyword(r.kind), QString::number(step.position), when(r.createdAt), r.createdBy, r.softwareVersion,
                         r.supersedes ? QString::number(*r.supersedes) : QString()});
            inputs.add({QString::number(r.id), r.inputsHash});
            parameters.add({QString::number(r.id), compact(r.parameters)});
            const qint64 input = r.inputs.empty() ? 0 : r.inputs.front().recordingId;
            QString cmd;
            switch (r.kind) {
            case ResultKind::Calibration: {
                // The g the result used (it came from the bench's latitude and height), and the latitude for the gyros.
                const double lat = r.parameters.value(QStringLiteral("latitude_rad")).toDouble(NAN) * 180 / M_PI;
                cmd = QStringLiteral("imulab-cli calibrate --db %1 --recording %2").arg(db).arg(input);
                if (r.parameters.value(QStringLiteral("g")).isDouble())
                    cmd += QStringLiteral(" --g %1").arg(r.parameters.value(QStringLiteral("g")).toDouble(), 0, 'g', 12);
                if (std::isfinite(lat))
                    cmd += QStringLiteral(" --latitude %1").arg(lat, 0, 'g', 10);
                break;
            }
            case ResultKind::Allan:
                cmd = !r.parameters.value(QStringLiteral("t0")).isNull() || !r.parameters.value(QStringLiteral("t1")).isNull() ||
                              r.parameters.contains(QStringLiteral("joined_recordings")) || r.inputs.size() > 1
                          ? tr("— (a span, or recordings joined: open result %1 in the Allan view)").arg(r.id)
                          : QStringLiteral("imulab-cli allan --db %1 --recording %2 --estimators oadev --taus 20 --ci --fit --format json")
                                .arg(db)
                                .arg(input);
                break;
            case ResultKind::SignalTest: {
                // The run's own fit: 4-parameter with windows of whole cycles (≥ 1 s, ≥ 5 cycles), or the
                // sweep's law from its estimated start, in 1 s windows overlapping by half.
                const QJsonObject run = r.parameters.value(QStringLiteral("run")).toObject();
                cmd = QStringLiteral("imulab-cli sinefit --db %1 --recording %2 --column acc_%3").arg(db).arg(input).arg(run.value(QStringLiteral("axis")).toString());
                if (run.value(QStringLiteral("kind")).toString() == QLatin1String("sine")) {
                    const double f = run.value(QStringLiteral("frequency_hz")).toDouble();
                    cmd += QStringLiteral(" --model 4 --freq %1 --window %2").arg(f).arg(std::max(1.0, 5 / f), 0, 'g', 6);
                } else {
                    const double f1 = run.value(QStringLiteral("f1_hz")).toDouble(), f2 = run.value(QStringLiteral("f2_hz")).toDouble();
                    const double rate = run.value(QStringLiteral("rate_hz_per_s")).toDouble() * (f2 >= f1 ? 1 : -1);
                    cmd += QStringLiteral(" --model chirp --f0 %1 --rate %2 --start auto --f1 %3 --window 1 --overlap 0.5").arg(f1).arg(rate).arg(f2);
                }
                break;
            }
            case ResultKind::Comparison:
                cmd = QStringLiteral("imulab-cli compare --db %1 --session %2 --format json").arg(db).arg(c.campaign.session().id);
                break;
            }
            commands.add({tr("result %1 (%2)").arg(r.id).arg(store::keyword(r.kind)), cmd});
        }
    }
    commands.add({tr("this report"), QStringLiteral("imulab-cli report --db %1 --session %2 -o report.pdf").arg(db).arg(c.campaign.session().id)});
    doc.heading(tr("Recordings"), 2);
    if (recordings.empty())
        doc.paragraph(tr("No recording is linked to this campaign."));
    doc.table(recordings);
    doc.table(hashes);
    doc.heading(tr("Results"), 2);
    if (results.empty())
        doc.paragraph(tr("No result is stored for this campaign."));
    doc.table(results);
    doc.table(inputs);
    doc.table(parameters);
    doc.heading(tr("How to reproduce each number"), 2);
    doc.table(commands);
}

} // namespace

std::optional<ReportDocument> campaignReport(const store::Connection &db, qint64 sessionId, const CampaignReportOptions &options, QString *error)
{
    auto campaign = procedure::Campaign::open(db, sessionId, options.preparedBy, error);
    if (!campaign)
        return std::nullopt;
    QString why;
    const auto unit = store::UnitRepository(db, options.preparedBy).bySerial(campaign->unitSerial(), &why);
    if (!unit) {
        if (error)
            *error = why.isEmpty() ? tr("campaign %1: its unit cannot be read").arg(sessionId) : why;
        return std::nullopt;
    }
    const Campaign c{db, std::move(*campaign), *unit, QFileInfo(db.path()).absoluteFilePath(), {}};
    const auto comparison = c.result(StepKind::Comparison, ResultKind::Comparison);
    std::optional<ComparisonTables> tables;
    if (comparison)
        tables = comparisonTables(comparison->coefficients);

    // What the campaign holds is read once here: a database error refuses the report rather than
    // printing "missing" where data is.
    if (!c.campaign.steps().empty()) {
        (void)c.results(c.campaign.steps().front().position);
        (void)c.recordings(c.campaign.steps().front().position);
    }
    ReportDocument doc;
    doc.title = tr("Reliability report · unit %1").arg(c.unit.serial);
    doc.headerRight = tr("campaign %1 · %2").arg(sessionId).arg(c.unit.model.isEmpty() ? c.unit.serial : c.unit.model);
    doc.footerLeft = tr("IMU Reliability Lab %1 · made %2 by %3")
                         .arg(QLatin1String(kVersion), options.madeAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")), options.preparedBy);
    titlePage(doc, c, comparison, options);
    procedureSummary(doc, c);
    staticCalibration(doc, c, tables);
    allanSection(doc, c, tables);
    vibrationSection(doc, c);
    signalSection(doc, c, tables);
    verdictSection(doc, c, comparison, tables);
    evidence(doc, c);
    if (!c.errors.isEmpty()) {
        if (error)
            *error = tr("campaign %1 cannot be read whole: %2").arg(sessionId).arg(c.errors.join(QStringLiteral("; ")));
        return std::nullopt;
    }
    return doc;
}

} // namespace imulab::report
