#include "report/PdfReport.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QCoreApplication>
#include <QFontMetricsF>
#include <QLoggingCategory>
#include <QPageLayout>
#include <QPdfWriter>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcReport, "imulab.report")

namespace imulab::report {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::report::PdfReport", s); }

constexpr int kDpi = 600;          // device units per inch: text is placed to 1/600 in
constexpr double kMarginPt = 50;   // left, right
constexpr double kTopPt = 62;      // the body starts under the running header
constexpr double kBottomPt = 56;   // and ends over the footer
constexpr double kGapPt = 7;       // between blocks
constexpr double kCellPadPt = 3;
constexpr double kPlotPxPerPt = 1.5; // a plot is laid out at 1.5 px per point and scaled onto the page
const QString kFamily = QStringLiteral("DejaVu Sans");
const QString kMonoFamily = QStringLiteral("DejaVu Sans Mono");

/// Lays the blocks out page by page; with a painter it also draws them. The first pass (no painter)
/// counts the pages so that the second can say "page n of m".
class Renderer
{
public:
    Renderer(QPdfWriter &writer, const ReportDocument &doc, QCPPainter *painter, int totalPages)
        : m_writer(writer), m_doc(doc), m_p(painter), m_total(totalPages), m_k(kDpi / 72.0)
    {
        const QSizeF page = writer.pageLayout().fullRectPoints().size();
        m_left = pt(kMarginPt);
        m_width = pt(page.width() - 2 * kMarginPt);
        m_top = pt(kTopPt);
        m_bottom = pt(page.height() - kBottomPt);
        m_pageHeight = pt(page.height());
    }

    int run()
    {
        m_y = m_top;
        decorate();
        for (const auto &b : m_doc.blocks)
            std::visit([this](const auto &x) { place(x); }, b);
        return m_page + 1;
    }

private:
    [[nodiscard]] double pt(double v) const { return v * m_k; }
    [[nodiscard]] QFont font(double size, bool bold = false, bool mono = false) const
    {
        QFont f(mono ? kMonoFamily : kFamily);
        f.setPointSizeF(size);
        f.setBold(bold);
        f.setStyleHint(mono ? QFont::Monospace : QFont::SansSerif);
        // Any letter spacing turns the shaper's ligatures off: "fi" stays two letters, so the text a
        // reader copies or searches (and pdftotext) is the text written.
        f.setLetterSpacing(QFont::AbsoluteSpacing, 0.05); // device units: 1/12000 in
        return f;
    }
    [[nodiscard]] double textHeight(const QString &text, const QFont &f, double width, int flags) const
    {
        const QFontMetricsF m(f, &m_writer);
        return m.boundingRect(QRectF(0, 0, width, 1e9), flags, text).height();
    }
    [[nodiscard]] double textWidth(const QString &text, const QFont &f) const
    {
        const QFontMetricsF m(f, &m_writer);
        double w = 0;
        for (const auto &line : text.split(QLatin1Char('\n')))
            w = std::max(w, m.horizontalAdvance(line));
        return w;
    }
    void drawText(const QRectF &r, const QString &text, const QFont &f, int flags, const QColor &c = Qt::black)
    {
        if (!m_p)
            return;
        m_p->setFont(f);
        m_p->setPen(c);
        m_p->drawText(r, flags, text);
    }

    void newPage()
    {
        ++m_page;
        if (m_p)
            m_writer.newPage();
        m_y = m_top;
        decorate();
    }
    /// Starts a new page unless `height` fits under the cursor (or the page is still empty).
    void ensure(double height)
    {
        if (m_y + height > m_bottom && m_y > m_top + 1)
            newPage();
    }
    void decorate()
    {
        if (!m_p)
            return;
        const QFont small = font(7.5);
        const double y0 = pt(30);
        drawText(QRectF(m_left, y0, m_width * 0.6, pt(12)), m_doc.title, small, Qt::AlignLeft | Qt::AlignVCenter);
        drawText(QRectF(m_left + m_width * 0.4, y0, m_width * 0.6, pt(12)), m_doc.headerRight, small, Qt::AlignRight | Qt::AlignVCenter);
        m_p->setPen(QPen(QColor(0x90, 0x90, 0x90), pt(0.5)));
        m_p->drawLine(QPointF(m_left, y0 + pt(14)), QPointF(m_left + m_width, y0 + pt(14)));
        const double y1 = m_pageHeight - pt(38);
        m_p->drawLine(QPointF(m_left, y1), QPointF(m_left + m_width, y1));
        drawText(QRectF(m_left, y1 + pt(3), m_width * 0.75, pt(12)), m_doc.footerLeft, small, Qt::AlignLeft | Qt::AlignVCenter);
        drawText(QRectF(m_left + m_width * 0.5, y1 + pt(3), m_width * 0.5, pt(12)), tr("page %1 of %2").arg(m_page + 1).arg(m_total),
                 small, Qt::AlignRight | Qt::AlignVCenter);
    }

