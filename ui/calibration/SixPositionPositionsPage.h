#pragma once

#include <QWizardPage>

#include <array>

class QLabel;
class QPushButton;
class QTimer;

namespace imulab::ui {

class FixtureControl;
class LiveReadout;
class PoseTile;
class SixPositionWizard;

/// The six positions: tiles with their state, the live readout (refreshed at 20 Hz), why the wizard
/// waits, the disturbance choices, and the virtual fixture. Complete once all six are acquired.
class SixPositionPositionsPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit SixPositionPositionsPage(SixPositionWizard *wizard);

    void initializePage() override;
    void cleanupPage() override;
    [[nodiscard]] bool isComplete() const override;

    [[nodiscard]] PoseTile *tile(int index) const { return m_tiles[std::size_t(index)]; }
    [[nodiscard]] LiveReadout *readout() const { return m_readout; }
    [[nodiscard]] FixtureControl *fixture() const { return m_fixture; }
    [[nodiscard]] QString statusText() const;
    /// Refreshes the readout and the tiles now (the timer calls it).
    void refresh();

private:
    void onStoredPosesLoaded(int count);
    void onChanged();
    void onDisturbance(int index, double t);

    SixPositionWizard *m_wizard;
    std::array<PoseTile *, 6> m_tiles{};
    LiveReadout *m_readout;
    FixtureControl *m_fixture;
    QLabel *m_demo, *m_status, *m_count, *m_disturbance, *m_message;
    QPushButton *m_start, *m_continue, *m_exclude, *m_restart, *m_pause;
    QTimer *m_timer;
};

} // namespace imulab::ui
