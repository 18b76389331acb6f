#include "devices/DevicePanel.h"

#include "acquisition/SourceHost.h"
#include "acquisition/StoredReplaySource.h"
#include "io/ReplaySource.h"
#include "io/SerialSource.h"
#include "io/SimulatedSource.h"
#include "io/protocol/FrameDecoder.h"
#include "lab/LabDatabase.h"
#include "live/LiveBuffer.h"
#include "sim/Presets.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QIntValidator>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <map>

Q_LOGGING_CATEGORY(lcDevice, "imulab.ui.device", QtInfoMsg)

namespace imulab::ui {

namespace {
/// The value channels a source delivers, by name, for the recording it may feed (RecordPanel).
QJsonArray channelNames(ChannelMask m)
{
    QJsonArray names;
    for (int c = 0; c < kValueChannels; ++c)
        if (m & valueChannelBit(c))
            names.append(QLatin1String(valueChannelName(c)));
    return names;
}
} // namespace


using State = io::ImuSource::State;

DevicePanel::DevicePanel(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_buffer(std::make_shared<live::LiveBuffer>(600, 2000)),
      m_host(new acquisition::SourceHost(this))
{
    setObjectName(QStringLiteral("devicePanel"));
    auto *box = new QGroupBox(tr("Device"), this);
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(box);
    auto *column = new QVBoxLayout(box);

    m_kind = new QComboBox(box);
    m_kind->setObjectName(QStringLiteral("sourceKind"));
    m_kind->addItem(tr("Virtual IMU"), DeviceSettings::kindKey(DeviceSettings::Kind::Virtual));
    m_kind->addItem(tr("Serial port"), DeviceSettings::kindKey(DeviceSettings::Kind::Serial));
    m_kind->addItem(tr("Replay of a stored recording"), DeviceSettings::kindKey(DeviceSettings::Kind::Replay));
    m_kind->addItem(tr("Replay of a raw capture file"), DeviceSettings::kindKey(DeviceSettings::Kind::Capture));
    m_kind->setToolTip(tr("Where the samples come from"));
    column->addWidget(m_kind);

    m_pages = new QStackedWidget(box);
    // virtual
    auto *virt = new QWidget(m_pages);
    auto *vf = new QFormLayout(virt);
    vf->setContentsMargins(0, 0, 0, 0);
    m_preset = new QComboBox(virt);
    m_preset->setObjectName(QStringLiteral("preset"));
    for (const QString &name : sim::presetNames()) {
        const auto m = sim::preset(name);
        m_preset->addItem(tr("%1 (%2 Hz)").arg(name).arg(m ? m->sampleRate : 0), name);
        if (m)
            m_preset->setItemData(m_preset->count() - 1, m->description, Qt::ToolTipRole);
    }
    m_damaged = new QCheckBox(tr("After vibration"), virt);
    m_damaged->setObjectName(QStringLiteral("damaged"));
    m_damaged->setToolTip(tr("The preset with the changes the paper measured after the vibration campaign "
                             "(bias shifts, scale factors, wider bias-instability region)"));
    vf->addRow(tr("Preset:"), m_preset);
    vf->addRow(QString(), m_damaged);
    m_pages->addWidget(virt);
    // serial
    auto *serial = new QWidget(m_pages);
    auto *sf = new QFormLayout(serial);
    sf->setContentsMargins(0, 0, 0, 0);
    m_port = new QComboBox(serial);
    m_port->setObjectName(QStringLiteral("port"));
    m_port->setEditable(true);
    m_port->setToolTip(tr("An enumerated port, or type a path (pseudo-terminals and socat links are not listed)"));
    m_port->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0"));
    auto *refresh = new QToolButton(serial);
    refresh->setText(tr("↻"));
    refresh->setToolTip(tr("List the serial ports again"));
    connect(refresh, &QToolButton::clicked, this, &DevicePanel::refreshPorts);
    auto *portRow = new QHBoxLayout;
    portRow->addWidget(m_port, 1);
    portRow->addWidget(refresh);
    m_protocol = new QComboBox(serial);
    m_protocol->setObjectName(QStringLiteral("protocol"));
    for (const QString &p : io::protocol::protocolNames())
        m_protocol->addItem(p, p);
    m_protocol->setToolTip(tr("The framing the device speaks"));
    m_baud = new QComboBox(serial);
    m_baud->setObjectName(QStringLiteral("baud"));
    m_baud->setEditable(true);
    m_baud->setValidator(new QIntValidator(50, 20000000, m_baud));
    for (int b : {9600, 57600, 115200, 230400, 460800, 921600, 2000000})
        m_baud->addItem(QString::number(b));
    m_baud->setToolTip(tr("Line speed, bit/s (any value the driver accepts)"));
    sf->addRow(tr("Port:"), portRow);
    sf->addRow(tr("Protocol:"), m_protocol);
    sf->addRow(tr("Baud (bit/s):"), m_baud);
    m_pages->addWidget(serial);
    // replay
    auto *replay = new QWidget(m_pages);
    auto *rf = new QFormLayout(replay);
    rf->setContentsMargins(0, 0, 0, 0);
    m_recording = new QComboBox(replay);
    m_recording->setObjectName(QStringLiteral("replayRecording"));
    m_recording->setToolTip(tr("A complete recording of the lab database, played back as if it came from the device"));
    rf->addRow(tr("Recording:"), m_recording);
    m_pages->addWidget(replay);
    // raw capture: the bytes a serial session received (imulab-cli record --raw), decoded again
    auto *capture = new QWidget(m_pages);
    auto *cf = new QFormLayout(capture);
    cf->setContentsMargins(0, 0, 0, 0);
    m_capturePath = new QLineEdit(capture);
    m_capturePath->setObjectName(QStringLiteral("capturePath"));
    m_capturePath->setPlaceholderText(tr("capture file, e.g. session.bin"));
    m_capturePath->setToolTip(tr("A raw byte capture of a serial IMU, played back through its protocol decoder"));
    auto *browse = new QToolButton(capture);
    browse->setText(tr("…"));
    browse->setToolTip(tr("Choose the capture file"));
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Raw capture"), m_capturePath->text(),
                                                          tr("Captures (*.bin *.raw *.cap);;All files (*)"));
        if (!path.isEmpty())
            m_capturePath->setText(path);
    });
    auto *captureRow = new QHBoxLayout;
    captureRow->addWidget(m_capturePath, 1);
    captureRow->addWidget(browse);
    m_captureProtocol = new QComboBox(capture);
    m_captureProtocol->setObjectName(QStringLiteral("captureProtocol"));
    for (const QString &p : io::protocol::protocolNames())
        m_captureProtocol->addItem(p, p);
    m_captureProtocol->setToolTip(tr("The framing the captured device spoke"));
    cf->addRow(tr("File:"), captureRow);
    cf->addRow(tr("Protocol:"), m_captureProtocol);
    m_pages->addWidget(capture);
    column->addWidget(m_pages);
    // Both replays are paced: one speed, below the page of either.
    auto *speedRow = new QWidget(box);
    auto *spf = new QFormLayout(speedRow);
    spf->setContentsMargins(0, 0, 0, 0);
    m_speed = new QDoubleSpinBox(speedRow);
    m_speed->setObjectName(QStringLiteral("replaySpeed"));
    m_speed->setRange(0.1, 1000);
    m_speed->setValue(1);
    m_speed->setSuffix(tr(" × real time"));
    m_speed->setToolTip(tr("How fast the replay runs: 1 = as recorded, 10 = ten times faster"));
    spf->addRow(tr("Speed:"), m_speed);
    column->addWidget(speedRow);
    buildProtocolOptions(box);
    column->addWidget(m_protocolOptions);
    const auto showPage = [this, speedRow](int index) {
        m_pages->setCurrentIndex(index);
        const auto kind = static_cast<DeviceSettings::Kind>(index);
        speedRow->setVisible(kind == DeviceSettings::Kind::Replay || kind == DeviceSettings::Kind::Capture);
        showProtocolOptions();
    };
    connect(m_kind, &QComboBox::currentIndexChanged, this, showPage);
    connect(m_protocol, &QComboBox::currentIndexChanged, this, &DevicePanel::showProtocolOptions);
    connect(m_captureProtocol, &QComboBox::currentIndexChanged, this, &DevicePanel::showProtocolOptions);
    showPage(m_kind->currentIndex());

    auto *row = new QHBoxLayout;
    m_connect = new QPushButton(tr("Connect"), box);
    m_connect->setObjectName(QStringLiteral("connectButton"));
    m_connect->setToolTip(tr("Connect to the device, or disconnect (F5)"));
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (isConnected())
            disconnectDevice();
        else
            connectDevice();
    });
    m_stateLabel = new QLabel(box);
    m_stateLabel->setObjectName(QStringLiteral("deviceStateLabel"));
    m_stateLabel->setToolTip(tr("State of the connection"));
    row->addWidget(m_connect);
    row->addWidget(m_stateLabel, 1);
    column->addLayout(row);

    refreshPorts();
    refreshRecordings();
    if (m_database)
        connect(m_database, &LabDatabase::changed, this, &DevicePanel::refreshRecordings);
    restoreSettings();
    updateControls();
}