    void place(const Heading &h)
    {
        if (h.newPage && m_y > m_top + 1)
            newPage();
        const QFont f = font(h.level == 1 ? 14 : 11, true);
        const double height = textHeight(h.text, f, m_width, Qt::TextWordWrap);
        // A heading stays with the start of what it heads (a plot row is up to 200 pt tall).
        ensure(height + pt(210));
        if (m_y > m_top + 1)
            m_y += pt(h.level == 1 ? 8 : 4);
        drawText(QRectF(m_left, m_y, m_width, height), h.text, f, Qt::TextWordWrap, QColor(0x1a, 0x3a, 0x6a));
        m_y += height + pt(h.level == 1 ? 6 : 3);
    }

    void place(const Paragraph &para)
    {
        using S = Paragraph::Style;
        const QFont f = para.style == S::Title     ? font(22, true)
                        : para.style == S::Verdict ? font(12, true)
                        : para.style == S::Small   ? font(7.5)
                        : para.style == S::Mono    ? font(7.5, false, true)
                                                   : font(9);
        const int flags = para.style == S::Mono ? Qt::TextWrapAnywhere : Qt::TextWordWrap;
        const double height = textHeight(para.text, f, m_width, flags);
        ensure(height + (para.style == S::Verdict ? pt(10) : 0));
        if (para.style == S::Verdict && m_p) {
            m_p->fillRect(QRectF(m_left, m_y, m_width, height + pt(10)), QColor(0xee, 0xf2, 0xf8));
            drawText(QRectF(m_left + pt(6), m_y + pt(5), m_width - pt(12), height), para.text, f, flags);
            m_y += height + pt(10) + pt(kGapPt);
            return;
        }
        drawText(QRectF(m_left, m_y, m_width, height), para.text, f, flags);
        m_y += height + pt(kGapPt);
    }

    /// Column widths: each column gets at least its longest word (no word runs over its cell) and
    /// at most its longest line; what room is left is shared in proportion to what each still wants.
    [[nodiscard]] std::vector<double> columnWidths(const Table &t, const QFont &body, const QFont &bold, const QFont &mono) const
    {
        static const QRegularExpression kSpace(QStringLiteral("\\s+"));
        const std::size_t n = std::size_t(t.header.size());
        const double pad = 2 * pt(kCellPadPt) + 1;
        std::vector<double> natural(n, pt(12)), least(n, pt(12));
        for (std::size_t c = 0; c < n; ++c) {
            const bool isMono = std::find(t.monoColumns.begin(), t.monoColumns.end(), int(c)) != t.monoColumns.end();
            const auto take = [&](const QString &text, const QFont &f, bool breaksAnywhere) {
                natural[c] = std::max(natural[c], textWidth(text, f) + pad);
                if (!breaksAnywhere)
                    for (const auto &word : text.split(kSpace, Qt::SkipEmptyParts))
                        least[c] = std::max(least[c], textWidth(word, f) + pad);
            };
            take(t.header[qsizetype(c)], bold, false);
            for (const auto &r : t.rows)
                if (qsizetype(c) < r.size())
                    take(r[qsizetype(c)], isMono ? mono : body, isMono && !r[qsizetype(c)].contains(QLatin1Char(' ')));
            least[c] = std::min(least[c], natural[c]);
        }
        double wanted = 0, floor = 0;
        for (std::size_t c = 0; c < n; ++c) {
            wanted += natural[c];
            floor += least[c];
        }
        std::vector<double> width(n);
        for (std::size_t c = 0; c < n; ++c) {
            if (wanted <= m_width) // everything fits: stretch to the column's width
                width[c] = natural[c] * m_width / wanted;
            else if (floor >= m_width) // not even the words fit: shrink the words' widths alike
                width[c] = least[c] * m_width / floor;
            else
                width[c] = least[c] + (natural[c] - least[c]) * (m_width - floor) / (wanted - floor);
        }
        return width;
    }

