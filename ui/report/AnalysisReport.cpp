#include "report/AnalysisReport.h"

#include "imulab/version.h"
#include "platform/OutputFile.h"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QTableWidget>

namespace imulab::report {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::report::AnalysisReport", s); }
} // namespace

Table provenanceTable()
{
    Table t;
    t.header = {tr("Item"), tr("Value")};
    t.alignFigures = false;
    return t;
}

ReportDocument analysisDocument(const AnalysisReport &r)
{
    ReportDocument doc;
    doc.title = r.title;
    doc.headerRight = r.subject;
    doc.footerLeft = tr("IMU Reliability Lab %1 · made %2")
                         .arg(QLatin1String(kVersion), QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));
    doc.heading(r.title);
    doc.paragraph(r.subject);
    for (const auto &p : r.plots)
        doc.plot(p);
    for (const auto &t : r.tables)
        doc.table(t);
    for (const auto &n : r.notes)
        doc.paragraph(n, Paragraph::Style::Small);
    doc.heading(tr("Parameters and provenance"), 2);
    doc.table(r.provenance);
    return doc;
}

bool writeAnalysisReport(const AnalysisReport &r, Paper paper, const QString &path, QString *error)
{
    const auto pdf = renderPdf(analysisDocument(r), paper, error);
    return pdf && platform::OutputFile::writeAll(path, pdf->pdf, error);
}

Table tableFromWidget(const QTableWidget *t)
{
    Table out;
    for (int c = 0; c < t->columnCount(); ++c)
        out.header << (t->horizontalHeaderItem(c) ? t->horizontalHeaderItem(c)->text() : QString());
    for (int r = 0; r < t->rowCount(); ++r) {
        QStringList cells;
        QColor shade;
        for (int c = 0; c < t->columnCount(); ++c) {
            const QTableWidgetItem *item = t->item(r, c);
            cells << (item ? item->text() : QString());
            if (item && item->background().style() != Qt::NoBrush)
                shade = item->background().color();
        }
        out.add(cells, shade);
    }
    return out;
}

Plot plotFromCustomPlot(const QCustomPlot *cp, const QString &title)
{
    Plot p;
    p.title = title;
    p.xLabel = cp->xAxis->label();
    p.yLabel = cp->yAxis->label();
    p.logX = cp->xAxis->scaleType() == QCPAxis::stLogarithmic;
    p.logY = cp->yAxis->scaleType() == QCPAxis::stLogarithmic;
    p.heightPt = 200;
    QSet<const QCPGraph *> lower;
    for (int i = 0; i < cp->graphCount(); ++i)
        if (const QCPGraph *partner = cp->graph(i)->channelFillGraph())
            lower.insert(partner);
    for (int i = 0; i < cp->graphCount(); ++i) {
        const QCPGraph *g = cp->graph(i);
        if (!g->visible() || g->data()->isEmpty() || lower.contains(g) || g->valueAxis() != cp->yAxis)
            continue;
        PlotSeries s;
        s.name = g->name();
        s.colour = g->pen().color();
        s.colour.setAlpha(255);
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
            s.x.push_back(it->key);
            s.y.push_back(it->value);
        }
        if (const QCPGraph *partner = g->channelFillGraph(); partner && partner->data()->size() == g->data()->size()) {
            s.hi = s.y;
            for (auto it = partner->data()->constBegin(); it != partner->data()->constEnd(); ++it)
                s.lo.push_back(it->value);
            s.bandOnly = true; // a min/max envelope: its edges are the data
            for (std::size_t k = 0; k < s.y.size(); ++k)
                s.y[k] = 0.5 * (s.hi[k] + s.lo[k]); // only for the axis range
        }
        p.series.push_back(std::move(s));
    }
    return p;
}

Plot allanPlot(const QString &title, const std::vector<std::pair<allan::AllanCurve, QColor>> &curves)
{
    Plot p;
    p.title = title;
    p.xLabel = tr("τ (s)");
    p.yLabel = !curves.empty() && curves.front().first.quantity == allan::Quantity::AngularRate ? tr("σ(τ) (rad/s)")
               : !curves.empty() && curves.front().first.quantity == allan::Quantity::Acceleration ? tr("σ(τ) (m/s²)")
                                                                                                   : tr("σ(τ)");
    p.logX = p.logY = true;
    p.heightPt = 190;
    for (const auto &[curve, colour] : curves) {
        PlotSeries s;
        s.name = curve.label;
        s.colour = colour;
        for (const auto &row : curve.rows) {
            s.x.push_back(row.tau);
            s.y.push_back(row.dev);
            s.lo.push_back(row.lo > 0 ? row.lo : row.dev);
            s.hi.push_back(row.hi > 0 ? row.hi : row.dev);
        }
        p.series.push_back(std::move(s));
        if (curve.region)
            p.spans.push_back({curve.region->tauLo, curve.region->tauHi, colour});
    }
    return p;
}

} // namespace imulab::report
