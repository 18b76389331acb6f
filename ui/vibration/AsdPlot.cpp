#include "vibration/AsdPlot.h"

#include "Theme.h"
#include "analysis/vibration/Asd.h"
#include "analysis/vibration/ProfileFigures.h"

#include <qcustomplot.h>

#include <QFileInfo>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imulab::ui {

namespace {

const QColor kProfile(0x1f, 0x77, 0xb4), kAlarm(0xff, 0x7f, 0x0e), kAbort(0xd6, 0x27, 0x28), kControl(0x2c, 0xa0, 0x2c);

void logAxis(QCPAxis *axis)
{
    axis->setScaleType(QCPAxis::stLogarithmic);
    QSharedPointer<QCPAxisTickerLog> ticker(new QCPAxisTickerLog);
    axis->setTicker(ticker);
    axis->setNumberFormat(QStringLiteral("gb"));
    axis->setNumberPrecision(3);
    axis->grid()->setSubGridVisible(true);
}

/// A curve in the order given (QCPCurve keeps it, so the vertical steps of the plateaus stay steps).
QCPCurve *addCurve(QCustomPlot *plot, const QVector<double> &x, const QVector<double> &y, const QPen &pen, const QString &name)
{
    auto *c = new QCPCurve(plot->xAxis, plot->yAxis);
    c->setData(x, y);
    c->setPen(pen);
    c->setName(name);
    if (name.isEmpty())
        c->removeFromLegend();
    return c;
}

} // namespace

AsdPlot::AsdPlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    logAxis(m_plot->xAxis);
    logAxis(m_plot->yAxis);
    // Frequencies as plain numbers (100, 1000), not 10³ beside 100.
    m_plot->xAxis->setNumberFormat(QStringLiteral("f"));
    m_plot->xAxis->setNumberPrecision(0);
    m_plot->xAxis->setLabel(tr("frequency f [Hz]"));
    m_plot->yAxis->setLabel(tr("acceleration spectral density [g²/Hz]"));
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setMinimumSize(480, 320);
    Theme::instance().style(m_plot);
    connect(&Theme::instance(), &Theme::changed, this, [this] { Theme::instance().style(m_plot); });
}

void AsdPlot::setProfile(const vibration::Profile &profile)
{
    m_profile = profile;
    rebuild();
}

void AsdPlot::setControl(const std::optional<vibration::ControlSpectrum> &control)
{
    m_control = control;
    rebuild();
}

void AsdPlot::outline(const vibration::Profile &p, double factor, bool lower, QVector<double> &f, QVector<double> &asd)
{
    f.clear();
    asd.clear();
    auto bands = p.narrowBands;
    std::sort(bands.begin(), bands.end(), [](const auto &a, const auto &b) { return a.fLoHz < b.fLoHz; });
    // Every frequency where the outline bends or steps; inside a band only its edges.
    std::vector<double> at;
    for (const auto &b : p.breakpoints)
        at.push_back(b.frequencyHz);
    for (const auto &b : bands)
        at.insert(at.end(), {b.fLoHz, b.fHiHz});
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    auto inside = [&](double x) {
        for (const auto &b : bands)
            if (x > b.fLoHz && x < b.fHiHz)
                return &b;
        return static_cast<const vibration::NarrowBand *>(nullptr);
    };
    for (double x : at) {
        if (inside(x))
            continue; // a background breakpoint under a plateau
        const double background = vibration::asdAt(p.breakpoints, x);
        const vibration::NarrowBand *starts = nullptr, *ends = nullptr;
        for (const auto &b : bands) {
            if (b.fLoHz == x)
                starts = &b;
            if (b.fHiHz == x)
                ends = &b;
        }
        auto level = [&](double band) { return (lower ? std::min(background, band) : std::max(background, band)) * factor; };
        if (ends) {
            f << x;
            asd << level(ends->asd);
        }
        if (!ends || !starts) {
            f << x;
            asd << background * factor;
        }
        if (starts) {
            f << x;
            asd << level(starts->asd);
        }
    }
}

