#include "calibration/CalibrationResultView.h"

#include "report/AnalysisReport.h"

#include "calibration/XyzTable.h"
#include "units/Units.h"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QFileDialog>
#include <QJsonDocument>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace imulab::ui {

namespace {

/// A number to `decimals` places; what rounds to zero reads 0, never −0.
QString fixed(double v, int decimals)
{
    const QString s = QString::number(v, 'f', decimals);
    return std::round(v * std::pow(10.0, decimals)) == 0 ? QString::number(0.0, 'f', decimals) : s;
}

/// Three numbers of a JSON [x, y, z], scaled; empty cells for what the result lacks.
QStringList triple(const QJsonValue &v, double scale, int decimals)
{
    const QJsonArray a = v.toArray();
    QStringList out;
    for (int k = 0; k < 3; ++k)
        out << (k < a.size() && a[k].isDouble() ? fixed(a[k].toDouble() * scale, decimals) : QString());
    return out;
}

} // namespace

CalibrationResultView::CalibrationResultView(const store::Result &result, QWidget *parent) : QDialog(parent), m_result(result)
{
    setObjectName(QStringLiteral("calibrationResultView"));
    setWindowTitle(tr("Calibration result %1").arg(result.id));
    setAttribute(Qt::WA_DeleteOnClose);
    auto *column = new QVBoxLayout(this);
    m_origin = new QLabel(this);
    m_origin->setObjectName(QStringLiteral("calibrationResultOrigin"));
    m_origin->setWordWrap(true);
    m_origin->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QStringList from;
    for (const auto &in : result.inputs)
        from << QString::number(in.recordingId);
    QString origin = tr("Six-position calibration (output = M·true + bias, paper eqs. 3–4; S = M_ii − 1), computed %1 UTC "
                        "from recording %2")
                         .arg(result.createdAt.left(19).replace(QLatin1Char('T'), QLatin1Char(' ')), from.join(QStringLiteral(", ")));
    if (result.stepId)
        origin += tr(", step id %1").arg(*result.stepId);
    if (result.supersedes)
        origin += tr("; it supersedes result %1").arg(*result.supersedes);
    const double factor = result.parameters.value(QStringLiteral("time_factor")).toDouble(1.0);
    if (factor == 0.0)
        origin += tr(". DEMO: made unpaced (time factor 0), not for qualification");
    else if (factor != 1.0)
        origin += tr(". DEMO: made with the time factor ×%1, not for qualification").arg(factor);
    m_origin->setText(origin + QLatin1Char('.'));
    column->addWidget(m_origin);
    m_table = new QTableWidget(0, 5, this);
    m_table->setObjectName(QStringLiteral("calibrationResultTable"));
    m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("x"), tr("y"), tr("z"), tr("Unit")});
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    column->addWidget(m_table, 1);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("calibrationResultStatus"));
    m_status->setWordWrap(true);
    column->addWidget(m_status);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto *copy = buttons->addButton(tr("Copy table"), QDialogButtonBox::ActionRole);
    copy->setToolTip(tr("Copy the table as tab-separated text"));
    connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableText()); });
    auto *pdf = buttons->addButton(tr("Report (PDF)…"), QDialogButtonBox::ActionRole);
    pdf->setObjectName(QStringLiteral("calibrationResultReport"));
    pdf->setToolTip(tr("The table as a PDF report with where the result came from"));
    connect(pdf, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the calibration report"),
                                                          QStringLiteral("calibration-%1.pdf").arg(m_result.id), tr("PDF (*.pdf)"));
        if (!path.isEmpty())
            writeReport(path);
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(buttons);
    fill(result.coefficients);
    resize(900, 640);
}

bool CalibrationResultView::writeReport(const QString &path)
{
    report::AnalysisReport r;
    r.title = tr("Six-position calibration");
    r.subject = tr("Result %1").arg(m_result.id);
    r.tables.push_back(report::tableFromWidget(m_table));
    r.notes << m_origin->text();
    r.provenance = report::provenanceTable();
    r.provenance.add({tr("Result"), tr("%1, computed %2 UTC by %3 with imulab %4")
                                        .arg(m_result.id)
                                        .arg(m_result.createdAt.left(19).replace(QLatin1Char('T'), QLatin1Char(' ')), m_result.createdBy,
                                             m_result.softwareVersion)});
    for (const auto &in : m_result.inputs)
        r.provenance.add({tr("Recording %1 (SHA-256)").arg(in.recordingId), in.contentHash});
    r.provenance.add({tr("Inputs hash (SHA-256)"), m_result.inputsHash});
    r.provenance.add({tr("Parameters (JSON, SI)"), QString::fromUtf8(QJsonDocument(m_result.parameters).toJson(QJsonDocument::Compact))});
    QString error;
    const bool ok = report::writeAnalysisReport(r, report::Paper::A4, path, &error);
    m_status->setText(ok ? tr("Report written to %1").arg(path) : tr("No report: %1").arg(error));
    return ok;
}

