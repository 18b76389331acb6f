#pragma once

#include "procedure/Campaign.h"

#include <QFrame>

class QLabel;
class QPushButton;

namespace imulab::ui {

/// The banner over a campaign whose static recording was interrupted (the app closed, the power
/// cut, a stop): what was kept, and the two ways on: a new recording of the time still missing,
/// analysed joined with the gap stated, or the whole recording again.
class InterruptionBar : public QFrame
{
    Q_OBJECT
public:
    explicit InterruptionBar(QWidget *parent = nullptr);
    /// Shows step `position`'s interruption; hides the bar for nullopt.
    void showFor(int position, const std::optional<procedure::Campaign::Interruption> &interruption);
    [[nodiscard]] int position() const { return m_position; }

Q_SIGNALS:
    void continueRequested(int position);
    void restartRequested(int position);

private:
    QLabel *m_text;
    QPushButton *m_continue, *m_restart;
    int m_position = 0;
};

} // namespace imulab::ui
