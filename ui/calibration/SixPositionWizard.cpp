#include "calibration/SixPositionWizard.h"

#include "calibration/SixPositionPositionsPage.h"
#include "calibration/SixPositionResultPage.h"
#include "calibration/SixPositionSetupPage.h"
#include "devices/DevicePanel.h"

namespace imulab::ui {

SixPositionWizard::SixPositionWizard(QWidget *parent) : QWizard(parent), m_run(new procedure::SixPositionRun(this))
{
    setObjectName(QStringLiteral("sixPositionWizard"));
    setWindowTitle(tr("Six-position calibration"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage);
    setOption(QWizard::NoCancelButtonOnLastPage);
    m_setup = new SixPositionSetupPage(this);
    m_positions = new SixPositionPositionsPage(this);
    m_result = new SixPositionResultPage(this);
    setPage(SetupPage, m_setup);
    setPage(PositionsPage, m_positions);
    setPage(ResultPage, m_result);
    setStartId(SetupPage);
    resize(1200, 860);
}

SixPositionWizard::~SixPositionWizard() { m_run->stop(); }

void SixPositionWizard::setVirtualModel(const sim::ImuModel &model)
{
    m_model = model;
    m_setup->applySensorDefaults();
}

void SixPositionWizard::setDevicePanel(DevicePanel *panel)
{
    if (m_device)
        disconnect(m_device, nullptr, this, nullptr);
    m_device = panel;
    m_setup->setDevicePanel(panel);
    if (!panel)
        return;
    connect(panel, &DevicePanel::sourceStarted, this, [this](io::ImuSource *src, const QJsonObject &description) {
        if (m_run->isOpen() && m_run->settings().source == procedure::SixPositionSettings::Source::Device)
            m_run->attachDevice(src, description);
    });
    connect(panel, &DevicePanel::sourceStopped, this, [this] { m_run->attachDevice(nullptr, {}); });
}

DevicePanel *SixPositionWizard::devicePanel() const { return m_device; }

void SixPositionWizard::done(int result)
{
    // Cancel at once: the source stops, the recording closes, the acquired positions stay stored.
    m_run->stop();
    QWizard::done(result);
}

} // namespace imulab::ui