DevicePanel::~DevicePanel()
{
    saveSettings();
    // A bounded join: the source stops on its own thread, the thread ends, nothing is left behind.
    m_host->stopAndWait(3000);
}

void DevicePanel::buildProtocolOptions(QWidget *parent)
{
    // What a decoder cannot learn from the bytes: a text unit's columns and units, which MAVLink
    // system to listen to. Without them a unit printing m/s² would be read as g.
    m_protocolOptions = new QGroupBox(tr("Protocol settings"), parent);
    m_protocolOptions->setObjectName(QStringLiteral("protocolOptions"));
    auto *stack = new QStackedWidget(m_protocolOptions);
    stack->setObjectName(QStringLiteral("protocolOptionPages"));
    auto *outer = new QVBoxLayout(m_protocolOptions);
    outer->addWidget(stack);

    auto *text = new QWidget(stack);
    auto *tf = new QFormLayout(text);
    tf->setContentsMargins(0, 0, 0, 0);
    m_textColumns = new QLineEdit(text);
    m_textColumns->setObjectName(QStringLiteral("textColumns"));
    m_textColumns->setPlaceholderText(tr("from a header line, else ax,ay,az,gx,gy,gz"));
    m_textColumns->setToolTip(tr("Column roles in order: t (time), n (counter), ax ay az, gx gy gz, temp, - to skip"));
    const auto unitBox = [text](const char *name, const QList<std::pair<QString, QString>> &items, const QString &tip) {
        auto *b = new QComboBox(text);
        b->setObjectName(QLatin1String(name));
        for (const auto &[label, key] : items)
            b->addItem(label, key);
        b->setToolTip(tip);
        return b;
    };
    m_textAccUnit = unitBox("textAccUnit", {{tr("g"), QStringLiteral("g")}, {tr("m/s²"), QStringLiteral("m/s2")}},
                            tr("The unit the device prints its accelerations in"));
    m_textGyroUnit = unitBox("textGyroUnit", {{tr("°/s"), QStringLiteral("dps")}, {tr("rad/s"), QStringLiteral("rad/s")}},
                             tr("The unit the device prints its angular rates in"));
    m_textTimeUnit = unitBox("textTimeUnit",
                             {{tr("s"), QStringLiteral("s")}, {tr("ms"), QStringLiteral("ms")}, {tr("µs"), QStringLiteral("us")}},
                             tr("The unit of the t column, when there is one"));
    m_textPrefix = new QLineEdit(text);
    m_textPrefix->setObjectName(QStringLiteral("textPrefix"));
    m_textPrefix->setPlaceholderText(tr("any record"));
    m_textPrefix->setToolTip(tr("Accept only records that start with this label and a colon, e.g. Uni"));
    tf->addRow(tr("Columns:"), m_textColumns);
    tf->addRow(tr("Acceleration in:"), m_textAccUnit);
    tf->addRow(tr("Angular rate in:"), m_textGyroUnit);
    tf->addRow(tr("Time in:"), m_textTimeUnit);
    tf->addRow(tr("Record prefix:"), m_textPrefix);
    stack->addWidget(text);

    auto *mav = new QWidget(stack);
    auto *mf = new QFormLayout(mav);
    mf->setContentsMargins(0, 0, 0, 0);
    const auto idBox = [mav](const char *name, const QString &tip) {
        auto *b = new QSpinBox(mav);
        b->setObjectName(QLatin1String(name));
        b->setRange(-1, 255);
        b->setSpecialValueText(tr("any"));
        b->setToolTip(tip);
        return b;
    };
    m_mavSystem = idBox("mavSystemId", tr("Listen only to this MAVLink system id (any: the first IMU message seen)"));
    m_mavComponent = idBox("mavComponentId", tr("Listen only to this MAVLink component id"));
    mf->addRow(tr("System id:"), m_mavSystem);
    mf->addRow(tr("Component id:"), m_mavComponent);
    stack->addWidget(mav);

    auto *none = new QLabel(tr("Nothing to set: the messages carry their units."), stack);
    none->setWordWrap(true);
    stack->addWidget(none);
}