    void place(const Table &t)
    {
        const QFont body = font(7.5), bold = font(7.5, true), mono = font(7, false, true);
        const auto widths = columnWidths(t, body, bold, mono);
        const double pad = pt(kCellPadPt);
        const auto isMono = [&](int c) { return std::find(t.monoColumns.begin(), t.monoColumns.end(), c) != t.monoColumns.end(); };
        // A hash breaks anywhere; a command at its spaces, so that what a reader copies still runs.
        const auto wrap = [&](int c, const QString &cell, bool header) {
            return isMono(c) && !header && !cell.contains(QLatin1Char(' ')) ? int(Qt::TextWrapAnywhere) : int(Qt::TextWordWrap);
        };
        const auto rowHeight = [&](const QStringList &cells, bool header) {
            double h = 0;
            for (int c = 0; c < cells.size() && c < int(widths.size()); ++c) {
                const QFont &f = header ? bold : isMono(c) ? mono : body;
                h = std::max(h, textHeight(cells[c], f, widths[std::size_t(c)] - 2 * pad,
                                           wrap(c, cells[c], header)));
            }
            return h + 2 * pad;
        };
        const auto drawRow = [&](const QStringList &cells, bool header, const QColor &shade, double height) {
            if (!m_p)
                return;
            if (header)
                m_p->fillRect(QRectF(m_left, m_y, m_width, height), QColor(0xdd, 0xe4, 0xee));
            else if (shade.isValid())
                m_p->fillRect(QRectF(m_left, m_y, m_width, height), shade);
            double x = m_left;
            for (int c = 0; c < cells.size() && c < int(widths.size()); ++c) {
                const QFont &f = header ? bold : isMono(c) ? mono : body;
                // Figures right, words left (a figure starts with a digit, a sign or a dash).
                const QChar first = cells[c].isEmpty() ? QChar() : cells[c].front();
                const bool figure = t.alignFigures && !header && c > 0 && !isMono(c) &&
                                    (first.isDigit() || first == QLatin1Char('-') || first == QChar(0x2212) || first == QChar(0x2014));
                drawText(QRectF(x + pad, m_y + pad, widths[std::size_t(c)] - 2 * pad, height - 2 * pad), cells[c], f,
                         wrap(c, cells[c], header) | (figure ? Qt::AlignRight : Qt::AlignLeft) |
                             Qt::AlignTop);
                x += widths[std::size_t(c)];
            }
            m_p->setPen(QPen(QColor(0xc0, 0xc6, 0xd0), pt(0.4)));
            m_p->drawLine(QPointF(m_left, m_y + height), QPointF(m_left + m_width, m_y + height));
        };
        const double headerHeight = rowHeight(t.header, true);
        bool headerDrawn = false;
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            const double h = rowHeight(t.rows[r], false);
            // The header goes with the first row, and again at the top of each page the table runs onto.
            if (!headerDrawn || m_y + h > m_bottom) {
                if (!headerDrawn)
                    ensure(headerHeight + h);
                else
                    newPage();
                drawRow(t.header, true, QColor(), headerHeight);
                m_y += headerHeight;
                headerDrawn = true;
            }
            drawRow(t.rows[r], false, r < t.shading.size() ? t.shading[r] : QColor(), h);
            m_y += h;
        }
        m_y += pt(kGapPt + 3);
    }

