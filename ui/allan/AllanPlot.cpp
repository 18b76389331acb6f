#include "allan/AllanPlot.h"

#include "Theme.h"

#include <qcustomplot.h>

#include <QFileInfo>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imulab::ui {

QColor curveColor(int i)
{
    static const QColor palette[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                     QColor(0xff, 0x7f, 0x0e), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                     QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
    return palette[i % 8];
}

namespace {

void logAxis(QCPAxis *axis)
{
    axis->setScaleType(QCPAxis::stLogarithmic);
    QSharedPointer<QCPAxisTickerLog> ticker(new QCPAxisTickerLog);
    axis->setTicker(ticker);
    axis->setNumberFormat(QStringLiteral("eb"));
    axis->setNumberPrecision(0);
    axis->grid()->setSubGridVisible(true);
}

} // namespace

QString deviationAxisTitle(allan::Quantity q)
{
    switch (q) {
    case allan::Quantity::Acceleration: return AllanPlot::tr("Allan deviation σ(τ) [m/s²]");
    case allan::Quantity::AngularRate: return AllanPlot::tr("Allan deviation σ(τ) [rad/s]");
    case allan::Quantity::Other: break;
    }
    return AllanPlot::tr("Allan deviation σ(τ) [input unit]");
}

AllanPlot::AllanPlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    logAxis(m_plot->xAxis);
    logAxis(m_plot->yAxis);
    m_plot->xAxis->setLabel(tr("averaging time τ [s]"));
    m_plot->yAxis->setLabel(deviationAxisTitle(allan::Quantity::Other));
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setMinimumSize(480, 320);
    Theme::instance().style(m_plot);
    connect(&Theme::instance(), &Theme::changed, this, [this] { Theme::instance().style(m_plot); });
}

void AllanPlot::setCurves(const QVector<allan::AllanCurve> &curves)
{
    m_curves = curves;
    if (m_highlight >= int(m_curves.size()))
        m_highlight = 0;
    rebuild();
}

void AllanPlot::setHighlighted(int index)
{
    if (index == m_highlight)
        return;
    m_highlight = index;
    rebuild();
}

void AllanPlot::rebuild()
{
    m_plot->clearGraphs();
    m_plot->clearItems();
    if (m_curves.isEmpty()) {
        m_plot->replot();
        return;
    }
    m_plot->yAxis->setLabel(deviationAxisTitle(m_curves.front().quantity));
    double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
    for (int i = 0; i < m_curves.size(); ++i) {
        const allan::AllanCurve &c = m_curves[i];
        const QColor color = curveColor(i);
        QVector<double> tau, dev, lo, hi;
        for (const auto &r : c.rows) {
            if (!(r.dev > 0))
                continue;
            tau << r.tau;
            dev << r.dev;
            lo << (r.lo > 0 ? r.lo : r.dev);
            hi << (r.hi > 0 ? r.hi : r.dev);
            xmin = std::min(xmin, r.tau);
            xmax = std::max(xmax, r.tau);
            ymin = std::min(ymin, lo.back());
            ymax = std::max(ymax, hi.back());
        }
        // Confidence band: the area between the interval bounds, drawn first.
        QCPGraph *gLo = m_plot->addGraph();
        gLo->setData(tau, lo, true);
        gLo->setPen(Qt::NoPen);
        gLo->removeFromLegend();
        QCPGraph *gHi = m_plot->addGraph();
        gHi->setData(tau, hi, true);
        gHi->setPen(Qt::NoPen);
        QColor band = color;
        band.setAlpha(45);
        gHi->setBrush(band);
        gHi->setChannelFillGraph(gLo);
        gHi->removeFromLegend();

        QCPGraph *g = m_plot->addGraph();
        g->setData(tau, dev, true);
        g->setPen(QPen(color, 2));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, color, 4));
        g->setName(c.label);

        if (c.region) {
            // Every curve's level over its region; the shaded band for the highlighted curve only, so
            // that six overlaid curves do not blur into one wash.
            if (i == m_highlight) {
                auto *rect = new QCPItemRect(m_plot);
                rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->topLeft->setCoords(c.region->tauLo, 0);
                rect->bottomRight->setCoords(c.region->tauHi, 1);
                QColor fill = color;
                fill.setAlpha(28);
                rect->setBrush(fill);
                rect->setPen(QPen(color, 1, Qt::DotLine));
                rect->setSelectable(false);
            }
            QCPGraph *level = m_plot->addGraph();
            level->setData(QVector<double>{c.region->tauLo, c.region->tauHi}, QVector<double>{c.region->level, c.region->level});
            level->setPen(QPen(color, i == m_highlight ? 1.5 : 1, Qt::DashLine));
            level->removeFromLegend();
        }
    }
    const double xlo = xmin / 1.5, xhi = xmax * 1.5, ylo = ymin / 2, yhi = ymax * 2;

    // Slope guides through the highlighted curve's minimum, one decade either side, labelled at the
    // end with more room, inside the axes.
    const allan::AllanCurve &first = m_curves[std::clamp(m_highlight, 0, int(m_curves.size()) - 1)];
    if (first.fit && first.fit->sigmaMin > 0) {
        const double t0 = first.fit->tauMin, s0 = first.fit->sigmaMin;
        const double ta = std::max(t0 / 10, xlo), tb = std::min(t0 * 10, xhi);
        const bool labelLeft = t0 / ta > tb / t0;
        const struct { double slope; const char *label; } guides[] = {{-1, "−1"}, {-0.5, "−½"}, {0, "0"}, {0.5, "+½"}, {1, "+1"}};
        for (const auto &gd : guides) {
            const auto at = [&](double t) { return s0 * std::pow(t / t0, gd.slope); };
            QCPGraph *g = m_plot->addGraph();
            g->setData(QVector<double>{ta, tb}, QVector<double>{at(ta), at(tb)});
            g->setPen(QPen(QColor(128, 128, 128), 1, Qt::DashDotLine));
            g->removeFromLegend();
            // Walk in from the chosen end until the label's point is inside the y range.
            double t = labelLeft ? ta * 1.15 : tb / 1.15;
            for (int k = 0; k < 40 && (at(t) > yhi / 1.2 || at(t) < ylo * 1.2); ++k)
                t = labelLeft ? t * 1.15 : t / 1.15;
            auto *text = new QCPItemText(m_plot);
            text->position->setCoords(t, at(t));
            text->setText(QString::fromUtf8(gd.label));
            text->setColor(QColor(110, 110, 110));
            text->setPositionAlignment((labelLeft ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignBottom);
            text->setClipToAxisRect(true);
        }
    }
    m_plot->xAxis->setRange(xlo, xhi);
    m_plot->yAxis->setRange(ylo, yhi);
    m_plot->replot();
}

bool AllanPlot::exportTo(const QString &path, QString *error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool ok = false;
    if (suffix == QLatin1String("pdf"))
        ok = m_plot->savePdf(path, 960, 640, QCP::epNoCosmetic, QStringLiteral("IMU Reliability Lab"), tr("Allan deviation"));
    else if (suffix == QLatin1String("png"))
        ok = m_plot->savePng(path, 960, 640, 2.0);
    else if (error)
        *error = tr("unknown plot format '%1': use .png or .pdf").arg(suffix);
    if (!ok && error && error->isEmpty())
        *error = tr("could not write %1").arg(path);
    return ok;
}

} // namespace imulab::ui
