#pragma once

#include "procedure/SixPositionRun.h"

#include <QPointer>
#include <QWizard>

#include <optional>

namespace imulab::ui {

class DevicePanel;
class SixPositionSetupPage;
class SixPositionPositionsPage;
class SixPositionResultPage;

/// The guided six-position static test (paper §3.1, §4.2): set-up, the six positions with a live
/// gravity readout, and the result saved as the step's calibration. Non-modal; closing it stops the
/// acquisition at once and keeps what was acquired (reopening the step resumes).
class SixPositionWizard : public QWizard
{
    Q_OBJECT
public:
    enum PageId { SetupPage, PositionsPage, ResultPage };

    explicit SixPositionWizard(QWidget *parent = nullptr);
    ~SixPositionWizard() override;

    [[nodiscard]] procedure::SixPositionRun *run() const { return m_run; }
    [[nodiscard]] SixPositionSetupPage *setupPage() const { return m_setup; }
    [[nodiscard]] SixPositionPositionsPage *positionsPage() const { return m_positions; }
    [[nodiscard]] SixPositionResultPage *resultPage() const { return m_result; }

    /// For demonstrations and tests: a virtual unit with this error model instead of a preset.
    void setVirtualModel(const sim::ImuModel &model);
    [[nodiscard]] std::optional<sim::ImuModel> virtualModel() const { return m_model; }
    /// Pacing of the virtual unit: 1 = real time, 0 = as fast as the wizard takes the data.
    void setSourceSpeed(double speed) { m_speed = speed; }
    [[nodiscard]] double sourceSpeed() const { return m_speed; }

    /// The Live tab's device panel: its connected source (serial port, replay, capture) can drive the
    /// wizard instead of the virtual IMU. A disconnect pauses the run; a reconnect goes on.
    void setDevicePanel(DevicePanel *panel);
    [[nodiscard]] DevicePanel *devicePanel() const;

    void done(int result) override;

private:
    procedure::SixPositionRun *m_run;
    SixPositionSetupPage *m_setup;
    SixPositionPositionsPage *m_positions;
    SixPositionResultPage *m_result;
    QPointer<DevicePanel> m_device;
    std::optional<sim::ImuModel> m_model;
    double m_speed = 1.0;
};

} // namespace imulab::ui