    void drawPlot(const Plot &pl, const QRectF &target)
    {
        if (!m_p)
            return;
        QCustomPlot cp;
        const int w = int(std::lround(kPlotPxPerPt * target.width() / m_k)), h = int(std::lround(kPlotPxPerPt * target.height() / m_k));
        cp.resize(w, h);
        QFont tick = font(1), label = font(1), title = font(1, true);
        tick.setPixelSize(11);
        label.setPixelSize(12);
        title.setPixelSize(13);
        for (QCPAxis *a : {cp.xAxis, cp.yAxis}) {
            a->setTickLabelFont(tick);
            a->setLabelFont(label);
        }
        cp.xAxis->setLabel(pl.xLabel);
        cp.yAxis->setLabel(pl.yLabel);
        for (auto [axis, log] : {std::pair{cp.xAxis, pl.logX}, std::pair{cp.yAxis, pl.logY}})
            if (log) {
                axis->setScaleType(QCPAxis::stLogarithmic);
                axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
                axis->setNumberFormat(QStringLiteral("eb"));
                axis->setNumberPrecision(0);
            }
        cp.xAxis->grid()->setSubGridVisible(pl.logX);
        cp.yAxis->grid()->setSubGridVisible(pl.logY);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, xlo = lo, xhi = -lo;
        const auto seen = [&](double x, double y) {
            if (!std::isfinite(x) || !std::isfinite(y) || (pl.logX && x <= 0) || (pl.logY && y <= 0))
                return;
            lo = std::min(lo, y);
            hi = std::max(hi, y);
            xlo = std::min(xlo, x);
            xhi = std::max(xhi, x);
        };
        for (const auto &s : pl.series) {
            const QVector<double> x(s.x.begin(), s.x.end());
            if (!s.lo.empty() && s.lo.size() == s.y.size() && s.hi.size() == s.y.size()) {
                QCPGraph *upper = cp.addGraph(), *lower = cp.addGraph();
                upper->setData(x, QVector<double>(s.hi.begin(), s.hi.end()), true);
                lower->setData(x, QVector<double>(s.lo.begin(), s.lo.end()), true);
                for (QCPGraph *g : {upper, lower}) {
                    g->setPen(Qt::NoPen);
                    g->removeFromLegend();
                }
                QColor band = s.colour;
                band.setAlpha(45);
                lower->setBrush(band);
                lower->setChannelFillGraph(upper);
                for (std::size_t i = 0; i < s.x.size(); ++i) {
                    seen(s.x[i], s.lo[i]);
                    seen(s.x[i], s.hi[i]);
                }
            }
            if (s.bandOnly && !s.lo.empty()) { // a min/max envelope: its edges are the data, there is no line
                QCPGraph *upper = cp.graph(cp.graphCount() - 2), *lower = cp.graph(cp.graphCount() - 1);
                upper->setPen(QPen(s.colour, 1.0));
                lower->setPen(QPen(s.colour, 1.0));
                upper->setName(s.name);
                upper->addToLegend();
                continue;
            }
            QCPGraph *g = cp.addGraph();
            g->setName(s.name);
            g->setData(x, QVector<double>(s.y.begin(), s.y.end()), true);
            QPen pen(s.colour, 1.6);
            if (s.dashed)
                pen.setStyle(Qt::DashLine);
            g->setPen(pen);
            for (std::size_t i = 0; i < s.x.size(); ++i)
                seen(s.x[i], s.y[i]);
        }
        for (const auto &span : pl.spans) {
            auto *r = new QCPItemRect(&cp);
            r->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
            r->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
            r->topLeft->setCoords(span.from, 0);
            r->bottomRight->setCoords(span.to, 1);
            QColor c = span.colour;
            c.setAlpha(40);
            r->setBrush(c);
            r->setPen(Qt::NoPen);
            r->setLayer(QStringLiteral("background"));
        }
        // Log axes span whole decades: the labels are then the decades alone.
        const auto decades = [](double a, double b) {
            const double l = std::pow(10.0, std::floor(std::log10(a))), u = std::pow(10.0, std::ceil(std::log10(b)));
            return QCPRange(l, u > l ? u : l * 10);
        };
        if (std::isfinite(lo)) {
            if (pl.logY)
                cp.yAxis->setRange(decades(lo, hi));
            else
                cp.yAxis->setRange(lo - 0.05 * (hi - lo + 1e-300), hi + 0.05 * (hi - lo + 1e-300));
            cp.xAxis->setRange(xlo, xhi);
        }
        if (!pl.title.isEmpty()) {
            cp.plotLayout()->insertRow(0);
            cp.plotLayout()->addElement(0, 0, new QCPTextElement(&cp, pl.title, title));
        }
        if (pl.series.size() > 1) {
            cp.legend->setVisible(true);
            cp.legend->setFont(tick);
            cp.legend->setMargins(QMargins(5, 2, 12, 2)); // the page's glyphs run a little wider than the screen's
            // Under the plot in one row, where it never covers a curve.
            cp.axisRect()->insetLayout()->take(cp.legend);
            const int row = cp.plotLayout()->rowCount();
            cp.plotLayout()->addElement(row, 0, cp.legend);
            cp.plotLayout()->setRowStretchFactor(row, 0.001);
            cp.legend->setWrap(pl.series.size() > 2 ? 2 : 0);
            cp.legend->setFillOrder(QCPLegend::foColumnsFirst);
            cp.legend->setBorderPen(Qt::NoPen);
        }
        m_p->save();
        m_p->translate(target.topLeft());
        m_p->scale(target.width() / w, target.height() / h);
        m_p->setMode(QCPPainter::pmVectorized);
        m_p->setMode(QCPPainter::pmNonCosmetic);
        cp.toPainter(m_p, w, h);
        m_p->restore();
    }

