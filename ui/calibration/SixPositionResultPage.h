#pragma once

#include "analysis/calibration/SixPosition.h"
#include "store/Entities.h"

#include <QWizardPage>

#include <optional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace imulab::ui {

class SixPositionWizard;

/// The result: bias, the paper's S, the sensitivity matrix and misalignment angles, gyro biases, the
/// read-back |â| − g per position, the fit residual and the comparison with the unit's previous
/// calibration. Computed and saved as the step's result when the page opens, then read back.
class SixPositionResultPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit SixPositionResultPage(SixPositionWizard *wizard);

    void initializePage() override;
    [[nodiscard]] std::optional<qint64> savedResultId() const { return m_savedId; }
    [[nodiscard]] QTableWidget *table() const { return m_table; }
    /// The table as tab-separated text with a header (what Copy puts on the clipboard).
    [[nodiscard]] QString tableText() const;
    void copyToClipboard() const;

private:
    void fill(const calibration::SixPositionResult &r, const std::optional<store::Result> &previous);

    SixPositionWizard *m_wizard;
    QLabel *m_demo;
    QLabel *m_status;
    QTableWidget *m_table;
    QPushButton *m_copy;
    std::optional<qint64> m_savedId;
};

} // namespace imulab::ui