void DevicePanel::showProtocolOptions()
{
    const auto kind = static_cast<DeviceSettings::Kind>(m_kind->currentIndex());
    const bool framed = kind == DeviceSettings::Kind::Serial || kind == DeviceSettings::Kind::Capture;
    m_protocolOptions->setVisible(framed);
    const QString protocol = (kind == DeviceSettings::Kind::Capture ? m_captureProtocol : m_protocol)->currentData().toString();
    auto *stack = m_protocolOptions->findChild<QStackedWidget *>(QStringLiteral("protocolOptionPages"));
    stack->setCurrentIndex(protocol == QLatin1String("text") ? 0 : protocol == QLatin1String("mavlink") ? 1 : 2);
}

DeviceSettings DevicePanel::settings() const
{
    DeviceSettings s;
    s.kind = static_cast<DeviceSettings::Kind>(m_kind->currentIndex());
    s.preset = m_preset->currentData().toString();
    s.damaged = m_damaged->isChecked();
    s.port = m_port->currentText().trimmed();
    s.protocol = m_protocol->currentData().toString();
    s.baud = m_baud->currentText().toInt();
    s.recordingId = m_recording->currentData().toLongLong();
    s.speed = m_speed->value();
    s.capturePath = m_capturePath->text().trimmed();
    s.captureProtocol = m_captureProtocol->currentData().toString();
    s.textColumns = m_textColumns->text().trimmed();
    s.textAccUnit = m_textAccUnit->currentData().toString();
    s.textGyroUnit = m_textGyroUnit->currentData().toString();
    s.textTimeUnit = m_textTimeUnit->currentData().toString();
    s.textPrefix = m_textPrefix->text().trimmed();
    s.mavSystemId = m_mavSystem->value();
    s.mavComponentId = m_mavComponent->value();
    return s;
}

