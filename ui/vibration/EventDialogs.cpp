#include "vibration/EventDialogs.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>

namespace imulab::ui {

namespace vib = procedure::vibration;

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::ui::EventDialogs", s); }
} // namespace

std::optional<AbortDetails> askAbortDetails(QWidget *parent)
{
    QDialog d(parent);
    d.setWindowTitle(tr("Abort the run"));
    auto *reason = new QComboBox(&d);
    const std::vector<std::pair<vib::Reason, QString>> reasons{
        {vib::Reason::Operator, tr("operator stop")},       {vib::Reason::ControlLoss, tr("control loss")},
        {vib::Reason::AlarmLimit, tr("alarm limit")},       {vib::Reason::AbortLimit, tr("abort limit")},
        {vib::Reason::GrmsLimit, tr("g-rms limit")},        {vib::Reason::DriveLimit, tr("drive limit")},
        {vib::Reason::DisplacementLimit, tr("displacement limit")}, {vib::Reason::Interlock, tr("interlock or amplifier")},
        {vib::Reason::PowerLoss, tr("power loss")},         {vib::Reason::Other, tr("other")}};
    for (const auto &[r, label] : reasons)
        reason->addItem(label, int(r));
    auto *level = new QDoubleSpinBox(&d);
    level->setRange(-40, 40);
    level->setDecimals(1);
    level->setSuffix(tr(" dB"));
    level->setSpecialValueText(tr("not given"));
    level->setMinimum(-40.1);
    level->setValue(-40.1);
    level->setToolTip(tr("For a limit: the excess over the profile (above it, an overtest that needs a decision)"));
    auto *text = new QLineEdit(&d);
    auto *form = new QFormLayout(&d);
    form->addRow(tr("Reason"), reason);
    form->addRow(tr("Level at the abort"), level);
    form->addRow(tr("What happened"), text);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    form->addRow(box);
    QObject::connect(box, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    QObject::connect(box, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (d.exec() != QDialog::Accepted)
        return std::nullopt;
    return AbortDetails{vib::Reason(reason->currentData().toInt()),
                        level->value() < -40 ? std::nullopt : std::optional<double>(level->value()), text->text()};
}

std::optional<QString> askDecisionText(QWidget *parent)
{
    QDialog d(parent);
    d.setWindowTitle(tr("Engineering decision"));
    auto *what = new QComboBox(&d);
    what->addItem(tr("continue the section from its credited time"), QStringLiteral("continue"));
    what->addItem(tr("repeat the section from the start"), QStringLiteral("repeat"));
    what->addItem(tr("stop: a new unit is needed"), QStringLiteral("new-unit"));
    auto *why = new QLineEdit(&d);
    auto *form = new QFormLayout(&d);
    form->addRow(tr("Decision"), what);
    form->addRow(tr("Why (required)"), why);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    box->button(QDialogButtonBox::Ok)->setEnabled(false);
    QObject::connect(why, &QLineEdit::textChanged, box, [box](const QString &t) { box->button(QDialogButtonBox::Ok)->setEnabled(!t.trimmed().isEmpty()); });
    form->addRow(box);
    QObject::connect(box, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    QObject::connect(box, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (d.exec() != QDialog::Accepted)
        return std::nullopt;
    return QStringLiteral("%1: %2").arg(what->currentData().toString(), why->text().trimmed());
}

} // namespace imulab::ui
