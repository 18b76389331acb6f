#include "calibration/SixPositionSetupPage.h"
#include "lab/DisplayNames.h"

#include "acquisition/DeviceProbe.h"
#include "calibration/PoseTile.h"
#include "calibration/SixPositionWizard.h"
#include "devices/DevicePanel.h"
#include "sim/Presets.h"
#include "store/Database.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "units/Gravity.h"
#include "units/Units.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTimer>

#include <cmath>

namespace imulab::ui {

namespace {
QDoubleSpinBox *spin(QWidget *parent, const QString &name, double min, double max, int decimals, double value,
                     const QString &suffix)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setObjectName(name);
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}
} // namespace

SixPositionSetupPage::SixPositionSetupPage(SixPositionWizard *wizard) : QWizardPage(wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("setupPage"));
    setTitle(tr("Set-up"));
    setSubTitle(tr("Six-position static test (De Pasquale & Somà 2010, §3.1, §4.2): each axis up and down on a "
                   "levelled plate."));
    auto *outer = new QHBoxLayout(this);
    auto *left = new QVBoxLayout, *right = new QVBoxLayout;
    outer->addLayout(left, 1);
    outer->addLayout(right, 1);

    auto *unitBox = new QGroupBox(tr("Unit and session"), this);
    auto *uf = new QFormLayout(unitBox);
    m_database = new QLineEdit(store::defaultDatabasePath(), unitBox);
    m_database->setObjectName(QStringLiteral("databasePath"));
    m_serial = new QLineEdit(QStringLiteral("SIM-0001"), unitBox);
    m_serial->setObjectName(QStringLiteral("unitSerial"));
    m_session = new QComboBox(unitBox);
    m_session->setObjectName(QStringLiteral("session"));
    m_step = new QComboBox(unitBox);
    m_step->setObjectName(QStringLiteral("step"));
    m_step->addItem(tr("Six-position (before vibration)"), int(store::StepKind::SixPosition));
    m_step->addItem(tr("Six-position (after vibration)"), int(store::StepKind::SixPositionAfter));
    uf->addRow(tr("Database:"), m_database);
    uf->addRow(tr("Unit serial:"), m_serial);
    uf->addRow(tr("Session:"), m_session);
    uf->addRow(tr("Step:"), m_step);
    left->addWidget(unitBox);
    connect(m_serial, &QLineEdit::editingFinished, this, &SixPositionSetupPage::refreshSessions);
    connect(m_database, &QLineEdit::editingFinished, this, &SixPositionSetupPage::refreshSessions);

    auto *srcBox = new QGroupBox(tr("Source"), this);
    auto *sv = new QVBoxLayout(srcBox);
    m_useDevice = new QRadioButton(tr("Bench device (the Live tab's connection: serial port, replay, capture)"), srcBox);
    m_useDevice->setObjectName(QStringLiteral("useDevice"));
    m_useVirtual = new QRadioButton(tr("Virtual IMU (built in, turned by a fixture control)"), srcBox);
    m_useVirtual->setObjectName(QStringLiteral("useVirtual"));
    m_useVirtual->setChecked(true);
    sv->addWidget(m_useDevice);
    auto *deviceRow = new QHBoxLayout;
    deviceRow->setContentsMargins(20, 0, 0, 0);
    m_deviceLabel = new QLabel(srcBox);
    m_deviceLabel->setObjectName(QStringLiteral("deviceLabel"));
    m_deviceLabel->setWordWrap(true);
    m_deviceLabel->setToolTip(tr("The device's state, its sample rate measured from the samples' times, and the "
                                 "accelerometer noise (largest per-axis standard deviation over the last 2 s)"));
    m_deviceConnect = new QPushButton(tr("Connect"), srcBox);
    m_deviceConnect->setObjectName(QStringLiteral("deviceConnect"));
    m_deviceConnect->setToolTip(tr("Connect the device chosen on the Live tab"));
    deviceRow->addWidget(m_deviceLabel, 1);
    deviceRow->addWidget(m_deviceConnect);
    sv->addLayout(deviceRow);
    sv->addWidget(m_useVirtual);
    m_virtualBox = new QWidget(srcBox);
    auto *sf = new QFormLayout(m_virtualBox);
    sf->setContentsMargins(20, 0, 0, 0);
    m_preset = new QComboBox(m_virtualBox);
    m_preset->setObjectName(QStringLiteral("preset"));
    for (const QString &n : sim::presetNames())
        m_preset->addItem(n, n);
    m_preset->setCurrentIndex(m_preset->findData(sim::defaultPresetName()));
    m_seed = new QSpinBox(m_virtualBox);
    m_seed->setObjectName(QStringLiteral("seed"));
    m_seed->setRange(1, 1000000);
    sf->addRow(tr("Preset:"), m_preset);
    sf->addRow(tr("Seed:"), m_seed);
    sv->addWidget(m_virtualBox);
    auto *tf0 = new QFormLayout;
    m_timeFactor = spin(srcBox, QStringLiteral("timeFactor"), 1, 100000, 0, 1, QString());
    m_timeFactor->setPrefix(QStringLiteral("×"));
    m_timeFactor->setToolTip(tr("Demo only: divides the dwell so that a 20 min position takes seconds"));
    m_demoLabel = new QLabel(srcBox);
    m_demoLabel->setObjectName(QStringLiteral("demoLabel"));
    m_demoLabel->setWordWrap(true);
    tf0->addRow(tr("Demo time factor:"), m_timeFactor);
    tf0->addRow(m_demoLabel);
    sv->addLayout(tf0);
    left->addWidget(srcBox);
    m_probe = new acquisition::DeviceProbe(this);
    connect(m_probe, &acquisition::DeviceProbe::updated, this, &SixPositionSetupPage::updateSource);
    connect(m_useDevice, &QRadioButton::toggled, this, [this] {
        updateSource();
        applySensorDefaults();
    });
    connect(m_deviceConnect, &QPushButton::clicked, this, [this] {
        if (m_devicePanel)
            m_devicePanel->connectDevice();
    });
    connect(m_preset, &QComboBox::currentIndexChanged, this, &SixPositionSetupPage::applySensorDefaults);
    connect(m_timeFactor, &QDoubleSpinBox::valueChanged, this, &SixPositionSetupPage::updateDemo);

    auto *warm = new QGroupBox(tr("Warm-up"), this);
    auto *wf = new QFormLayout(warm);
    auto *reminder = new QLabel(tr("Power the unit for about 1 h before the test, as the paper does, so that its "
                                   "temperature and bias have settled."),
                                warm);
    reminder->setWordWrap(true);
    wf->addRow(reminder);
    m_warmupMinutes = new QSpinBox(warm);
    m_warmupMinutes->setObjectName(QStringLiteral("warmupMinutes"));
    m_warmupMinutes->setRange(1, 600);
    m_warmupMinutes->setValue(60);
    m_warmupMinutes->setSuffix(tr(" min"));
    m_warmupButton = new QPushButton(tr("Start countdown"), warm);
    m_warmupButton->setObjectName(QStringLiteral("warmupButton"));
    auto *wrow = new QHBoxLayout;
    wrow->addWidget(m_warmupMinutes);
    wrow->addWidget(m_warmupButton);
    wf->addRow(tr("Countdown (optional):"), wrow);
    m_warmupLabel = new QLabel(tr("No countdown running"), warm);
    m_warmupLabel->setObjectName(QStringLiteral("warmupLabel"));
    wf->addRow(m_warmupLabel);
    left->addWidget(warm);
    left->addStretch(1);
    m_warmupTimer = new QTimer(this);
    m_warmupTimer->setInterval(1000);
    connect(m_warmupTimer, &QTimer::timeout, this, &SixPositionSetupPage::tickWarmup);
    connect(m_warmupButton, &QPushButton::clicked, this, [this] {
        if (m_warmupTimer->isActive()) {
            m_warmupTimer->stop();
            m_warmupButton->setText(tr("Start countdown"));
            m_warmupLabel->setText(tr("Countdown stopped"));
            return;
        }
        m_warmupEnd = QDateTime::currentMSecsSinceEpoch() + qint64(m_warmupMinutes->value()) * 60000;
        m_warmupTimer->start();
        m_warmupButton->setText(tr("Stop countdown"));
        tickWarmup();
    });

    auto *dwellBox = new QGroupBox(tr("Dwell and gravity"), this);
    auto *df = new QFormLayout(dwellBox);
    m_dwell = spin(dwellBox, QStringLiteral("dwellMinutes"), 0.05, 600, 2, 20, tr(" min"));
    m_dwell->setToolTip(tr("Data per position; the paper uses 20 min"));
    df->addRow(tr("Dwell per position:"), m_dwell);
    connect(m_dwell, &QDoubleSpinBox::valueChanged, this, &SixPositionSetupPage::updateDemo);
    m_latitude = spin(dwellBox, QStringLiteral("latitude"), -90, 90, 4, units::kTorinoLatitudeDeg, tr(" °"));
    m_height = spin(dwellBox, QStringLiteral("height"), -500, 9000, 1, units::kTorinoHeightM, tr(" m"));
    df->addRow(tr("Latitude:"), m_latitude);
    df->addRow(tr("Height above the ellipsoid:"), m_height);
    m_enterGravity = new QCheckBox(tr("Enter local g (e.g. from a gravity survey)"), dwellBox);
    m_enterGravity->setObjectName(QStringLiteral("enterGravity"));
    m_gravity = spin(dwellBox, QStringLiteral("gravity"), 9.76, 9.84, 6, 9.80665, tr(" m/s²"));
    m_gravity->setEnabled(false);
    df->addRow(m_enterGravity);
    df->addRow(tr("Local g:"), m_gravity);
    m_gravityLabel = new QLabel(dwellBox);
    m_gravityLabel->setObjectName(QStringLiteral("gravityLabel"));
    df->addRow(m_gravityLabel);
    right->addWidget(dwellBox);
    connect(m_latitude, &QDoubleSpinBox::valueChanged, this, &SixPositionSetupPage::updateGravity);
    connect(m_height, &QDoubleSpinBox::valueChanged, this, &SixPositionSetupPage::updateGravity);
    connect(m_gravity, &QDoubleSpinBox::valueChanged, this, &SixPositionSetupPage::updateGravity);
    connect(m_enterGravity, &QCheckBox::toggled, this, [this](bool on) {
        m_gravity->setEnabled(on);
        updateGravity();
    });

    auto *thr = new QGroupBox(tr("Thresholds"), this);
    auto *tf = new QFormLayout(thr);
    m_stillThreshold = spin(thr, QStringLiteral("stillThreshold"), 0.001, 1000, 3, 4, tr(" mm/s²"));
    m_stillThreshold->setToolTip(tr("Still when the moving standard deviation (1 s) of every axis is below this"));
    m_settle = spin(thr, QStringLiteral("settle"), 0, 120, 1, 2, tr(" s"));
    m_maxTilt = spin(thr, QStringLiteral("maxTilt"), 0.01, 20, 2, 1, tr(" °"));
    m_dwellTilt = spin(thr, QStringLiteral("dwellTilt"), 0.001, 5, 3, 0.05, tr(" °"));
    tf->addRow(tr("Stillness (σ):"), m_stillThreshold);
    tf->addRow(tr("Still for:"), m_settle);
    tf->addRow(tr("Level to start (tilt ≤):"), m_maxTilt);
    tf->addRow(tr("Tilt change during the dwell ≤:"), m_dwellTilt);
    auto *defaults = new QPushButton(tr("Defaults from the sensor's noise"), thr);
    defaults->setObjectName(QStringLiteral("sensorDefaults"));
    connect(defaults, &QPushButton::clicked, this, &SixPositionSetupPage::applySensorDefaults);
    tf->addRow(defaults);
    m_fixedOrder = new QCheckBox(tr("Fixed order (+x, −x, +y, −y, +z, −z)"), thr);
    m_fixedOrder->setObjectName(QStringLiteral("fixedOrder"));
    m_autoStart = new QCheckBox(tr("Start each position by itself once still and level"), thr);
    m_autoStart->setObjectName(QStringLiteral("autoStart"));
    m_autoStart->setChecked(true);
    tf->addRow(m_fixedOrder);
    tf->addRow(m_autoStart);
    right->addWidget(thr);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("setupError"));
    m_error->setStyleSheet(QStringLiteral("color: #c04040"));
    m_error->setWordWrap(true);
    right->addWidget(m_error);
    right->addStretch(1);

    applySensorDefaults();
    updateGravity();
    updateDemo();
    updateSource();
}

