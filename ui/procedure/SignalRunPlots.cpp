#include "procedure/SignalRunPlots.h"

#include "units/Units.h"

#include <QJsonArray>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace imulab::ui {

namespace {

constexpr double kG = units::kStandardGravity;
const char *const kAxes[] = {"x", "y", "z"};
const QColor kUnitColour(0x20, 0x20, 0x20), kFitColour(0xd0, 0x40, 0x20), kBeforeColour(0x30, 0x80, 0x30),
    kReferenceColour(0x20, 0x50, 0xc0);

QCustomPlot *makePlot(const QString &name, QWidget *parent)
{
    auto *p = new QCustomPlot(parent);
    p->setObjectName(name);
    p->setMinimumHeight(200);
    p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    p->legend->setVisible(true);
    return p;
}

/// A horizontal line at `level` across [x0, x1], in the legend as `name` (once, when `named`).
void levelLine(QCustomPlot *p, double x0, double x1, double level, const QPen &pen, const QString &name, bool named = true)
{
    auto *g = p->addGraph();
    g->setData({x0, x1}, {level, level});
    g->setPen(pen);
    g->setName(name);
    if (!named)
        g->removeFromLegend();
}

} // namespace

SignalRunPlots::SignalRunPlots(QWidget *parent)
    : QWidget(parent), m_waveform(makePlot(QStringLiteral("signalPlot"), this)),
      m_amplitude(makePlot(QStringLiteral("signalAmplitudePlot"), this))
{
    auto *column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(m_waveform, 3);
    column->addWidget(m_amplitude, 2);
}

void SignalRunPlots::clear()
{
    for (auto *p : {m_waveform, m_amplitude}) {
        p->clearGraphs();
        p->clearItems();
        p->replot();
    }
}

void SignalRunPlots::show(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const SampleBlock &b,
                          const QJsonObject &before)
{
    for (auto *p : {m_waveform, m_amplitude}) {
        p->clearGraphs();
        p->clearItems();
    }
    if (run.kind == procedure::SignalRun::Kind::Sine)
        showSine(run, f, b, before);
    else
        showSweep(run, f, before);
    showAmplitudeOverTime(run, f, b.t.empty() ? 0.0 : b.t.front(), before);
    m_waveform->replot();
    m_amplitude->replot();
}

void SignalRunPlots::showSine(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const SampleBlock &b,
                              const QJsonObject &before)
{
    // The waveform, the fitted sine and what is left, in g, over the first seconds (the paper's detail view).
    const auto &y = b.acc[std::size_t(std::clamp(run.axis, 0, 2))];
    QVector<double> t, v, fit, residual;
    const double t0 = b.t.front(), w = 2 * units::kPi * f.fit.frequencyHz;
    for (std::size_t i = 0; i < b.t.size(); ++i) {
        const double model = f.fit.amplitude * std::cos(w * (b.t[i] - t0) + f.fit.phaseRad) + f.fit.offset;
        t << b.t[i] - t0;
        v << y[i] / kG;
        fit << model / kG;
        residual << (y[i] - model) / kG * 1000;
    }
    auto *p = m_waveform;
    auto *samples = p->addGraph();
    samples->setName(tr("axis %1, samples").arg(QLatin1String(kAxes[std::clamp(run.axis, 0, 2)])));
    samples->setData(t, v, true);
    samples->setLineStyle(QCPGraph::lsNone);
    samples->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    auto *fitted = p->addGraph();
    fitted->setName(tr("fitted sine"));
    fitted->setData(t, fit, true);
    fitted->setPen(QPen(kFitColour, 1.5));
    auto *left = p->addGraph(p->xAxis, p->yAxis2);
    left->setName(tr("residual (mg, right)"));
    left->setData(t, residual, true);
    left->setPen(QPen(QColor(0x80, 0x80, 0x80)));
    p->yAxis2->setVisible(true);
    p->yAxis2->setLabel(tr("residual (mg)"));
    p->xAxis->setLabel(tr("time in the run (s)"));
    p->yAxis->setLabel(tr("acceleration (g)"));
    if (!before.isEmpty()) {
        // The envelope the unit read before the vibration, about this run's offset.
        const double a = before.value(QStringLiteral("amplitude")).toDouble() / kG, c = f.fit.offset / kG;
        const QPen pen(kBeforeColour, 1.2, Qt::DashLine);
        levelLine(p, t.front(), t.back(), c + a, pen, tr("before the vibration: ± amplitude"));
        levelLine(p, t.front(), t.back(), c - a, pen, {}, false);
    }
    p->rescaleAxes();
    p->yAxis->scaleRange(1.1, p->yAxis->range().center());
    p->xAxis->setRange(0, std::min(t.back(), std::max(2.0, 4 / f.fit.frequencyHz)));
}

