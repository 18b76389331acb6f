#include "procedure/ReferenceFileDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace imulab::ui {

namespace {
QDoubleSpinBox *spin(double lo, double hi, double value, int decimals, const QString &suffix, QWidget *parent)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}
} // namespace

ReferenceFileDialog::ReferenceFileDialog(const QString &runName, QWidget *parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("referenceFileDialog"));
    setWindowTitle(tr("Reference accelerometer: %1").arg(runName));
    auto *column = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    auto *pathRow = new QHBoxLayout;
    m_path = new QLineEdit(this);
    m_path->setObjectName(QStringLiteral("referencePath"));
    auto *browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("The reference's file"), m_path->text(),
                                                       tr("DAQ records (*.csv *.txt *.wav);;All files (*)"));
        if (!f.isEmpty())
            setPath(f);
    });
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);
    form->addRow(tr("File"), pathRow);
    m_column = new QLineEdit(this);
    m_column->setPlaceholderText(tr("the first numeric column, or channel 1"));
    form->addRow(tr("Column or channel"), m_column);
    m_values = new QComboBox(this);
    m_values->setObjectName(QStringLiteral("referenceValues"));
    m_values->addItem(tr("mV (at the sensitivity below)"), 1.0);
    m_values->addItem(tr("V (at the sensitivity below)"), 1000.0);
    m_values->addItem(tr("m/s² already"), 0.0);
    m_values->setToolTip(tr("What a table's values are; a WAV file's are fractions of its full scale"));
    form->addRow(tr("Values (CSV)"), m_values);
    m_sensitivity = spin(0.001, 100000, 100, 3, tr(" mV/g"), this);
    m_sensitivity->setObjectName(QStringLiteral("referenceSensitivity"));
    form->addRow(tr("Sensitivity"), m_sensitivity);
    m_fullScale = spin(0, 1000, 0, 3, tr(" V"), this);
    m_fullScale->setObjectName(QStringLiteral("referenceFullScale"));
    m_fullScale->setSpecialValueText(tr("not given"));
    m_fullScale->setToolTip(tr("WAV only: the volts of a full-scale sample, as set on the DAQ"));
    form->addRow(tr("Full scale (WAV)"), m_fullScale);
    m_start = spin(-3600, 3600, 0, 4, tr(" s"), this);
    m_start->setToolTip(tr("Where the file's time starts (a WAV: its first sample; a table: its t = 0), after the run's first "
                           "sample: the DAQ and the unit have clocks of their own"));
    form->addRow(tr("File starts after the run's start"), m_start);
    column->addLayout(form);
    m_problem = new QLabel(this);
    m_problem->setStyleSheet(QStringLiteral("color: #b00020;"));
    column->addWidget(m_problem);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(buttons);
    connect(m_path, &QLineEdit::textChanged, this, &ReferenceFileDialog::check);
    connect(m_fullScale, &QDoubleSpinBox::valueChanged, this, &ReferenceFileDialog::check);
    connect(m_values, &QComboBox::currentIndexChanged, this, &ReferenceFileDialog::check);
    check();
}

QString ReferenceFileDialog::path() const { return m_path->text().trimmed(); }

void ReferenceFileDialog::setPath(const QString &path) { m_path->setText(path); }

io::ReferenceFileOptions ReferenceFileDialog::options() const
{
    io::ReferenceFileOptions o;
    o.column = m_column->text().trimmed();
    const bool wav = path().endsWith(QLatin1String(".wav"), Qt::CaseInsensitive);
    const double mvPerUnit = m_values->currentData().toDouble(); // mV per value: 1 for mV, 1000 for V, 0 for m/s²
    if (wav || mvPerUnit > 0)
        o.mvPerG = wav ? m_sensitivity->value() : m_sensitivity->value() / mvPerUnit;
    if (m_fullScale->value() > 0)
        o.fullScaleV = m_fullScale->value();
    o.wavStartS = m_start->value();
    o.tableOffsetS = m_start->value();
    return o;
}

void ReferenceFileDialog::check()
{
    const bool wav = path().endsWith(QLatin1String(".wav"), Qt::CaseInsensitive);
    m_fullScale->setEnabled(wav);
    m_values->setEnabled(!wav);
    m_sensitivity->setEnabled(wav || m_values->currentData().toDouble() > 0);
    QString why;
    if (path().isEmpty())
        why = tr("Choose the DAQ's file.");
    else if (!QFileInfo(path()).isFile())
        why = tr("%1 is not a file.").arg(path());
    else if (wav && !(m_fullScale->value() > 0))
        why = tr("A WAV file holds fractions of full scale: give the volts at full scale.");
    m_problem->setText(why);
    m_ok->setEnabled(why.isEmpty());
}

} // namespace imulab::ui