void DevicePanel::setSettings(const DeviceSettings &s)
{
    m_kind->setCurrentIndex(static_cast<int>(s.kind));
    if (const int i = m_preset->findData(s.preset); i >= 0)
        m_preset->setCurrentIndex(i);
    m_damaged->setChecked(s.damaged);
    m_port->setCurrentText(s.port);
    if (const int i = m_protocol->findData(s.protocol); i >= 0)
        m_protocol->setCurrentIndex(i);
    m_baud->setCurrentText(QString::number(s.baud));
    if (const int i = m_recording->findData(s.recordingId); i >= 0)
        m_recording->setCurrentIndex(i);
    m_speed->setValue(s.speed);
    m_capturePath->setText(s.capturePath);
    if (const int i = m_captureProtocol->findData(s.captureProtocol); i >= 0)
        m_captureProtocol->setCurrentIndex(i);
    m_textColumns->setText(s.textColumns);
    for (auto [box, key] : {std::pair{m_textAccUnit, s.textAccUnit}, std::pair{m_textGyroUnit, s.textGyroUnit},
                            std::pair{m_textTimeUnit, s.textTimeUnit}})
        if (const int i = box->findData(key); i >= 0)
            box->setCurrentIndex(i);
    m_textPrefix->setText(s.textPrefix);
    m_mavSystem->setValue(s.mavSystemId);
    m_mavComponent->setValue(s.mavComponentId);
    showProtocolOptions();
}

void DevicePanel::saveSettings() const
{
    QSettings q;
    settings().save(q);
}

void DevicePanel::restoreSettings()
{
    QSettings q;
    setSettings(DeviceSettings::load(q));
}