void SixPositionSetupPage::initializePage() { refreshSessions(); }

sim::ImuModel SixPositionSetupPage::model() const
{
    if (m_wizard->virtualModel())
        return *m_wizard->virtualModel();
    return sim::preset(m_preset->currentData().toString()).value_or(*sim::preset(sim::defaultPresetName()));
}

void SixPositionSetupPage::applySensorDefaults()
{
    if (usesDevice()) {
        // The real unit's noise, measured while it stands still; nothing to go on before that.
        const double sigma = m_probe->accelNoise();
        if (sigma <= 0 || m_probe->rate() <= 0) {
            m_error->setText(tr("Hold the unit still for 2 s with the device connected, then press \"Defaults from "
                                "the sensor's noise\""));
            return;
        }
        const auto c = calibration::ProcedureConfig::forSensor(sigma, 0, m_probe->rate(), gravity());
        m_stillThreshold->setValue(c.stillThreshold * 1e3);
        m_dwellTilt->setValue(c.dwellTiltDeg);
        m_maxTilt->setValue(c.maxTiltDeg);
        m_settle->setValue(c.settleSeconds);
        m_error->clear();
        return;
    }
    const sim::ImuModel m = model();
    const double sigma = m.accel.noise.whiteNoise * std::sqrt(m.sampleRate);
    const auto c = calibration::ProcedureConfig::forSensor(sigma, m.accel.resolution, m.sampleRate, gravity());
    m_stillThreshold->setValue(c.stillThreshold * 1e3);
    m_dwellTilt->setValue(c.dwellTiltDeg);
    m_maxTilt->setValue(c.maxTiltDeg);
    m_settle->setValue(c.settleSeconds);
}

