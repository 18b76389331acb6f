#pragma once

#include "analysis/allan/AllanCurve.h"
#include "store/Entities.h"

#include <QDialog>

class QLabel;
class QTableWidget;

namespace imulab::ui {

class AllanPlot;

/// A campaign's comparison and verdict (paper §6) as it was stored, beside the campaign: the verdict
/// in one line, the Table 6 layout with the spreads (and the sensitivity matrix, the axes' angles and
/// the gyro biases before and after), the corrected-gravity check, the Allan deviation
/// before and after overlaid per accelerometer axis with each curve's c·σ_min region, the region
/// widths and IEEE 952 coefficients with their changes and significance, the signal-test runs, and
/// every criterion with its value, threshold and outcome. Copy puts it all on the clipboard as text;
/// Export CSV writes the criteria and tables. Not modal.
class ComparisonView : public QDialog
{
    Q_OBJECT
public:
    /// `before`/`after` are the Allan results' curves (empty when the comparison had none).
    ComparisonView(const store::Result &result, const QVector<allan::AllanCurve> &before, const QVector<allan::AllanCurve> &after,
                   QWidget *parent = nullptr);

    /// Opens `result` in a new window beside `parent`, with the Allan curves it compared read from
    /// the lab database at `databasePath`.
    static ComparisonView *open(const QString &databasePath, const store::Result &result, QWidget *parent);

    [[nodiscard]] QString verdictText() const;
    [[nodiscard]] QTableWidget *calibrationTable() const { return m_calibration; }
    [[nodiscard]] QTableWidget *allanTable() const { return m_allan; }
    [[nodiscard]] QTableWidget *coefficientTable() const { return m_coefficients; }
    [[nodiscard]] QTableWidget *criteriaTable() const { return m_criteria; }
    [[nodiscard]] const QVector<AllanPlot *> &plots() const { return m_plots; }
    /// Every table as tab-separated text, headed by the verdict.
    [[nodiscard]] QString text() const;
    /// The same as CSV (comma-separated, one table after another); false with why.
    bool exportCsv(const QString &path, QString *error) const;

private:
    QLabel *m_verdict, *m_origin, *m_gravity;
    QTableWidget *m_calibration, *m_matrix, *m_allan, *m_coefficients, *m_signal, *m_criteria;
    QVector<AllanPlot *> m_plots;
};

} // namespace imulab::ui
