#include "calibration/SixPositionPositionsPage.h"

#include "calibration/FixtureControl.h"
#include "calibration/LiveReadout.h"
#include "calibration/PoseTile.h"
#include "calibration/SixPositionWizard.h"
#include "io/SimulatedSource.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace imulab::ui {

using calibration::SixPositionProcedure;

SixPositionPositionsPage::SixPositionPositionsPage(SixPositionWizard *wizard) : QWizardPage(wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("positionsPage"));
    setTitle(tr("Positions"));
    setSubTitle(tr("Turn the unit so that each face points up, in any order; hold it still and level. Each "
                   "position starts by itself and the tiles show its state."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Compute and save"));
    auto *outer = new QVBoxLayout(this);
    m_demo = new QLabel(this);
    m_demo->setObjectName(QStringLiteral("demoBanner"));
    m_demo->setStyleSheet(QStringLiteral("color: white; background: #c04040; padding: 4px; font-weight: bold"));
    m_demo->setAlignment(Qt::AlignCenter);
    outer->addWidget(m_demo);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("status"));
    QFont f = m_status->font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    f.setBold(true);
    m_status->setFont(f);
    m_status->setWordWrap(true);
    outer->addWidget(m_status);
    m_count = new QLabel(this);
    m_count->setObjectName(QStringLiteral("count"));
    m_count->setWordWrap(true);
    outer->addWidget(m_count);

    auto *middle = new QHBoxLayout;
    outer->addLayout(middle, 1);
    auto *tiles = new QGridLayout;
    for (int i = 0; i < 6; ++i) {
        auto *t = new PoseTile(calibration::Orientation::fromIndex(i), this);
        // +x −x in the first column, +y −y in the second, +z −z in the third.
        tiles->addWidget(t, i % 2, i / 2);
        m_tiles[std::size_t(i)] = t;
        connect(t, &PoseTile::redoRequested, this, [this](int index) {
            if (auto *p = m_wizard->run()->procedure())
                p->redo(index);
        });
    }
    middle->addLayout(tiles, 3);
    auto *side = new QVBoxLayout;
    middle->addLayout(side, 2);
    auto *readoutBox = new QGroupBox(tr("Live gravity"), this);
    auto *rl = new QVBoxLayout(readoutBox);
    m_readout = new LiveReadout(readoutBox);
    rl->addWidget(m_readout);
    side->addWidget(readoutBox);
    m_fixture = new FixtureControl(this);
    side->addWidget(m_fixture);
    side->addStretch(1);

    m_disturbance = new QLabel(this);
    m_disturbance->setObjectName(QStringLiteral("disturbance"));
    m_disturbance->setStyleSheet(QStringLiteral("color: #c04040; font-weight: bold"));
    m_disturbance->setWordWrap(true);
    outer->addWidget(m_disturbance);
    auto *buttons = new QHBoxLayout;
    m_start = new QPushButton(tr("Start now"), this);
    m_start->setObjectName(QStringLiteral("startButton"));
    m_start->setToolTip(tr("Start the dwell of the position up without waiting for the settle time"));
    m_continue = new QPushButton(tr("Continue (keep the segment)"), this);
    m_continue->setObjectName(QStringLiteral("continueButton"));
    m_exclude = new QPushButton(tr("Exclude the segment"), this);
    m_exclude->setObjectName(QStringLiteral("excludeButton"));
    m_restart = new QPushButton(tr("Restart the position"), this);
    m_restart->setObjectName(QStringLiteral("restartButton"));
    m_pause = new QPushButton(tr("Stop now"), this);
    m_pause->setObjectName(QStringLiteral("pauseButton"));
    m_pause->setToolTip(tr("Stops acquiring at once: the position in progress is dropped, the positions done stay "
                           "(they are in the store). Press again to go on."));
    for (auto *b : {m_start, m_continue, m_exclude, m_restart, m_pause})
        buttons->addWidget(b);
    buttons->addStretch(1);
    outer->addLayout(buttons);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("message"));
    m_message->setWordWrap(true);
    outer->addWidget(m_message);

    connect(m_start, &QPushButton::clicked, this, [this] {
        auto *p = m_wizard->run()->procedure();
        QString why;
        if (p && !p->startNow(&why))
            m_message->setText(tr("Not started: %1").arg(why));
        // Debounce: one press, one start (a second press within a second does nothing).
        m_start->setEnabled(false);
        QTimer::singleShot(1000, m_start, [this] { onChanged(); });
    });
    connect(m_continue, &QPushButton::clicked, this, [this] {
        if (auto *p = m_wizard->run()->procedure())
            p->continueDwell();
    });
    connect(m_exclude, &QPushButton::clicked, this, [this] {
        if (auto *p = m_wizard->run()->procedure())
            p->excludeDisturbance();
    });
    connect(m_restart, &QPushButton::clicked, this, [this] {
        if (auto *p = m_wizard->run()->procedure())
            p->restartPose();
    });
    connect(m_pause, &QPushButton::clicked, this, [this] {
        auto *p = m_wizard->run()->procedure();
        if (!p)
            return;
        if (p->phase() == SixPositionProcedure::Phase::Paused)
            p->resume();
        else
            p->cancel();
    });
    m_timer = new QTimer(this);
    m_timer->setInterval(50); // 20 Hz readout
    connect(m_timer, &QTimer::timeout, this, &SixPositionPositionsPage::refresh);
}