void AsdPlot::rebuild()
{
    m_plot->clearPlottables();
    m_plot->clearItems();
    m_comparison.reset();
    if (!m_profile || m_profile->breakpoints.size() < 2) {
        m_plot->replot();
        return;
    }
    const vibration::Profile &p = *m_profile;
    const auto figures = vibration::computeFigures(p);
    double ymin = 1e300, ymax = 0;
    auto track = [&](const QVector<double> &v) {
        for (double y : v)
            if (y > 0) {
                ymin = std::min(ymin, y);
                ymax = std::max(ymax, y);
            }
    };

    // The sweep ranges first, under everything.
    for (const auto &b : p.narrowBands) {
        auto *rect = new QCPItemRect(m_plot);
        rect->setObjectName(QStringLiteral("sweep-range"));
        rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
        rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
        rect->topLeft->setCoords(b.fLoHz, 0);
        rect->bottomRight->setCoords(b.fHiHz, 1);
        QColor fill = kProfile;
        fill.setAlpha(30);
        rect->setBrush(fill);
        rect->setPen(Qt::NoPen);
        rect->setSelectable(false);
        auto *text = new QCPItemText(m_plot);
        text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(std::sqrt(b.fLoHz * b.fHiHz), 0.02);
        text->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        text->setText(tr("%1–%2 Hz\n%3 Hz/s")
                          .arg(vibration::formatFigure(b.fLoHz), vibration::formatFigure(b.fHiHz),
                               vibration::formatFigure(b.sweepRateHzPerS)));
        text->setColor(kProfile.darker(130));
        text->setClipToAxisRect(true);
    }

    QVector<double> f, asd;
    const auto &t = p.tolerances;
    const struct
    {
        double db;
        QColor color;
        Qt::PenStyle style;
        QString name;
    } limits[] = {{t.abortDb, kAbort, Qt::DashLine, tr("abort ±%1 dB").arg(vibration::formatFigure(t.abortDb))},
                  {t.alarmDb, kAlarm, Qt::DashLine, tr("alarm ±%1 dB").arg(vibration::formatFigure(t.alarmDb))}};
    for (const auto &l : limits) {
        const double k = std::pow(10.0, l.db / 10.0);
        outline(p, k, false, f, asd);
        track(asd);
        addCurve(m_plot, f, asd, QPen(l.color, 1.2, l.style), l.name);
        outline(p, 1 / k, true, f, asd);
        track(asd);
        addCurve(m_plot, f, asd, QPen(l.color, 1.2, l.style), QString());
    }
    outline(p, 1.0, false, f, asd);
    addCurve(m_plot, f, asd, QPen(kProfile, 2.2),
             tr("%1: %2 g rms").arg(p.name.isEmpty() ? tr("profile") : p.name, vibration::formatFigure(figures.grms)));
    if (!p.narrowBands.empty()) {
        // The background under the plateaus: what the control shows where a swept band is not.
        outline(p, 1.0, true, f, asd);
        addCurve(m_plot, f, asd, QPen(kProfile, 1, Qt::DotLine), QString());
    }

    double xmin = p.fMinHz(), xmax = p.fMaxHz();
    if (m_control && !m_control->lines.empty()) {
        m_comparison = vibration::compareControl(p, *m_control);
        QVector<double> cf, ca, alarmF, alarmA, abortF, abortA;
        for (const auto &l : m_comparison->lines) {
            cf << l.frequencyHz;
            ca << l.asd;
            if (l.verdict == vibration::LineCheck::Verdict::Alarm) {
                alarmF << l.frequencyHz;
                alarmA << l.asd;
            } else if (l.verdict == vibration::LineCheck::Verdict::Abort) {
                abortF << l.frequencyHz;
                abortA << l.asd;
            }
        }
        track(ca);
        xmin = std::min(xmin, cf.front());
        xmax = std::max(xmax, cf.back());
        QCPGraph *g = m_plot->addGraph();
        g->setData(cf, ca, true);
        g->setPen(QPen(kControl, 1.2));
        g->setName(tr("control: %1 g rms%2")
                       .arg(vibration::formatFigure(m_comparison->controlGrms),
                            m_comparison->grmsWithin
                                ? QString()
                                : tr(" (outside ±%1 %)").arg(vibration::formatFigure(100 * t.grmsFraction))));
        const struct
        {
            QVector<double> &x, &y;
            QColor color;
            QString name;
        } marks[] = {{alarmF, alarmA, kAlarm, tr("beyond alarm: %n line(s)", nullptr, int(alarmF.size()))},
                     {abortF, abortA, kAbort, tr("beyond abort: %n line(s)", nullptr, int(abortF.size()))}};
        for (const auto &m : marks) {
            if (m.x.isEmpty())
                continue;
            QCPGraph *mg = m_plot->addGraph();
            mg->setData(m.x, m.y, true);
            mg->setLineStyle(QCPGraph::lsNone);
            mg->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, m.color, m.color, 6));
            mg->setName(m.name);
        }
    }
    m_plot->xAxis->setRange(xmin / 1.25, xmax * 1.25);
    // A decade and more of room below the lowest line: the legend sits there, clear of the data.
    m_plot->yAxis->setRange(ymin / 20, ymax * 3);
    m_plot->replot();
}

bool AsdPlot::exportTo(const QString &path, QString *error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool ok = false;
    if (suffix == QLatin1String("pdf"))
        ok = m_plot->savePdf(path, 960, 640, QCP::epNoCosmetic, QStringLiteral("IMU Reliability Lab"),
                             tr("Vibration profile ASD"));
    else if (suffix == QLatin1String("png"))
        ok = m_plot->savePng(path, 960, 640, 2.0);
    else if (error)
        *error = tr("unknown plot format '%1': use .png or .pdf").arg(suffix);
    if (!ok && error && error->isEmpty())
        *error = tr("could not write %1").arg(path);
    return ok;
}

} // namespace imulab::ui
