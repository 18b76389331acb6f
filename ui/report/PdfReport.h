#pragma once

#include "report/ReportDocument.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace imulab::report {

enum class Paper { A4, Letter };

struct PdfOutput
{
    QByteArray pdf;
    int pages = 0;
};

/// Lays `doc` out on pages (header, footer "page n of m", tables split between rows with their
/// header repeated, a heading kept with what follows) and draws it as a PDF: text as text with the
/// fonts embedded, plots as vectors (QCustomPlot drawn onto the PDF painter). Needs a
/// QApplication (QCustomPlot is a widget): the offscreen platform will do.
std::optional<PdfOutput> renderPdf(const ReportDocument &doc, Paper paper, QString *error);

std::optional<Paper> parsePaper(const QString &name); ///< "a4", "letter"

} // namespace imulab::report