void SixPositionPositionsPage::initializePage()
{
    procedure::SixPositionRun *run = m_wizard->run();
    auto *p = run->procedure();
    if (!p)
        return;
    connect(p, &SixPositionProcedure::changed, this, &SixPositionPositionsPage::onChanged, Qt::UniqueConnection);
    connect(p, &SixPositionProcedure::disturbanceDetected, this, &SixPositionPositionsPage::onDisturbance,
            Qt::UniqueConnection);
    connect(run, &procedure::SixPositionRun::message, m_message, &QLabel::setText, Qt::UniqueConnection);
    QString error;
    if (!run->start(&error))
        m_message->setText(tr("Cannot start the acquisition: %1").arg(error));
    // The fixture turns the virtual unit only; a real unit is turned by hand.
    m_fixture->setSource(run->source());
    m_fixture->setVisible(run->settings().source == procedure::SixPositionSettings::Source::Virtual);
    const auto &c = p->config();
    m_demo->setVisible(c.demo());
    m_demo->setText(tr("DEMO time factor ×%1: each position dwells %2 instead of %3 — not for qualification")
                        .arg(c.timeFactor, 0, 'f', 0)
                        .arg(formatRemaining(c.effectiveDwell()), formatRemaining(c.dwellSeconds)));
    connect(run, &procedure::SixPositionRun::storedPosesLoaded, this, &SixPositionPositionsPage::onStoredPosesLoaded,
            Qt::UniqueConnection);
    if (run->isLoading())
        m_message->setText(tr("Reading the positions acquired earlier from the store…"));
    else
        onStoredPosesLoaded(run->resumedPoses());
    m_timer->start();
    onChanged();
    refresh();
}

void SixPositionPositionsPage::onStoredPosesLoaded(int count)
{
    m_fixture->setSource(m_wizard->run()->source()); // started once the stored positions were back
    if (count > 0)
        m_message->setText(tr("Resumed: %n position(s) acquired earlier are in the store.", nullptr, count));
    else if (m_message->text() == tr("Reading the positions acquired earlier from the store…"))
        m_message->clear();
    onChanged();
}

void SixPositionPositionsPage::cleanupPage()
{
    m_timer->stop();
    m_wizard->run()->stop();
    m_fixture->setSource(nullptr);
}

bool SixPositionPositionsPage::isComplete() const
{
    const auto *p = m_wizard->run()->procedure();
    return p && p->phase() == SixPositionProcedure::Phase::Complete;
}

QString SixPositionPositionsPage::statusText() const { return m_status->text(); }

void SixPositionPositionsPage::onDisturbance(int index, double t)
{
    const auto *p = m_wizard->run()->procedure();
    const bool tilt = p && p->status().reason == calibration::WaitReason::Tilted;
    m_disturbance->setText((tilt ? tr("Tilt changed during %1 at %2 s.") : tr("Motion during %1 at %2 s."))
                               .arg(calibration::Orientation::fromIndex(index).name())
                               .arg(t, 0, 'f', 1)
                           + QLatin1Char(' ')
                           + tr("The segment is marked: continue with it, exclude it, or restart the position."));
}