void DevicePanel::refreshPorts()
{
    const QString typed = m_port->currentText();
    m_port->clear();
    for (const QString &p : io::SerialSource::enumeratedPorts())
        m_port->addItem(p);
    m_port->setCurrentText(typed);
}

void DevicePanel::refreshRecordings()
{
    const qint64 current = m_recording->currentData().toLongLong();
    m_recording->clear();
    if (!m_database || !m_database->isOpen())
        return;
    std::map<qint64, QString> serials;
    for (const auto &u : store::UnitRepository(*m_database->connection(), QString()).all())
        serials[u.id] = u.serial;
    for (const auto &r : store::RecordingRepository(*m_database->connection(), QString()).list({})) {
        if (r.status == store::RecordingStatus::Recording || !r.tFirst)
            continue;
        const double minutes = (r.tLast.value_or(0) - r.tFirst.value_or(0)) / 60.0;
        m_recording->addItem(tr("#%1 %2, %3 min, %4").arg(r.id).arg(serials[r.unitId]).arg(minutes, 0, 'f', 1).arg(r.notes), r.id);
    }
    if (const int i = m_recording->findData(current); i >= 0)
        m_recording->setCurrentIndex(i);
}

io::ImuSource *DevicePanel::createSource(const DeviceSettings &s, QString *error, QJsonObject *description)
{
    switch (s.kind) {
    case DeviceSettings::Kind::Virtual: {
        auto m = sim::preset(s.preset);
        if (!m) {
            *error = tr("Unknown virtual IMU preset %1").arg(s.preset);
            return nullptr;
        }
        if (s.damaged)
            m = sim::DamageModel::paperVibration().apply(*m);
        m_nominalRate = m->sampleRate;
        *description = {{QStringLiteral("kind"), QStringLiteral("virtual")},
                        {QStringLiteral("preset"), s.preset},
                        {QStringLiteral("damaged"), s.damaged},
                        {QStringLiteral("seed"), QString::number(s.seed)},
                        {QStringLiteral("rate"), m->sampleRate},
                        {QStringLiteral("temperature"), m->temperature.enabled}};
        return new io::SimulatedSource(*m, sim::Environment::torino(), s.seed);
    }
    case DeviceSettings::Kind::Serial: {
        if (s.port.isEmpty()) {
            *error = tr("Choose or type a serial port first");
            return nullptr;
        }
        io::SerialSettings ss;
        ss.portPath = s.port;
        ss.baudRate = s.baud;
        m_nominalRate = 0;
        *description = {{QStringLiteral("kind"), QStringLiteral("serial")},
                        {QStringLiteral("port"), s.port},
                        {QStringLiteral("protocol"), s.protocol},
                        {QStringLiteral("baud"), s.baud}};
        auto decoder = s.decoder(s.protocol, error);
        if (!decoder)
            return nullptr;
        if (const QJsonObject d = s.decoderDescription(s.protocol); !d.isEmpty())
            description->insert(QStringLiteral("decoder"), d);
        description->insert(QStringLiteral("channels"), channelNames(decoder->valueChannels()));
        return new io::SerialSource(ss, std::move(decoder));
    }
    case DeviceSettings::Kind::Replay: {
        if (!m_database || !m_database->isOpen() || s.recordingId <= 0) {
            *error = tr("Choose a stored recording to replay first");
            return nullptr;
        }
        const auto r = store::RecordingRepository(*m_database->connection(), QString()).byId(s.recordingId, error);
        if (!r)
            return nullptr;
        m_nominalRate = r->sampleRate * s.speed;
        *description = {{QStringLiteral("kind"), QStringLiteral("replay")},
                        {QStringLiteral("recording"), s.recordingId},
                        {QStringLiteral("speed"), s.speed},
                        {QStringLiteral("rate"), r->sampleRate},
                        {QStringLiteral("temperature"), r->hasTemperature},
                        {QStringLiteral("channels"), channelNames(r->valueChannels())}};
        return new acquisition::StoredReplaySource(m_database->path(), s.recordingId, s.speed);
    }
    case DeviceSettings::Kind::Capture: {
        if (s.capturePath.isEmpty() || !QFileInfo::exists(s.capturePath)) {
            *error = s.capturePath.isEmpty() ? tr("Choose a raw capture file first")
                                             : tr("No capture file at %1").arg(s.capturePath);
            return nullptr;
        }
        m_nominalRate = 0; // measured from the decoded samples, as for a serial port
        *description = {{QStringLiteral("kind"), QStringLiteral("capture")},
                        {QStringLiteral("file"), s.capturePath},
                        {QStringLiteral("protocol"), s.captureProtocol},
                        {QStringLiteral("speed"), s.speed}};
        auto decoder = s.decoder(s.captureProtocol, error);
        if (!decoder)
            return nullptr;
        if (const QJsonObject d = s.decoderDescription(s.captureProtocol); !d.isEmpty())
            description->insert(QStringLiteral("decoder"), d);
        description->insert(QStringLiteral("channels"), channelNames(decoder->valueChannels()));
        auto *replay = new io::ReplaySource(s.capturePath, std::move(decoder));
        replay->setSpeed(s.speed);
        return replay;
    }
    }
    return nullptr;
}