double SixPositionSetupPage::gravity() const
{
    if (m_enterGravity && m_enterGravity->isChecked())
        return m_gravity->value();
    return units::normalGravity(m_latitude->value() * units::kDegree, m_height->value());
}

void SixPositionSetupPage::updateGravity()
{
    m_gravityLabel->setText(m_enterGravity->isChecked()
                                ? tr("Using the entered g = %1 m/s²").arg(gravity(), 0, 'f', 6)
                                : tr("Normal gravity at %1°, %2 m: g = %3 m/s²")
                                      .arg(m_latitude->value(), 0, 'f', 4)
                                      .arg(m_height->value(), 0, 'f', 1)
                                      .arg(gravity(), 0, 'f', 6));
}

void SixPositionSetupPage::updateDemo()
{
    const double f = m_timeFactor->value();
    if (f == 1.0) {
        m_demoLabel->setText(tr("Real time: each position dwells for the full time."));
        m_demoLabel->setStyleSheet(QString());
    } else {
        m_demoLabel->setText(tr("DEMO time factor ×%1: a %2 dwell takes %3 of data. Not for qualification.")
                                 .arg(f, 0, 'f', 0)
                                 .arg(formatRemaining(m_dwell->value() * 60))
                                 .arg(formatRemaining(m_dwell->value() * 60 / f)));
        m_demoLabel->setStyleSheet(QStringLiteral("color: white; background: #c04040; padding: 3px; font-weight: bold"));
    }
}

