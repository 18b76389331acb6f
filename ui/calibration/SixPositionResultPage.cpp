#include "calibration/SixPositionResultPage.h"

#include "analysis/calibration/Calibration.h"
#include "calibration/PoseTile.h"
#include "calibration/SixPositionWizard.h"
#include "calibration/XyzTable.h"
#include "units/Units.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace imulab::ui {

namespace {
Eigen::Vector3d vecOf(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    return a.size() == 3 ? Eigen::Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble()) : Eigen::Vector3d::Zero();
}
} // namespace

SixPositionResultPage::SixPositionResultPage(SixPositionWizard *wizard) : QWizardPage(wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("resultPage"));
    setTitle(tr("Result"));
    setSubTitle(tr("Output = M·true + bias (paper eqs. 3–4); S = M_ii − 1. Saved as the step's calibration result."));
    auto *l = new QVBoxLayout(this);
    m_demo = new QLabel(this);
    m_demo->setObjectName(QStringLiteral("demoBanner"));
    m_demo->setStyleSheet(QStringLiteral("color: white; background: #c04040; padding: 4px; font-weight: bold"));
    m_demo->setAlignment(Qt::AlignCenter);
    m_demo->setWordWrap(true);
    l->addWidget(m_demo);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("saveStatus"));
    m_status->setWordWrap(true);
    l->addWidget(m_status);
    m_table = new QTableWidget(0, 5, this);
    m_table->setObjectName(QStringLiteral("resultTable"));
    m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("x"), tr("y"), tr("z"), tr("Unit")});
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    l->addWidget(m_table, 1);
    m_copy = new QPushButton(tr("Copy table"), this);
    m_copy->setObjectName(QStringLiteral("copyButton"));
    m_copy->setToolTip(tr("Copy the table as tab-separated text"));
    connect(m_copy, &QPushButton::clicked, this, &SixPositionResultPage::copyToClipboard);
    l->addWidget(m_copy, 0, Qt::AlignLeft);
}

void SixPositionResultPage::initializePage()
{
    procedure::SixPositionRun *run = m_wizard->run();
    const auto &c = run->settings().procedure;
    // A demo result is never mistaken for a qualification: the banner here, the factor in the table
    // and in the stored parameters.
    m_demo->setVisible(c.demo());
    m_demo->setText(tr("DEMO time factor ×%1: each position dwelt %2 instead of %3 — not for qualification")
                        .arg(c.timeFactor, 0, 'f', 0)
                        .arg(formatRemaining(c.effectiveDwell()), formatRemaining(c.dwellSeconds)));
    QString error;
    const auto previous = run->previousCalibration();
    const auto r = run->compute(&error);
    if (!r) {
        m_status->setText(tr("No result: %1").arg(error));
        m_status->setStyleSheet(QStringLiteral("color: #c04040"));
        return;
    }
    fill(*r, previous);
    m_savedId = run->save(*r, &error);
    if (m_savedId) {
        qint64 samples = 0;
        for (const auto &pos : r->positions)
            samples += qint64(pos.n);
        m_status->setText(tr("Saved as calibration result %1 of session %2, step %3, and read back from the store. "
                             "Six positions, %4 samples in all.")
                              .arg(*m_savedId)
                              .arg(run->sessionId())
                              .arg(run->stepId())
                              .arg(samples));
        m_status->setStyleSheet(QString());
    } else {
        m_status->setText(tr("The result was NOT saved: %1").arg(error));
        m_status->setStyleSheet(QStringLiteral("color: #c04040; font-weight: bold"));
    }
    if (r->calibration.M.diagonal().minCoeff() <= 0)
        m_status->setText(m_status->text() + QLatin1Char(' ') + tr("A negative gain: an axis was read with the wrong sign."));
}

