#pragma once

#include "analysis/allan/AllanCurve.h"

#include <QWidget>

class QCustomPlot;

namespace imulab::ui {

/// Log-log Allan deviation plot: each curve with its confidence band and its bias-instability level
/// (paper §6, between its two crossings of c·σ_min); for the highlighted curve (the first, or the one
/// chosen in the table) the region is shaded and the IEEE 952 slope guides (−1, −½, 0, +½, +1) pass
/// through its minimum.
class AllanPlot : public QWidget
{
    Q_OBJECT
public:
    explicit AllanPlot(QWidget *parent = nullptr);

    void setCurves(const QVector<allan::AllanCurve> &curves);
    [[nodiscard]] const QVector<allan::AllanCurve> &curves() const { return m_curves; }
    [[nodiscard]] QCustomPlot *plot() const { return m_plot; }
    /// The curve whose region is shaded and whose minimum the slope guides pass through.
    void setHighlighted(int index);
    [[nodiscard]] int highlighted() const { return m_highlight; }

    /// Writes the plot as PNG (raster, 2× scale) or PDF (vector), by the file's suffix.
    bool exportTo(const QString &path, QString *error);

private:
    void rebuild();

    QCustomPlot *m_plot;
    QVector<allan::AllanCurve> m_curves;
    int m_highlight = 0;
};

/// The colour of curve `i` of a plot (the same in the report).
QColor curveColor(int i);

/// The y-axis title for a quantity: "Allan deviation σ(τ) [m/s²]".
QString deviationAxisTitle(allan::Quantity q);

} // namespace imulab::ui
