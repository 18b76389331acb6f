#pragma once

#include "procedure/CampaignComparison.h"

#include <QDialog>

class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace imulab::ui {

class LabDatabase;

/// Compares any two calibration results and any two Allan results of one unit, chosen by hand (a
/// unit measured outside a campaign, or two campaigns' results against each other), under the
/// default criteria; the comparison opens in a ComparisonView and is not stored.
class CompareResultsDialog : public QDialog
{
    Q_OBJECT
public:
    /// The unit's current results in the lists; `preselect` (a campaign's before and after) is chosen first.
    CompareResultsDialog(LabDatabase *database, qint64 unitId, const procedure::ComparisonInputs &preselect, QWidget *parent = nullptr);

    /// The results chosen (none for "—").
    [[nodiscard]] procedure::ComparisonInputs chosen() const;
    /// Compares what is chosen and opens the comparison; false with the reason shown in the dialog.
    bool compare();
    [[nodiscard]] QString problem() const;

private:
    QComboBox *addChooser(const QString &label, store::ResultKind kind, const std::optional<store::Result> &preselect, QFormLayout *form);

    LabDatabase *m_database;
    std::vector<store::Result> m_results;
    QComboBox *m_calibrationBefore, *m_calibrationAfter, *m_allanBefore, *m_allanAfter;
    QLabel *m_problem;
};

} // namespace imulab::ui
