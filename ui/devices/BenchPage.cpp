#include "devices/BenchPage.h"

#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "acquisition/Recorder.h"
#include "live/LiveView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace imulab::ui {

BenchPage::BenchPage(LabDatabase *database, QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("benchPage"));
    auto *side = new QWidget(this);
    auto *column = new QVBoxLayout(side);
    column->setContentsMargins(0, 0, 0, 0);
    m_device = new DevicePanel(database, side);
    m_record = new RecordPanel(database, m_device, side);
    column->addWidget(m_device);
    column->addWidget(m_record);
    column->addStretch(1);
    side->setFixedWidth(330);
    m_live = new LiveView(this);
    m_live->setBuffer(m_device->buffer());
    auto *row = new QHBoxLayout(this);
    row->addWidget(side);
    row->addWidget(m_live, 1);
}

AcquisitionStatus::AcquisitionStatus(DevicePanel *device, RecordPanel *record, QWidget *parent)
    : QWidget(parent), m_device(device), m_record(record)
{
    setObjectName(QStringLiteral("acquisitionStatus"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    auto add = [&](const QString &name, const QString &tip) {
        auto *l = new QLabel(this);
        l->setObjectName(name);
        l->setToolTip(tip);
        row->addWidget(l);
        return l;
    };
    m_state = add(QStringLiteral("statusDevice"), tr("State of the device connection"));
    m_rate = add(QStringLiteral("statusRate"), tr("Measured sample rate, samples per second (Hz)"));
    m_frames = add(QStringLiteral("statusFrames"), tr("Frames decoded from the link since connecting"));
    m_checksum = add(QStringLiteral("statusChecksum"), tr("Frames dropped because their checksum was wrong"));
    m_missing = add(QStringLiteral("statusMissing"), tr("Samples that never arrived (gaps in the device's sample counter and link losses)"));
    m_reconnects = add(QStringLiteral("statusReconnects"), tr("Times the link was lost and opened again"));
    m_recording = add(QStringLiteral("statusRecording"), tr("Whether samples are being stored in the lab database"));
    connect(device, &DevicePanel::countersChanged, this, &AcquisitionStatus::update);
    connect(device, &DevicePanel::stateChanged, this, &AcquisitionStatus::update);
    connect(record, &RecordPanel::recordingStateChanged, this, &AcquisitionStatus::update);
    update();
}

void AcquisitionStatus::update()
{
    const auto &c = m_device->counters();
    const QLocale l;
    m_state->setText(m_device->stateText());
    // Disconnected, there is no rate; the counts stay, greyed, as those of the last connection.
    const bool live = m_device->isConnected();
    m_rate->setText(live ? tr("%1 Hz").arg(l.toString(c.rateHz, 'f', 1)) : tr("— Hz"));
    // %Ln: the count with the locale's digit grouping and the plural form it takes.
    const auto n = [](std::uint64_t v) { return int(std::min<std::uint64_t>(v, std::numeric_limits<int>::max())); };
    m_frames->setText(tr("%Ln frame(s)", nullptr, n(c.frames)));
    m_checksum->setText(tr("%Ln checksum error(s)", nullptr, n(c.checksumErrors)));
    m_missing->setText(tr("%Ln missing", nullptr, n(c.missingSamples)));
    m_reconnects->setText(tr("%Ln reconnect(s)", nullptr, n(c.reconnections)));
    const auto *rec = m_record->recorder();
    m_recording->setText(rec->isRecording() ? tr("● REC #%1").arg(rec->recordingId()) : tr("not recording"));
    m_recording->setStyleSheet(rec->isRecording() ? QStringLiteral("color:#d9534f;font-weight:bold") : QString());
    for (QLabel *lab : {m_frames, m_checksum, m_missing, m_reconnects})
        lab->setEnabled(live);
}

QString AcquisitionStatus::text() const
{
    QStringList parts;
    for (QLabel *lab : {m_state, m_rate, m_frames, m_checksum, m_missing, m_reconnects, m_recording})
        parts << lab->text();
    return parts.join(QStringLiteral(" | "));
}

} // namespace imulab::ui
