#include "devices/RecordPanel.h"

#include <QJsonArray>
#include "lab/DisplayNames.h"

#include "devices/DevicePanel.h"
#include "acquisition/Recorder.h"
#include "io/TimeMapper.h"
#include "lab/LabDatabase.h"
#include "store/Database.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "live/LiveBuffer.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTimer>

#include <utility>
#include <QVBoxLayout>

namespace imulab::ui {

RecordPanel::RecordPanel(LabDatabase *database, DevicePanel *device, QWidget *parent)
    : QWidget(parent), m_database(database), m_device(device), m_recorder(new acquisition::Recorder(this))
{
    setObjectName(QStringLiteral("recordPanel"));
    auto *box = new QGroupBox(tr("Record"), this);
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(box);
    auto *form = new QFormLayout(box);
    m_unit = new QComboBox(box);
    m_unit->setObjectName(QStringLiteral("recordUnit"));
    m_unit->setEditable(true);
    m_unit->setInsertPolicy(QComboBox::NoInsert);
    m_unit->setToolTip(tr("Serial number of the unit under test; a new one is added to the lab database"));
    m_session = new QComboBox(box);
    m_session->setObjectName(QStringLiteral("recordSession"));
    m_session->setToolTip(tr("The test session this recording belongs to"));
    m_step = new QComboBox(box);
    m_step->setObjectName(QStringLiteral("recordStep"));
    m_step->setToolTip(tr("The step of the procedure (six positions, static, vibration, …)"));
    m_notes = new QLineEdit(box);
    m_notes->setObjectName(QStringLiteral("recordNotes"));
    m_notes->setPlaceholderText(tr("e.g. static, z up, 25 °C"));
    form->addRow(tr("Unit:"), m_unit);
    form->addRow(tr("Session:"), m_session);
    form->addRow(tr("Step:"), m_step);
    form->addRow(tr("Notes:"), m_notes);
    m_record = new QPushButton(tr("Start recording"), box);
    m_record->setObjectName(QStringLiteral("recordButton"));
    m_record->setToolTip(tr("Start or stop recording into the lab database (Ctrl+R)"));
    form->addRow(m_record);
    m_elapsed = new QLabel(box);
    m_elapsed->setObjectName(QStringLiteral("recordElapsed"));
    m_elapsed->setToolTip(tr("Time since the recording started, hh:mm:ss"));
    m_size = new QLabel(box);
    m_size->setObjectName(QStringLiteral("recordSize"));
    m_size->setToolTip(tr("Samples committed to the database and their approximate size (8 bytes per channel and sample)"));
    form->addRow(tr("Elapsed:"), m_elapsed);
    form->addRow(tr("Stored:"), m_size);

    m_timer = new QTimer(this);
    m_timer->setInterval(500);
    connect(m_timer, &QTimer::timeout, this, &RecordPanel::tick);
    connect(m_record, &QPushButton::clicked, this, [this] {
        if (m_recorder->isRecording())
            stopRecording();
        else
            startRecording();
    });
    connect(m_unit, &QComboBox::currentTextChanged, this, &RecordPanel::reloadSessions);
    connect(m_session, &QComboBox::currentIndexChanged, this, &RecordPanel::reloadSteps);
    connect(m_device, &DevicePanel::sourceStarted, this, [this](io::ImuSource *, const QJsonObject &description) {
        m_source = description;
        updateControls();
    });
    connect(m_device, &DevicePanel::sourceStopped, this, [this] {
        if (m_recorder->isRecording())
            stopRecording();
        updateControls();
    });
    connect(m_device, &DevicePanel::stateChanged, this, &RecordPanel::updateControls);
    connect(m_recorder, &acquisition::Recorder::stopped, this, [this](bool ok, const QString &message, qint64 id) {
        m_timer->stop();
        tick();
        if (m_database)
            m_database->notifyChanged();
        if (!ok)
            Q_EMIT problem(tr("Recording %1 stopped with an error: %2").arg(id).arg(message));
        updateControls();
        Q_EMIT recordingStateChanged(false, id);
    });
    if (m_database)
        connect(m_database, &LabDatabase::changed, this, &RecordPanel::reload);
    reload();
    updateControls();
}

void RecordPanel::reload()
{
    updateControls(); // another database may have been opened, read-only or not
    if (m_recorder->isRecording() || !m_database || !m_database->isOpen())
        return;
    const QString current = m_unit->currentText();
    const QSignalBlocker block(m_unit);
    m_unit->clear();
    for (const auto &u : store::UnitRepository(*m_database->connection(), QString()).all())
        m_unit->addItem(u.serial, u.id);
    m_unit->setCurrentText(current.isEmpty() && m_unit->count() ? m_unit->itemText(0) : current);
    reloadSessions();
}

void RecordPanel::reloadSessions()
{
    const qint64 current = m_session->currentData().toLongLong();
    const QSignalBlocker block(m_session);
    m_session->clear();
    m_session->addItem(tr("New session"), 0);
    if (m_database && m_database->isOpen()) {
        const store::Connection &db = *m_database->connection();
        if (const auto u = store::UnitRepository(db, QString()).bySerial(m_unit->currentText().trimmed())) {
            store::SessionFilter f;
            f.unitId = u->id;
            for (const auto &s : store::SessionRepository(db, QString()).list(f))
                m_session->addItem(tr("#%1 %2, %3").arg(s.id).arg(statusName(s.status), s.createdAt.left(10)), s.id);
        }
    }
    const int i = m_session->findData(current);
    m_session->setCurrentIndex(i >= 0 ? i : (m_session->count() > 1 ? m_session->count() - 1 : 0));
    reloadSteps();
}

void RecordPanel::reloadSteps()
{
    const QVariant current = m_step->currentData();
    m_step->clear();
    m_step->addItem(tr("No step"), -1);
    const qint64 sid = m_session->currentData().toLongLong();
    std::vector<store::Step> steps = store::Session::paperSteps();
    if (sid > 0 && m_database && m_database->isOpen())
        if (const auto s = store::SessionRepository(*m_database->connection(), QString()).byId(sid))
            steps = s->steps;
    for (const auto &st : steps)
        m_step->addItem(tr("%1. %2").arg(st.position).arg(stepKindName(st.kind)), int(st.kind));
    if (const int i = m_step->findData(current); i >= 0)
        m_step->setCurrentIndex(i);
}

void RecordPanel::setUnitSerial(const QString &serial) { m_unit->setCurrentText(serial); }

QString RecordPanel::unitSerial() const { return m_unit->currentText().trimmed(); }

void RecordPanel::setSession(qint64 sessionId, std::optional<store::StepKind> stepKind)
{
    if (const int i = m_session->findData(sessionId); i >= 0)
        m_session->setCurrentIndex(i);
    if (const int i = m_step->findData(stepKind ? int(*stepKind) : -1); i >= 0)
        m_step->setCurrentIndex(i);
}

bool RecordPanel::startRecording()
{
    const QString linkKey = std::exchange(m_linkKey, QString()); // for this start only, whatever happens
    QString error;
    const QString serial = m_unit->currentText().trimmed();
    if (!m_device->isConnected()) {
        Q_EMIT problem(tr("Connect a device before recording"));
        return false;
    }
    if (serial.isEmpty()) {
        Q_EMIT problem(tr("Type the unit's serial number before recording"));
        return false;
    }
    if (!m_database || !m_database->isOpen()) {
        Q_EMIT problem(tr("No lab database is open"));
        return false;
    }
    if (m_database->isReadOnly()) {
        Q_EMIT problem(tr("The lab database is read-only: nothing can be recorded into it"));
        return false;
    }
    const QString actor = store::defaultActor();
    const auto unit = store::UnitRepository(*m_database->connection(), actor).findOrAdd(serial, &error);
    if (!unit) {
        Q_EMIT problem(error);
        return false;
    }
    store::SessionRepository sessions(*m_database->connection(), actor);
    qint64 sid = m_session->currentData().toLongLong();
    const int stepKind = m_step->currentData().toInt(); // a StepKind, or -1 for none
    if (sid == 0) {
        store::Session s;
        s.unitId = unit->id;
        s.operatorName = actor;
        if (!sessions.add(s, &error)) {
            Q_EMIT problem(error);
            return false;
        }
        sid = s.id;
        sessions.setStatus(sid, store::SessionStatus::Running, &error);
    }
    store::Recording r;
    r.unitId = unit->id;
    r.sessionId = sid;
    if (const auto s = sessions.byId(sid))
        for (const auto &st : s->steps)
            if (int(st.kind) == stepKind)
                r.stepId = st.id;
    // A replay, of a stored recording or of a raw capture, is data imported again, not a live unit.
    r.sourceKind = store::Recording::sourceKindOf(m_source.value(QStringLiteral("kind")).toString());
    r.source = m_source;
    r.sampleRate = m_source.value(QStringLiteral("rate")).toDouble();
    // A serial device streams at the rate it was configured to; the sink names it once the source has
    // measured enough of it (the row holds the current estimate until then).
    const auto rate = r.sampleRate > 0 ? acquisition::RecordingSink::Rate::AsRecorded : acquisition::RecordingSink::Rate::Measured;
    if (r.sampleRate <= 0)
        r.sampleRate = io::nominalRate(m_device->counters().rateHz);
    r.hasTemperature = m_source.contains(QStringLiteral("temperature")) ? m_source.value(QStringLiteral("temperature")).toBool()
                                                                         : m_device->buffer()->hasTemperature();
    // The channels the source delivers (an accelerometer-only text unit, a replayed gyro-only
    // recording): those are stored, no others.
    if (const QJsonArray names = m_source.value(QStringLiteral("channels")).toArray(); !names.isEmpty()) {
        ChannelMask channels = 0;
        for (const auto &n : names)
            if (const int c = valueChannelIndex(n.toString().toLatin1().constData()); c >= 0)
                channels |= valueChannelBit(c);
        if (!r.hasTemperature)
            channels &= ~kTemperatureChannel;
        r.channels = store::Recording::channelsFor(channels);
    }
    r.notes = m_notes->text();
    if (!linkKey.isEmpty()) {
        r.source.insert(linkKey, m_link);
        r.notes = m_linkNotes;
    }
    if (!m_recorder->start(*m_database->connection(), r, m_device->source(), &error, rate)) {
        Q_EMIT problem(error);
        return false;
    }
    m_database->notifyChanged();
    if (r.stepId)
        sessions.setStepStatus(*r.stepId, store::StepStatus::Running, &error);
    m_timer->start();
    tick();
    updateControls();
    Q_EMIT recordingStateChanged(true, m_recorder->recordingId());
    return true;
}

void RecordPanel::setNextRecordingLink(const QString &key, const QJsonObject &link, const QString &notes)
{
    m_linkKey = key;
    m_link = link;
    m_linkNotes = notes;
}

void RecordPanel::stopRecording()
{
    m_recorder->stop();
    updateControls();
}

QString RecordPanel::elapsedText() const { return m_elapsed->text(); }
QString RecordPanel::sizeText() const { return m_size->text(); }

void RecordPanel::tick()
{
    const auto s = static_cast<qint64>(m_recorder->elapsedSeconds());
    m_elapsed->setText(QStringLiteral("%1:%2:%3").arg(s / 3600, 2, 10, QLatin1Char('0')).arg(s / 60 % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0')));
    const QLocale l;
    m_size->setText(tr("%1 samples, %2").arg(l.toString(m_recorder->samplesCommitted()), l.formattedDataSize(m_recorder->approximateBytes())));
}

void RecordPanel::updateControls()
{
    const bool recording = m_recorder->isRecording();
    // A read-only lab database takes no recording: say why on the button rather than fail on Start.
    const bool writable = !m_database || !m_database->isReadOnly();
    m_record->setText(recording ? tr("Stop recording") : m_recorder->isStopping() ? tr("Closing…") : tr("Start recording"));
    m_record->setEnabled(!m_recorder->isStopping() && (recording || (writable && m_device->isConnected())));
    m_record->setToolTip(writable ? tr("Start or stop recording into the lab database (Ctrl+R)")
                                  : tr("The lab database is read-only: nothing can be recorded into it"));
    for (QWidget *w : std::initializer_list<QWidget *>{m_unit, m_session, m_step, m_notes})
        w->setEnabled(!recording && writable);
}

} // namespace imulab::ui