void SixPositionResultPage::fill(const calibration::SixPositionResult &r, const std::optional<store::Result> &previous)
{
    m_table->setRowCount(0);
    auto row = [this](const QString &name, const QStringList &values, const QString &unit) {
        addXyzRow(m_table, name, values, unit);
    };
    auto v3 = [](const Eigen::Vector3d &v, double scale, int decimals) {
        return QStringList{QString::number(v[0] * scale, 'f', decimals), QString::number(v[1] * scale, 'f', decimals),
                           QString::number(v[2] * scale, 'f', decimals)};
    };
    const QString ms2 = tr("m/s²");
    row(tr("Bias (on-axis, eq. 4)"), v3(r.calibration.bias, 1, 5), ms2);
    row(tr("Bias (on-axis, eq. 4)"), v3(r.calibration.bias, 1 / units::kMilliG, 3), tr("mg"));
    row(tr("Bias 1σ (noise)"), v3(r.sigmaBias, 1 / units::kMilliG, 4), tr("mg"));
    row(tr("Bias (all six, least squares)"), v3(r.biasAllSix, 1, 5), ms2);
    if (r.scaleFactor)
        row(tr("Scale factor S = M_ii − 1"), v3(*r.scaleFactor, 100, 4), tr("%"));
    for (int i = 0; i < 3; ++i)
        row(tr("Sensitivity matrix M, row %1").arg(QLatin1Char("xyz"[i])), v3(r.calibration.M.row(i).transpose(), 1, 6),
            tr("(m/s²)/(m/s²)"));
    row(tr("Misalignment of the axis"), v3(r.misalignment.axisDeg, 1, 4), tr("°"));
    row(tr("Non-orthogonality: xy, xz, yz"), v3(r.misalignment.nonOrthogonalityDeg, 1, 4), tr("°"));
    if (r.gyro) {
        row(tr("Gyro bias (vertical Earth rate removed)"), v3(r.gyro->bias, 1, 7), tr("rad/s"));
        row(tr("Gyro bias (vertical Earth rate removed)"), v3(r.gyro->bias, 1 / units::kDegreePerHour, 2), tr("°/h"));
    }
    const auto rb = calibration::readBack(r.calibration, r.positions, r.g);
    if (rb.size() == 6) {
        row(tr("Read-back |â| − g, +x +y +z up"),
            {QString::number(rb[0].normError * 1e3, 'f', 3), QString::number(rb[2].normError * 1e3, 'f', 3),
             QString::number(rb[4].normError * 1e3, 'f', 3)},
            tr("mm/s²"));
        row(tr("Read-back |â| − g, −x −y −z up"),
            {QString::number(rb[1].normError * 1e3, 'f', 3), QString::number(rb[3].normError * 1e3, 'f', 3),
             QString::number(rb[5].normError * 1e3, 'f', 3)},
            tr("mm/s²"));
    }
    row(tr("Fit residual (RMS of 18 equations)"), {QString::number(r.residual * 1e3, 'f', 4)}, tr("mm/s²"));
    row(tr("Tilt from the vertical, +x +y +z up"),
        {QString::number(r.positions[0].tiltDeg, 'f', 2), QString::number(r.positions[2].tiltDeg, 'f', 2),
         QString::number(r.positions[4].tiltDeg, 'f', 2)},
        tr("°"));
    row(tr("Tilt from the vertical, −x −y −z up"),
        {QString::number(r.positions[1].tiltDeg, 'f', 2), QString::number(r.positions[3].tiltDeg, 'f', 2),
         QString::number(r.positions[5].tiltDeg, 'f', 2)},
        tr("°"));
    row(tr("Local g"), {QString::number(r.g, 'f', 6)}, ms2);
    const auto &c = m_wizard->run()->settings().procedure;
    row(tr("Dwell per position (data)"), {QString::number(c.effectiveDwell(), 'f', 1)}, tr("s"));
    row(tr("Demo time factor (1 = real dwell)"), {QString::number(c.timeFactor, 'g', 4)}, QString());
    if (previous) {
        const Eigen::Vector3d pb = vecOf(previous->coefficients.value(QStringLiteral("bias")));
        const Eigen::Vector3d ps = vecOf(previous->coefficients.value(QStringLiteral("scale_factor")));
        row(tr("Previous calibration (result %1, %2): bias").arg(previous->id).arg(previous->createdAt.left(10)),
            v3(pb, 1 / units::kMilliG, 3), tr("mg"));
        row(tr("Change in bias"), v3(r.calibration.bias - pb, 1 / units::kMilliG, 3), tr("mg"));
        if (r.scaleFactor) {
            row(tr("Previous calibration: S"), v3(ps, 100, 4), tr("%"));
            row(tr("Change in S"), v3(*r.scaleFactor - ps, 100, 4), tr("%"));
            const auto cmp = calibration::compareCalibrations(pb, ps, r.calibration.bias, *r.scaleFactor);
            row(tr("Spread of bias across axes, previous"), {QString::number(cmp.biasSpreadBefore / units::kMilliG, 'f', 3)},
                tr("mg"));
            row(tr("Spread of bias across axes, this"), {QString::number(cmp.biasSpreadAfter / units::kMilliG, 'f', 3)},
                tr("mg"));
        }
        const double previousFactor = previous->parameters.value(QStringLiteral("time_factor")).toDouble(1.0);
        if (previousFactor != c.timeFactor)
            row(tr("Note: the previous calibration had the time factor ×%1, this one ×%2").arg(previousFactor).arg(c.timeFactor),
                {}, QString());
    } else {
        row(tr("Previous calibration of this unit"), {tr("none")}, QString());
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
}

QString SixPositionResultPage::tableText() const { return tableAsText(m_table); }

void SixPositionResultPage::copyToClipboard() const { QApplication::clipboard()->setText(tableText()); }

} // namespace imulab::ui