void SixPositionSetupPage::tickWarmup()
{
    const qint64 left = m_warmupEnd - QDateTime::currentMSecsSinceEpoch();
    if (left <= 0) {
        m_warmupTimer->stop();
        m_warmupButton->setText(tr("Start countdown"));
        m_warmupLabel->setText(tr("Warm-up complete"));
        return;
    }
    m_warmupLabel->setText(tr("Warm-up: %1 left").arg(formatRemaining(double(left) / 1000.0)));
}

void SixPositionSetupPage::refreshSessions()
{
    const qint64 keep = m_session->currentData().toLongLong();
    m_session->clear();
    m_session->addItem(tr("New session (the paper's steps)"), qint64(0));
    if (!QFileInfo::exists(m_database->text()))
        return;
    QString error;
    store::OpenOptions o;
    o.create = false;
    o.migrate = false;
    o.recover = false;
    auto c = store::Connection::open(m_database->text(), o, &error);
    if (!c)
        return;
    const auto unit = store::UnitRepository(*c, store::defaultActor()).bySerial(m_serial->text().trimmed());
    if (!unit)
        return;
    store::SessionFilter f;
    f.unitId = unit->id;
    for (const auto &s : store::SessionRepository(*c, store::defaultActor()).list(f))
        m_session->addItem(tr("Session %1 (%2, %3)").arg(s.id).arg(statusName(s.status), s.createdAt.left(10)), s.id);
    const int i = m_session->findData(keep);
    // Resuming is the common case: the newest session of the unit is preselected.
    m_session->setCurrentIndex(i > 0 ? i : m_session->count() - 1);
}

