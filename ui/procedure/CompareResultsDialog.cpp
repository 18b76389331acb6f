#include "procedure/CompareResultsDialog.h"

#include "lab/LabDatabase.h"
#include "procedure/ComparisonView.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/ResultRepository.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace imulab::ui {

CompareResultsDialog::CompareResultsDialog(LabDatabase *database, qint64 unitId, const procedure::ComparisonInputs &preselect, QWidget *parent)
    : QDialog(parent), m_database(database)
{
    setObjectName(QStringLiteral("compareResultsDialog"));
    setWindowTitle(tr("Compare two results of the unit"));
    QString error;
    m_results = store::ResultRepository(*database->connection(), store::defaultActor()).forUnit(unitId, true, &error);
    connect(database, &LabDatabase::opened, this, &QDialog::close); // its results are another file's now
    auto *column = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("Before and after: any two six-position results and any two Allan results of this unit. The "
                                "comparison is computed under the default criteria and shown, not stored."),
                             this);
    intro->setWordWrap(true);
    column->addWidget(intro);
    auto *form = new QFormLayout;
    m_calibrationBefore = addChooser(tr("Calibration, before"), store::ResultKind::Calibration, preselect.calibrationBefore, form);
    m_calibrationAfter = addChooser(tr("Calibration, after"), store::ResultKind::Calibration, preselect.calibrationAfter, form);
    m_allanBefore = addChooser(tr("Allan, before"), store::ResultKind::Allan, preselect.allanBefore, form);
    m_allanAfter = addChooser(tr("Allan, after"), store::ResultKind::Allan, preselect.allanAfter, form);
    column->addLayout(form);
    m_problem = new QLabel(error, this);
    m_problem->setObjectName(QStringLiteral("compareProblem"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #b00020;"));
    column->addWidget(m_problem);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto *go = buttons->addButton(tr("Compare"), QDialogButtonBox::AcceptRole);
    go->setObjectName(QStringLiteral("compareGo"));
    connect(go, &QPushButton::clicked, this, &CompareResultsDialog::compare);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(buttons);
}

QComboBox *CompareResultsDialog::addChooser(const QString &label, store::ResultKind kind, const std::optional<store::Result> &preselect,
                                            QFormLayout *form)
{
    auto *box = new QComboBox(this);
    box->addItem(tr("—"), QVariant());
    for (const auto &r : m_results)
        if (r.kind == kind) {
            box->addItem(tr("result %1 · %2%3 · %4 UTC")
                             .arg(r.id)
                             .arg(r.sessionId ? tr("campaign %1").arg(*r.sessionId) : tr("no campaign"))
                             .arg(r.reason.isEmpty() ? QString() : tr(" · %1").arg(r.reason))
                             .arg(r.createdAt.left(16).replace(QLatin1Char('T'), QLatin1Char(' '))),
                         r.id);
            if (preselect && preselect->id == r.id)
                box->setCurrentIndex(box->count() - 1);
        }
    form->addRow(label, box);
    return box;
}

procedure::ComparisonInputs CompareResultsDialog::chosen() const
{
    const auto pick = [this](const QComboBox *box) -> std::optional<store::Result> {
        const QVariant id = box->currentData();
        for (const auto &r : m_results)
            if (id.isValid() && r.id == id.toLongLong())
                return r;
        return std::nullopt;
    };
    procedure::ComparisonInputs in;
    in.calibrationBefore = pick(m_calibrationBefore);
    in.calibrationAfter = pick(m_calibrationAfter);
    in.allanBefore = pick(m_allanBefore);
    in.allanAfter = pick(m_allanAfter);
    return in;
}

QString CompareResultsDialog::problem() const { return m_problem->text(); }

bool CompareResultsDialog::compare()
{
    auto in = chosen();
    // A pair is compared whole or not at all.
    if (bool(in.calibrationBefore) != bool(in.calibrationAfter) || bool(in.allanBefore) != bool(in.allanAfter)) {
        m_problem->setText(tr("Choose both results of a pair, before and after, or neither."));
        return false;
    }
    if (!in.calibrationBefore && !in.allanBefore) {
        m_problem->setText(tr("Choose a pair of calibration results, of Allan results, or both."));
        return false;
    }
    if (!m_database->isOpen()) {
        m_problem->setText(tr("The lab database is closed."));
        return false;
    }
    QString error;
    const auto report = procedure::compareResults(*m_database->connection(), in, comparison::Criteria{}, &error);
    if (!report) {
        m_problem->setText(error);
        return false;
    }
    m_problem->clear();
    store::Result shown;
    shown.kind = store::ResultKind::Comparison;
    shown.coefficients = report->json;
    QJsonArray ids;
    for (qint64 id : report->resultIds)
        ids.append(id);
    shown.parameters = {{QStringLiteral("results"), ids}, {QStringLiteral("criteria"), comparison::Criteria{}.toJson()}};
    ComparisonView::open(m_database->path(), shown, parentWidget());
    return true;
}

} // namespace imulab::ui