void SixPositionPositionsPage::onChanged()
{
    const auto *p = m_wizard->run()->procedure();
    if (!p)
        return;
    const auto phase = p->phase();
    const bool disturbed = phase == SixPositionProcedure::Phase::Disturbed;
    m_continue->setVisible(disturbed);
    m_exclude->setVisible(disturbed);
    m_restart->setVisible(disturbed || phase == SixPositionProcedure::Phase::Acquiring);
    if (!disturbed)
        m_disturbance->clear();
    m_start->setEnabled(phase == SixPositionProcedure::Phase::Waiting
                        && (p->status().reason == calibration::WaitReason::Ready
                            || p->status().reason == calibration::WaitReason::Settling));
    m_pause->setText(phase == SixPositionProcedure::Phase::Paused ? tr("Go on") : tr("Stop now"));
    m_pause->setEnabled(phase != SixPositionProcedure::Phase::Complete);
    refresh();
    Q_EMIT completeChanged();
}

void SixPositionPositionsPage::refresh()
{
    const auto *p = m_wizard->run()->procedure();
    if (!p)
        return;
    const auto &s = p->status();
    const auto &c = p->config();
    m_readout->show(s, c);
    for (int i = 0; i < 6; ++i) {
        const auto state = p->poseState(i);
        QString detail;
        if (const auto a = p->acquired(i))
            detail = tr("%1 samples, tilt %2").arg(a->stats.n).arg(calibration::formatTilt(a->stats.tiltDeg));
        else if (state == calibration::PoseState::Acquiring && p->phase() == SixPositionProcedure::Phase::Disturbed)
            detail = tr("Disturbed: choose below");
        m_tiles[std::size_t(i)]->setState(state, s.remainingSeconds, detail);
    }
    using calibration::WaitReason;
    QString text;
    switch (p->phase()) {
    case SixPositionProcedure::Phase::Acquiring:
        text = tr("Acquiring %1: %2 of %3 — %4 left")
                   .arg(s.target ? s.target->name() : QString())
                   .arg(formatRemaining(s.acquiredSeconds), formatRemaining(c.effectiveDwell()),
                        formatRemaining(s.remainingSeconds));
        if (s.reason == WaitReason::Moving)
            text += QLatin1String(" · ") + tr("excluding until still again");
        break;
    case SixPositionProcedure::Phase::Disturbed:
        text = tr("Disturbed during %1: choose below").arg(s.target ? s.target->name() : QString());
        break;
    default:
        text = calibration::waitReasonText(s.reason);
        if (s.reason == WaitReason::WrongSide && s.target)
            text += QLatin1String(": ") + tr("%1 is up, %2 expected").arg(s.faceUp ? s.faceUp->name() : tr("no face"),
                                                                        s.target->name());
        else if (s.reason == WaitReason::AlreadyDone && s.faceUp)
            text = tr("%1 is already done: turn the next face up, or press Redo on its tile").arg(s.faceUp->name());
        else if (s.reason == WaitReason::Tilted && s.target)
            text += QLatin1String(": ") + tr("%1 from %2, at most %3").arg(calibration::formatTilt(s.tiltDeg), s.target->name(),
                                                                          calibration::formatTilt(c.maxTiltDeg));
        break;
    }
    m_status->setText(text);
    m_count->setText(tr("Positions acquired: %1 of 6 · still when σ < %2 mm/s² for %3 s · level within %4 · "
                        "tilt change during a dwell ≤ %5 · %6 order")
                         .arg(s.done)
                         .arg(c.stillThreshold * 1e3, 0, 'f', 2)
                         .arg(c.settleSeconds, 0, 'f', 1)
                         .arg(calibration::formatTilt(c.maxTiltDeg), calibration::formatTilt(c.dwellTiltDeg),
                              c.fixedOrder ? tr("fixed") : tr("any")));
}

} // namespace imulab::ui