procedure::SixPositionSettings SixPositionSetupPage::settings() const
{
    procedure::SixPositionSettings s;
    s.databasePath = m_database->text();
    s.unitSerial = m_serial->text().trimmed();
    s.sessionId = m_session->currentData().toLongLong();
    s.stepKind = static_cast<store::StepKind>(m_step->currentData().toInt());
    s.model = model();
    s.seed = std::uint64_t(m_seed->value());
    s.sourceSpeed = m_wizard->sourceSpeed();
    auto &c = s.procedure;
    if (usesDevice()) {
        s.source = procedure::SixPositionSettings::Source::Device;
        s.deviceDescription = m_devicePanel ? m_devicePanel->description() : QJsonObject();
        s.deviceRate = m_probe->rate();
        c = calibration::ProcedureConfig::forSensor(m_probe->accelNoise(), 0, s.deviceRate, gravity());
    } else {
        const double sigma = s.model.accel.noise.whiteNoise * std::sqrt(s.model.sampleRate);
        c = calibration::ProcedureConfig::forSensor(sigma, s.model.accel.resolution, s.model.sampleRate, gravity());
    }
    c.dwellSeconds = m_dwell->value() * 60;
    c.timeFactor = m_timeFactor->value();
    c.stillThreshold = m_stillThreshold->value() * 1e-3;
    c.settleSeconds = m_settle->value();
    c.maxTiltDeg = m_maxTilt->value();
    c.dwellTiltDeg = m_dwellTilt->value();
    c.fixedOrder = m_fixedOrder->isChecked();
    c.autoStart = m_autoStart->isChecked();
    s.latitude = m_latitude->value() * units::kDegree;
    return s;
}

bool SixPositionSetupPage::validatePage()
{
    if (m_serial->text().trimmed().isEmpty()) {
        m_error->setText(tr("Enter the unit's serial number"));
        return false;
    }
    if (usesDevice() && (!m_devicePanel || !m_devicePanel->isConnected())) {
        m_error->setText(tr("Connect the bench device first (Live tab, or Connect above), or choose the virtual IMU"));
        return false;
    }
    if (usesDevice() && m_probe->rate() <= 0) {
        m_error->setText(tr("Waiting for the device's first second of samples, to measure its rate"));
        return false;
    }
    QString error;
    if (!m_wizard->run()->open(settings(), &error)) {
        m_error->setText(tr("Cannot open the step: %1").arg(error));
        return false;
    }
    if (usesDevice())
        m_wizard->run()->attachDevice(m_devicePanel->source(), m_devicePanel->description());
    m_error->clear();
    return true;
}

