#pragma once

#include "io/ReferenceFile.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace imulab::ui {

/// Asks for the reference accelerometer's file of one run, as the DAQ wrote it: the file (a CSV with
/// a time column, or WAV), its column or channel, what a table's values are (mV, V or m/s²), the
/// sensitivity in mV/g, a WAV file's volts at full scale, and where the file's time starts after
/// the run's first sample (the DAQ has a clock of its own). OK stays disabled until the file exists
/// and a WAV has both scales.
class ReferenceFileDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ReferenceFileDialog(const QString &runName, QWidget *parent = nullptr);

    [[nodiscard]] QString path() const;
    /// The options; `wavStartS` and `tableOffsetS` are relative to the run's first sample (the caller adds it).
    [[nodiscard]] io::ReferenceFileOptions options() const;
    void setPath(const QString &path);

private:
    void check();

    QLineEdit *m_path, *m_column;
    QComboBox *m_values;
    QDoubleSpinBox *m_sensitivity, *m_fullScale, *m_start;
    QLabel *m_problem;
    QPushButton *m_ok;
};

} // namespace imulab::ui