    void place(const Plot &pl)
    {
        const double h = pt(pl.heightPt);
        ensure(h);
        drawPlot(pl, QRectF(m_left, m_y, m_width, h));
        m_y += h + pt(kGapPt);
    }

    void place(const PlotRow &row)
    {
        if (row.plots.empty())
            return;
        double h = 0;
        for (const auto &pl : row.plots)
            h = std::max(h, pt(pl.heightPt));
        ensure(h);
        const double gap = pt(8), w = (m_width - gap * double(row.plots.size() - 1)) / double(row.plots.size());
        for (std::size_t i = 0; i < row.plots.size(); ++i)
            drawPlot(row.plots[i], QRectF(m_left + double(i) * (w + gap), m_y, w, h));
        m_y += h + pt(kGapPt);
    }

    void place(const Signature &s)
    {
        const double h = pt(92);
        ensure(h);
        const double gap = pt(12), w = (m_width - gap * double(std::max<qsizetype>(1, s.roles.size()) - 1)) / double(std::max<qsizetype>(1, s.roles.size()));
        for (int i = 0; i < s.roles.size(); ++i) {
            const QRectF box(m_left + i * (w + gap), m_y, w, h);
            if (m_p) {
                m_p->setPen(QPen(QColor(0x60, 0x60, 0x60), pt(0.6)));
                m_p->setBrush(Qt::NoBrush);
                m_p->drawRect(box);
            }
            drawText(box.adjusted(pt(6), pt(5), -pt(6), 0), s.roles[i], font(9, true), Qt::AlignLeft | Qt::AlignTop);
            const QStringList lines{tr("Name:"), tr("Date:"), tr("Signature:")};
            for (int k = 0; k < lines.size(); ++k)
                drawText(QRectF(box.left() + pt(6), box.top() + pt(24 + 22 * k), w - pt(12), pt(12)), lines[k], font(8),
                         Qt::AlignLeft | Qt::AlignVCenter);
        }
        m_y += h + pt(kGapPt);
    }

    QPdfWriter &m_writer;
    const ReportDocument &m_doc;
    QCPPainter *m_p;
    int m_total;
    double m_k;
    double m_left = 0, m_width = 0, m_top = 0, m_bottom = 0, m_pageHeight = 0;
    double m_y = 0;
    int m_page = 0;
};

void setUp(QPdfWriter &w, const ReportDocument &doc, Paper paper)
{
    w.setResolution(kDpi);
    w.setPageSize(QPageSize(paper == Paper::Letter ? QPageSize::Letter : QPageSize::A4));
    w.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Point);
    w.setTitle(doc.title);
    w.setCreator(QStringLiteral("IMU Reliability Lab"));
}

} // namespace

std::optional<Paper> parsePaper(const QString &name)
{
    if (name.compare(QLatin1String("a4"), Qt::CaseInsensitive) == 0)
        return Paper::A4;
    if (name.compare(QLatin1String("letter"), Qt::CaseInsensitive) == 0)
        return Paper::Letter;
    return std::nullopt;
}

std::optional<PdfOutput> renderPdf(const ReportDocument &doc, Paper paper, QString *error)
{
    PdfOutput out;
    // Pass 1 counts the pages on a writer that is never painted on; pass 2 draws.
    {
        QBuffer scratch;
        scratch.open(QIODevice::WriteOnly);
        QPdfWriter measure(&scratch);
        setUp(measure, doc, paper);
        out.pages = Renderer(measure, doc, nullptr, 0).run();
    }
    QBuffer buffer(&out.pdf);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        setUp(writer, doc, paper);
        QCPPainter painter;
        if (!painter.begin(&writer)) {
            if (error)
                *error = tr("cannot start drawing the PDF");
            return std::nullopt;
        }
        painter.setRenderHint(QPainter::Antialiasing);
        const int drawn = Renderer(writer, doc, &painter, out.pages).run();
        painter.end();
        if (drawn != out.pages) { // "page n of m" would be wrong on every page
            qCWarning(lcReport) << "page count changed between passes:" << out.pages << "then" << drawn;
            if (error)
                *error = tr("the layout came out at %1 pages, then %2: no report").arg(out.pages).arg(drawn);
            return std::nullopt;
        }
    }
    return out;
}

} // namespace imulab::report