bool DevicePanel::connectDevice()
{
    if (m_source)
        return true;
    const DeviceSettings s = settings();
    saveSettings();
    QString error;
    QJsonObject description;
    io::ImuSource *src = createSource(s, &error, &description);
    if (!src) {
        Q_EMIT problem(error);
        return false;
    }
    m_counters = {};
    m_buffer->clear();
    m_source = src;
    m_description = description;
    connect(src, &io::ImuSource::countersChanged, this, [this](const AcquisitionCounters &c) {
        m_counters = c;
        Q_EMIT countersChanged(c);
    });
    connect(src, &io::ImuSource::stateChanged, this, &DevicePanel::setStateInternal);
    connect(src, &io::ImuSource::errorOccurred, this, &DevicePanel::problem);
    connect(src, &io::ImuSource::gapDetected, this, [this](const io::GapEvent &g) {
        Q_EMIT problem(tr("Link lost for %1 s, %2 samples missing").arg(g.duration(), 0, 'f', 1).arg(g.missingSamples));
    });
    Q_EMIT sourceStarted(src, description);
    // Every kind of source runs on a thread of its own and fills the live buffer there.
    m_host->start(std::unique_ptr<io::ImuSource>(src), m_buffer);
    qCDebug(lcDevice) << "connecting" << DeviceSettings::kindKey(s.kind);
    setStateInternal(State::Starting);
    return true;
}

void DevicePanel::disconnectDevice()
{
    if (!m_source)
        return;
    io::ImuSource *s = m_source;
    // Disconnect first: once stopped on its thread, the source may be deleted at any moment.
    disconnect(s, nullptr, this, nullptr);
    m_host->stop();
    m_source = nullptr;
    m_description = {};
    setStateInternal(State::Stopped);
    Q_EMIT sourceStopped();
}

void DevicePanel::setStateInternal(State s)
{
    if (s == m_state && s != State::Starting)
        return;
    m_state = s;
    updateControls();
    Q_EMIT stateChanged(s);
    if ((s == State::Finished || s == State::Failed) && m_source)
        disconnectDevice();
}

QString DevicePanel::stateText() const
{
    if (!m_source && m_state == State::Stopped)
        return tr("Not connected");
    return io::ImuSource::stateName(m_state);
}

void DevicePanel::updateControls()
{
    const bool on = m_source != nullptr;
    m_connect->setText(on ? tr("Disconnect") : tr("Connect"));
    m_kind->setEnabled(!on);
    m_pages->setEnabled(!on);
    m_speed->setEnabled(!on); // the source is paced when it starts
    m_protocolOptions->setEnabled(!on);
    QString colour = QStringLiteral("gray");
    if (m_state == State::Running)
        colour = QStringLiteral("#2e9d45");
    else if (m_state == State::Starting || m_state == State::Reconnecting)
        colour = QStringLiteral("#d99a00");
    else if (m_state == State::Failed)
        colour = QStringLiteral("#d9534f");
    m_stateLabel->setText(QStringLiteral("<span style='color:%1'>●</span> %2").arg(colour, stateText().toHtmlEscaped()));
}

} // namespace imulab::ui
