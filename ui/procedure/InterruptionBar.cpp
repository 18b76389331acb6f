#include "procedure/InterruptionBar.h"

#include "procedure/CampaignTemplate.h"
#include "units/Duration.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace imulab::ui {

InterruptionBar::InterruptionBar(QWidget *parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("campaignInterruption"));
    setFrameShape(QFrame::StyledPanel);
    setStyleSheet(QStringLiteral("#campaignInterruption { background: #fcf1d6; border: 1px solid #e0b252; border-radius: 4px; }"));
    auto *row = new QHBoxLayout(this);
    m_text = new QLabel(this);
    m_text->setObjectName(QStringLiteral("campaignInterruptionText"));
    m_text->setWordWrap(true);
    m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_continue = new QPushButton(tr("Continue with a new recording"), this);
    m_continue->setObjectName(QStringLiteral("campaignContinue"));
    m_continue->setToolTip(tr("Record the time still missing; the step's recordings are then analysed joined, with the gap "
                              "between them stated in the result"));
    m_restart = new QPushButton(tr("Restart the recording…"), this);
    m_restart->setObjectName(QStringLiteral("campaignRestart"));
    m_restart->setToolTip(tr("Record the whole planned time again, with a reason; the interrupted recording stays with the "
                             "step, left out of its analysis"));
    row->addWidget(m_text, 1);
    row->addWidget(m_continue);
    row->addWidget(m_restart);
    connect(m_continue, &QPushButton::clicked, this, [this] { Q_EMIT continueRequested(m_position); });
    connect(m_restart, &QPushButton::clicked, this, [this] { Q_EMIT restartRequested(m_position); });
    setVisible(false);
}

void InterruptionBar::showFor(int position, const std::optional<procedure::Campaign::Interruption> &interruption)
{
    m_position = interruption ? position : 0;
    setVisible(interruption.has_value());
    if (!interruption)
        return;
    const auto &i = *interruption;
    const QDateTime ended = QDateTime::fromString(i.recording.endedAt, Qt::ISODateWithMs).toLocalTime();
    m_text->setText(tr("<b>Step %1: the static recording was interrupted.</b> Recording %2 stopped %3 after %4 of the planned "
                       "%5%6. Choose how the step goes on.")
                        .arg(position)
                        .arg(i.recording.id)
                        .arg(ended.isValid() ? tr("at %1 (local time)").arg(ended.toString(QStringLiteral("yyyy-MM-dd HH:mm"))) : QString())
                        .arg(units::formatDuration(i.recordedSeconds), units::formatDuration(i.plannedSeconds))
                        .arg(i.recording.error.isEmpty() ? QString() : tr(" (%1)").arg(i.recording.error.toHtmlEscaped())));
}

} // namespace imulab::ui
