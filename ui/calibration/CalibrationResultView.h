#pragma once

#include "store/Entities.h"

#include <QDialog>

class QLabel;
class QTableWidget;

namespace imulab::ui {

/// A stored six-position calibration result as a reviewer reads it, from the lab database alone: the
/// figures the wizard showed when it was made (bias with its 1σ, the paper's S, the sensitivity
/// matrix, misalignment, gyro bias, read-back per position, residual, tilts), each with its unit, and
/// where it came from (recording, step, what it supersedes). Not modal: it stays open beside the
/// campaign.
class CalibrationResultView : public QDialog
{
    Q_OBJECT
public:
    CalibrationResultView(const store::Result &result, QWidget *parent = nullptr);
    [[nodiscard]] QTableWidget *table() const { return m_table; }
    /// The table as tab-separated text with a header.
    [[nodiscard]] QString tableText() const;
    /// The table and where the result came from as a PDF; false with why (said under the title).
    bool writeReport(const QString &path);

private:
    void fill(const QJsonObject &coefficients);
    void row(const QString &name, const QStringList &values, const QString &unit);

    store::Result m_result;
    QLabel *m_origin, *m_status;
    QTableWidget *m_table;
};

} // namespace imulab::ui
