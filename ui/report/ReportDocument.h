#pragma once

#include <QColor>
#include <QString>
#include <QStringList>

#include <variant>
#include <vector>

namespace imulab::report {

/// What a report says, before it is laid out on pages: headings, text, tables and plots in reading
/// order. The builders (campaign, single analyses) fill it from stored results; PdfReport draws it.

struct Heading
{
    QString text;
    int level = 1; ///< 1 a section (a new page when `newPage`), 2 a subsection
    bool newPage = false;
};

struct Paragraph
{
    QString text;
    enum class Style { Body, Small, Mono, Title, Verdict } style = Style::Body;
};

/// A table; rows that do not fit on a page continue on the next one under the header again.
struct Table
{
    QStringList header;
    std::vector<QStringList> rows;
    /// Per row (optional): a background, e.g. a criterion's outcome or a summary row.
    std::vector<QColor> shading;
    /// Columns shown in the monospaced face (hashes, commands): never wrapped inside a word.
    std::vector<int> monoColumns;
    /// Figures right-aligned in their cells (off for a list of items and values).
    bool alignFigures = true;
    void add(QStringList row, QColor shade = QColor())
    {
        rows.push_back(std::move(row));
        shading.resize(rows.size() - 1);
        shading.push_back(shade);
    }
    [[nodiscard]] bool empty() const { return rows.empty(); }
};

struct PlotSeries
{
    QString name;
    QColor colour;
    std::vector<double> x, y;
    std::vector<double> lo, hi; ///< a confidence band, when not empty (same size as y)
    bool dashed = false;
    bool bandOnly = false; ///< a min/max envelope: the band's edges are drawn, y is not
};

/// A 2-D plot drawn as vectors: lines, bands and shaded x spans (the Allan region).
struct Plot
{
    QString title, xLabel, yLabel;
    bool logX = false, logY = false;
    std::vector<PlotSeries> series;
    struct Span
    {
        double from = 0, to = 0;
        QColor colour;
    };
    std::vector<Span> spans;
    double heightPt = 210; ///< on the page; the width is the text column's
};

/// Two plots side by side (before and after, two axes).
struct PlotRow
{
    std::vector<Plot> plots;
};

/// Lines to sign: one box per role ("Prepared by", "Reviewed by") with name, date and signature.
struct Signature
{
    QStringList roles;
};

using Block = std::variant<Heading, Paragraph, Table, Plot, PlotRow, Signature>;

struct ReportDocument
{
    QString title;        ///< the PDF's title and the running header's left side
    QString headerRight;  ///< e.g. "unit AIS-0042 · campaign 3"
    QString footerLeft;   ///< e.g. "IMU Reliability Lab 0.9.0 · 2026-12-22 14:50 UTC"
    std::vector<Block> blocks;

    void heading(const QString &text, int level = 1, bool newPage = false) { blocks.emplace_back(Heading{text, level, newPage}); }
    void paragraph(const QString &text, Paragraph::Style style = Paragraph::Style::Body) { blocks.emplace_back(Paragraph{text, style}); }
    void table(Table t)
    {
        if (!t.empty())
            blocks.emplace_back(std::move(t));
    }
    void plot(Plot p) { blocks.emplace_back(std::move(p)); }
    void plots(std::vector<Plot> p) { blocks.emplace_back(PlotRow{std::move(p)}); }
};

} // namespace imulab::report