void SignalRunPlots::showSweep(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const QJsonObject &before)
{
    // Amplitude against frequency, window by window, with the commanded level.
    auto *p = m_waveform;
    QVector<double> fr, amp;
    for (const auto &w : f.windows) {
        fr << w.fit.frequencyHz;
        amp << w.fit.amplitude / kG;
    }
    auto *measured = p->addGraph();
    measured->setName(tr("amplitude per 1 s window"));
    measured->setData(fr, amp);
    measured->setPen(QPen(kUnitColour));
    measured->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 6));
    levelLine(p, std::min(run.f1Hz, run.f2Hz), std::max(run.f1Hz, run.f2Hz), run.amplitude / kG, QPen(kFitColour, 1.5, Qt::DashLine),
              tr("commanded"));
    if (f.reference)
        levelLine(p, std::min(run.f1Hz, run.f2Hz), std::max(run.f1Hz, run.f2Hz), f.reference->amplitude / kG, QPen(kReferenceColour, 1.5),
                  tr("reference accelerometer (mean)"));
    if (!before.isEmpty()) {
        QVector<double> bf, ba;
        for (const auto &v : before.value(QStringLiteral("windows")).toArray()) {
            bf << v.toObject().value(QStringLiteral("frequency")).toDouble();
            ba << v.toObject().value(QStringLiteral("amplitude")).toDouble() / kG;
        }
        auto *earlier = p->addGraph();
        earlier->setName(tr("before the vibration"));
        earlier->setData(bf, ba);
        earlier->setPen(QPen(kBeforeColour));
        earlier->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, 6));
        amp += ba;
    }
    p->yAxis2->setVisible(false);
    p->xAxis->setLabel(tr("frequency (Hz)"));
    p->yAxis->setLabel(tr("amplitude (g)"));
    p->rescaleAxes();
    p->yAxis->setRange(0, 1.15 * std::max(run.amplitude / kG, amp.isEmpty() ? 0.0 : *std::max_element(amp.begin(), amp.end())));
}

void SignalRunPlots::showAmplitudeOverTime(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, double t0,
                                           const QJsonObject &before)
{
    // Each window's amplitude through the run, against the levels it is judged by (Figs. 9 and 12).
    auto *p = m_amplitude;
    QVector<double> t, amp;
    for (const auto &w : f.windows) {
        t << w.tCentre - t0;
        amp << w.fit.amplitude / kG;
    }
    if (t.isEmpty())
        return;
    auto *measured = p->addGraph();
    measured->setName(tr("unit, per window"));
    measured->setData(t, amp);
    measured->setPen(QPen(kUnitColour));
    measured->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 5));
    const double x0 = 0, x1 = std::max(t.back() + 0.5, run.durationS);
    QVector<double> levels = amp;
    levelLine(p, x0, x1, run.amplitude / kG, QPen(kFitColour, 1.5, Qt::DashLine), tr("commanded"));
    levels << run.amplitude / kG;
    if (f.reference) {
        levelLine(p, x0, x1, f.reference->amplitude / kG, QPen(kReferenceColour, 1.5), tr("reference accelerometer"));
        levels << f.reference->amplitude / kG;
    }
    if (!before.isEmpty()) {
        const double b = before.value(QStringLiteral("amplitude")).toDouble() / kG;
        levelLine(p, x0, x1, b, QPen(kBeforeColour, 1.2, Qt::DotLine), tr("before the vibration"));
        levels << b;
    }
    p->xAxis->setLabel(tr("time in the run (s)"));
    p->yAxis->setLabel(tr("amplitude (g)"));
    p->xAxis->setRange(x0, x1);
    const auto [lo, hi] = std::minmax_element(levels.begin(), levels.end());
    const double pad = std::max(0.02 * *hi, 0.15 * (*hi - *lo));
    p->yAxis->setRange(*lo - pad, *hi + pad);
}

} // namespace imulab::ui
