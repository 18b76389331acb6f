#pragma once

#include "io/ReferenceFile.h"

#include <QDialog>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace imulab::ui {

/// Asks for the reference accelerometer's file of one run, as the DAQ wrote it: the file (a CSV with
/// a time column, or WAV), its column or channel, the sensitivity in mV/g, and for a WAV file the
/// volts at full scale and when its first sample was taken after the run's first (a WAV has no
/// clock). OK stays disabled until the file exists and a WAV has both scales.
class ReferenceFileDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ReferenceFileDialog(const QString &runName, QWidget *parent = nullptr);

    [[nodiscard]] QString path() const;
    /// The options; `wavStartS` is relative to the run's first sample (the caller adds it).
    [[nodiscard]] io::ReferenceFileOptions options() const;
    void setPath(const QString &path);

private:
    void check();

    QLineEdit *m_path, *m_column;
    QDoubleSpinBox *m_sensitivity, *m_fullScale, *m_start;
    QLabel *m_problem;
    QPushButton *m_ok;
};

} // namespace imulab::ui
