#pragma once

#include "sim/ImuModel.h"
#include "store/Entities.h"

#include <QWizardPage>

class QCheckBox;
class QRadioButton;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace imulab::acquisition {
class DeviceProbe;
} // namespace imulab::acquisition

namespace imulab::procedure {
struct SixPositionSettings;
} // namespace imulab::procedure

namespace imulab::ui {

class DevicePanel;
class SixPositionWizard;

/// Set-up: the unit, session and step; dwell; local gravity from latitude and height, or entered;
/// the warm-up reminder with an optional countdown; the thresholds (defaults from the sensor's noise);
/// the virtual unit and the demo time factor.
class SixPositionSetupPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit SixPositionSetupPage(SixPositionWizard *wizard);

    void initializePage() override;
    bool validatePage() override;
    /// Thresholds from the noise of the unit's model.
    void applySensorDefaults();
    [[nodiscard]] procedure::SixPositionSettings settings() const;
    [[nodiscard]] double gravity() const; ///< m/s², as used
    [[nodiscard]] sim::ImuModel model() const;
    /// The lab database the step lives in (the main window's open one).
    void setDatabasePath(const QString &path);
    /// The unit the bench is on (the record panel's), so that no stray unit is created; empty: kept.
    void setUnitSerial(const QString &serial);
    /// The campaign step the run belongs to (opened from the Campaign tab): its unit's session and
    /// the step's kind are chosen; false when the session is not among the unit's.
    bool setCampaignStep(qint64 sessionId, store::StepKind kind);
    /// The bench device the run can use instead of the virtual IMU; chosen by default when connected.
    void setDevicePanel(DevicePanel *panel);
    void setUseDevice(bool on);
    [[nodiscard]] bool usesDevice() const;
    [[nodiscard]] acquisition::DeviceProbe *probe() const { return m_probe; }

private:
    void refreshSessions();
    void updateGravity();
    void updateDemo();
    void tickWarmup();
    void updateSource();

    SixPositionWizard *m_wizard;
    QLineEdit *m_database, *m_serial;
    QComboBox *m_session, *m_step, *m_preset;
    QSpinBox *m_seed, *m_warmupMinutes;
    QDoubleSpinBox *m_dwell, *m_timeFactor, *m_latitude, *m_height, *m_gravity;
    QDoubleSpinBox *m_stillThreshold, *m_maxTilt, *m_dwellTilt, *m_settle;
    QCheckBox *m_enterGravity, *m_fixedOrder, *m_autoStart;
    QLabel *m_gravityLabel, *m_demoLabel, *m_warmupLabel, *m_error;
    QPushButton *m_warmupButton;
    QTimer *m_warmupTimer;
    QRadioButton *m_useVirtual, *m_useDevice;
    QLabel *m_deviceLabel;
    QPushButton *m_deviceConnect;
    QWidget *m_virtualBox;
    DevicePanel *m_devicePanel = nullptr;
    acquisition::DeviceProbe *m_probe;
    qint64 m_warmupEnd = 0;
};

} // namespace imulab::ui