void CalibrationResultView::row(const QString &name, const QStringList &values, const QString &unit)
{
    addXyzRow(m_table, name, values, unit);
}

void CalibrationResultView::fill(const QJsonObject &c)
{
    const QString ms2 = tr("m/s²");
    row(tr("Bias (on-axis, eq. 4)"), triple(c.value(QStringLiteral("bias")), 1 / units::kMilliG, 3), tr("mg"));
    row(tr("Bias 1σ (noise)"), triple(c.value(QStringLiteral("sigma_bias")), 1 / units::kMilliG, 4), tr("mg"));
    row(tr("Bias (all six, least squares)"), triple(c.value(QStringLiteral("bias_all_six")), 1 / units::kMilliG, 3), tr("mg"));
    if (c.contains(QStringLiteral("scale_factor")))
        row(tr("Scale factor S = M_ii − 1"), triple(c.value(QStringLiteral("scale_factor")), 100, 4), tr("%"));
    const QJsonArray m = c.value(QStringLiteral("M")).toArray();
    for (int i = 0; i < 3 && i < m.size(); ++i)
        row(tr("Sensitivity matrix M, row %1").arg(QLatin1Char("xyz"[i])), triple(m[i], 1, 6), tr("(m/s²)/(m/s²)"));
    row(tr("Misalignment of the axis"), triple(c.value(QStringLiteral("misalignment_deg")), 1, 4), tr("°"));
    row(tr("Non-orthogonality: xy, xz, yz"), triple(c.value(QStringLiteral("non_orthogonality_deg")), 1, 4), tr("°"));
    if (c.contains(QStringLiteral("gyro_bias")))
        row(tr("Gyro bias (vertical Earth rate removed)"), triple(c.value(QStringLiteral("gyro_bias")), 1 / units::kDegreePerHour, 2),
            tr("°/h"));
    const QJsonObject readBack = c.value(QStringLiteral("read_back")).toObject();
    auto rb = [&](const char *label) {
        const QJsonValue v = readBack.value(QLatin1String(label));
        return v.isDouble() ? fixed(v.toDouble() * 1e3, 3) : QString();
    };
    if (!readBack.isEmpty()) {
        row(tr("Read-back |â| − g, +x +y +z up"), {rb("+x"), rb("+y"), rb("+z")}, tr("mm/s²"));
        row(tr("Read-back |â| − g, −x −y −z up"), {rb("-x"), rb("-y"), rb("-z")}, tr("mm/s²"));
    }
    row(tr("Fit residual (RMS of 18 equations)"), {QString::number(c.value(QStringLiteral("residual")).toDouble() * 1e3, 'f', 4)},
        tr("mm/s²"));
    QStringList tilts[2], counts[2];
    for (const auto &p : c.value(QStringLiteral("positions")).toArray()) {
        const QJsonObject o = p.toObject();
        const QString label = o.value(QStringLiteral("label")).toString();
        const int side = label.startsWith(QLatin1Char('-')) ? 1 : 0;
        tilts[side] << QString::number(o.value(QStringLiteral("tilt_deg")).toDouble(), 'f', 2);
        counts[side] << QString::number(o.value(QStringLiteral("n")).toInteger());
    }
    row(tr("Tilt from the vertical, +x +y +z up"), tilts[0], tr("°"));
    row(tr("Tilt from the vertical, −x −y −z up"), tilts[1], tr("°"));
    row(tr("Samples per position, +x +y +z up"), counts[0], QString());
    row(tr("Samples per position, −x −y −z up"), counts[1], QString());
    row(tr("Local g"), {QString::number(c.value(QStringLiteral("g")).toDouble(), 'f', 6)}, ms2);
    m_table->resizeColumnsToContents();
}

QString CalibrationResultView::tableText() const { return tableAsText(m_table); }

} // namespace imulab::ui
