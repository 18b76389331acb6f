#pragma once

#include "analysis/allan/AllanCurve.h"
#include "report/PdfReport.h"
#include "report/ReportDocument.h"

#include <QColor>
#include <QVector>

class QCustomPlot;
class QTableWidget;

namespace imulab::report {

/// One analysis as it is on screen (an Allan view, a calibration result, a review of a recording),
/// as a one- or two-page PDF: what it is of, its parameters and provenance, its plots and tables.
struct AnalysisReport
{
    QString title;    ///< "Allan deviation"
    QString subject;  ///< "recording 12 of unit AIS-0042"
    Table provenance; ///< Item, Value: source, hashes, parameters, result ids, software
    std::vector<Plot> plots;
    std::vector<Table> tables;
    QStringList notes;
};

ReportDocument analysisDocument(const AnalysisReport &report);
/// Renders and writes it (platform::OutputFile: whole or not at all); false with why.
bool writeAnalysisReport(const AnalysisReport &report, Paper paper, const QString &path, QString *error);

/// A provenance table with its header, to add rows to.
Table provenanceTable();
/// A table widget's header and cells as they are shown.
Table tableFromWidget(const QTableWidget *table);
/// A QCustomPlot's visible graphs (a graph filled to another becomes one series with that band).
Plot plotFromCustomPlot(const QCustomPlot *plot, const QString &title);
/// Allan deviation curves on log-log axes with their confidence bands and c·σ_min regions.
Plot allanPlot(const QString &title, const std::vector<std::pair<allan::AllanCurve, QColor>> &curves);

} // namespace imulab::report