void SixPositionSetupPage::setDevicePanel(DevicePanel *panel)
{
    if (m_devicePanel)
        disconnect(m_devicePanel, nullptr, this, nullptr);
    m_devicePanel = panel;
    if (panel) {
        connect(panel, &DevicePanel::sourceStarted, this, [this](io::ImuSource *src, const QJsonObject &) {
            m_probe->watch(src);
        });
        connect(panel, &DevicePanel::sourceStopped, this, [this] { m_probe->watch(nullptr); });
        connect(panel, &DevicePanel::stateChanged, this, &SixPositionSetupPage::updateSource);
        connect(panel, &QObject::destroyed, this, [this] {
            m_devicePanel = nullptr;
            m_probe->watch(nullptr);
            updateSource();
        });
        m_probe->watch(panel->source());
        // A technician with a unit connected means to calibrate that unit, not the virtual one.
        const QString kind = panel->description().value(QStringLiteral("kind")).toString();
        setUseDevice(panel->isConnected() && kind != QLatin1String("virtual"));
    }
    updateSource();
}

void SixPositionSetupPage::setUseDevice(bool on) { (on ? m_useDevice : m_useVirtual)->setChecked(true); }

bool SixPositionSetupPage::usesDevice() const { return m_useDevice && m_useDevice->isChecked(); }

void SixPositionSetupPage::updateSource()
{
    const bool device = usesDevice();
    m_virtualBox->setEnabled(!device);
    m_useDevice->setEnabled(m_devicePanel != nullptr);
    m_deviceConnect->setVisible(m_devicePanel && !m_devicePanel->isConnected());
    if (!m_devicePanel) {
        m_deviceLabel->setText(tr("No bench device in this window"));
        return;
    }
    if (!m_devicePanel->isConnected()) {
        m_deviceLabel->setText(tr("Not connected: choose the port on the Live tab and connect"));
        return;
    }
    const QJsonObject d = m_devicePanel->description();
    QString what = d.value(QStringLiteral("kind")).toString();
    if (d.contains(QStringLiteral("port")))
        what = tr("%1 on %2 (%3)").arg(what, d.value(QStringLiteral("port")).toString(),
                                       d.value(QStringLiteral("protocol")).toString());
    else if (d.contains(QStringLiteral("file")))
        what = tr("%1 of %2").arg(what, QFileInfo(d.value(QStringLiteral("file")).toString()).fileName());
    else if (d.contains(QStringLiteral("recording")))
        what = tr("%1 of recording %2").arg(what).arg(d.value(QStringLiteral("recording")).toInteger());
    else if (d.contains(QStringLiteral("preset")))
        what = tr("%1 preset %2").arg(what, d.value(QStringLiteral("preset")).toString());
    const double sigma = m_probe->accelNoise();
    m_deviceLabel->setText(tr("%1: %2, %3, accelerometer noise %4")
                               .arg(what, m_devicePanel->stateText(),
                                    m_probe->rate() > 0 ? tr("%1 Hz").arg(m_probe->rate(), 0, 'f', 0) : tr("rate not measured yet"),
                                    sigma > 0 ? tr("σ = %1 mm/s²").arg(sigma * 1e3, 0, 'f', 2) : tr("not measured yet")));
}

void SixPositionSetupPage::setDatabasePath(const QString &path)
{
    m_database->setText(path);
    refreshSessions();
}

bool SixPositionSetupPage::setCampaignStep(qint64 sessionId, store::StepKind kind)
{
    const int session = m_session->findData(sessionId);
    const int step = m_step->findData(int(kind));
    if (session < 0 || step < 0)
        return false;
    m_session->setCurrentIndex(session);
    m_step->setCurrentIndex(step);
    return true;
}

void SixPositionSetupPage::setUnitSerial(const QString &serial)
{
    if (serial.trimmed().isEmpty())
        return;
    m_serial->setText(serial.trimmed());
    refreshSessions();
}

} // namespace imulab::ui
