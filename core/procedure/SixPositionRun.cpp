#include "procedure/SixPositionRun.h"

#include "analysis/calibration/CalibrationJson.h"
#include "io/SimulatedSource.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "procedure/SixPositionStepStore.h"
#include "store/UnitRepository.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QThread>

Q_LOGGING_CATEGORY(lcWizard, "imulab.ui.wizard", QtInfoMsg)

namespace imulab::procedure {

SixPositionRun::SixPositionRun(QObject *parent) : QObject(parent) {}

SixPositionRun::~SixPositionRun() { stop(); }

bool SixPositionRun::open(const SixPositionSettings &settings, QString *error)
{
    stop();
    m_procedure.reset();
    m_store.reset();
    m_db.reset();
    m_settings = settings;
    QDir().mkpath(QFileInfo(settings.databasePath).absolutePath());
    store::OpenOptions options;
    options.durable = true;
    m_db = store::Connection::open(settings.databasePath, options, error);
    if (!m_db)
        return false;
    const QSqlDatabase db = m_db->db();
    const QString actor = store::defaultActor();
    const auto unit = store::UnitRepository(db, actor).findOrAdd(settings.unitSerial, error);
    if (!unit)
        return false;
    m_unitId = unit->id;
    store::SessionRepository sessions(db, actor);
    std::optional<store::Session> session;
    if (settings.sessionId > 0) {
        session = sessions.byId(settings.sessionId, error);
        if (!session)
            return false;
        if (session->unitId != m_unitId) {
            if (error)
                *error = tr("Session %1 belongs to another unit").arg(settings.sessionId);
            return false;
        }
    } else {
        store::Session s;
        s.unitId = m_unitId;
        s.operatorName = actor;
        s.steps = store::Session::paperSteps();
        if (!sessions.add(s, error))
            return false;
        session = s;
    }
    m_sessionId = session->id;
    m_stepId = 0;
    for (const auto &st : session->steps)
        if (st.kind == settings.stepKind)
            m_stepId = st.id;
    if (!m_stepId) {
        if (error)
            *error = tr("Session %1 has no step \"%2\"").arg(m_sessionId).arg(store::keyword(settings.stepKind));
        return false;
    }
    m_store = std::make_unique<SixPositionStepStore>(db, m_db->path(), m_unitId, m_sessionId, m_stepId);
    m_procedure = std::make_unique<calibration::SixPositionProcedure>(settings.procedure);
    m_resumed = 0;
    loadStoredPoses();
    connect(m_procedure.get(), &calibration::SixPositionProcedure::poseCompleted, this, [this](int i) {
        QString e;
        if (!m_store->markPose(i, *m_procedure->acquired(i), &e))
            Q_EMIT message(tr("Could not store position %1: %2").arg(calibration::Orientation::fromIndex(i).name(), e));
    });
    connect(m_procedure.get(), &calibration::SixPositionProcedure::poseWithdrawn, this, [this](int i) {
        QString e;
        if (m_store->recording() && !m_store->markWithdrawn(i, m_procedure->status().time, &e))
            Q_EMIT message(tr("Could not store the redo of %1: %2").arg(calibration::Orientation::fromIndex(i).name(), e));
    });
    return true;
}

void SixPositionRun::loadStoredPoses()
{
    // Recomputing the positions from their samples reads up to 2 h of data: on a thread with its
    // own connection, so the GUI goes on; the acquisition starts once they are restored.
    m_loading = true;
    auto found = std::make_shared<SixPositionStepStore::StoredPoses>();
    auto why = std::make_shared<QString>();
    const QString path = m_db->path();
    const qint64 session = m_sessionId, step = m_stepId;
    QThread *worker = QThread::create([found, why, path, session, step] {
        store::OpenOptions o;
        o.create = false;
        o.migrate = false;
        o.recover = false;
        auto c = store::Connection::open(path, o, why.get());
        if (c)
            *found = SixPositionStepStore::loadFrom(c->db(), session, step, why.get());
    });
    worker->setObjectName(QStringLiteral("imulab-resume"));
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    const quint64 generation = ++m_generation;
    connect(worker, &QThread::finished, this, [this, found, why, generation] {
        if (generation != m_generation || !m_procedure)
            return; // reopened meanwhile: a newer load is on its way
        m_store->adopt(*found);
        for (int i = 0; i < 6; ++i)
            if (found->poses[std::size_t(i)])
                m_procedure->restore(i, *found->poses[std::size_t(i)]);
        m_resumed = found->count();
        m_loading = false;
        if (!why->isEmpty()) {
            qCWarning(lcWizard) << "loading the stored positions:" << *why;
            Q_EMIT message(tr("Some positions acquired earlier could not be read back: %1").arg(*why));
        }
        qCInfo(lcWizard) << "session" << m_sessionId << "step" << m_stepId << "resumed" << m_resumed << "positions";
        if (m_startPending) {
            m_startPending = false;
            QString e;
            if (!start(&e))
                Q_EMIT message(tr("Cannot start the acquisition: %1").arg(e));
        }
        Q_EMIT storedPosesLoaded(m_resumed); // after the start: the source exists for the fixture
    });
    worker->start();
}

bool SixPositionRun::start(QString *error)
{
    if (!m_procedure)
        return false;
    if (m_loading) {
        m_startPending = true; // the positions acquired earlier first: none is acquired twice
        return true;
    }
    if (m_settings.source == SixPositionSettings::Source::Device) {
        if (!m_device) {
            if (error)
                *error = tr("The bench device is not connected: connect it on the Live tab");
            return false;
        }
        m_started = true; // the recording opens with the first batch, which tells the channels
        return true;
    }
    if (m_source)
        return true;
    const auto &m = m_settings.model;
    m_source = std::make_unique<io::SimulatedSource>(m, sim::Environment{m_settings.procedure.gravity,
                                                                          m_settings.latitude.value_or(0)},
                                                     m_settings.seed);
    m_source->setSpeed(m_settings.sourceSpeed);
    // Unpaced (tests, replays of the virtual unit): bigger batches, fewer events per simulated second.
    m_source->setBatchMs(m_settings.sourceSpeed > 0 ? 25 : 200);
    if (!beginRecording(m.temperature.enabled, error))
        return false;
    connect(m_source.get(), &io::ImuSource::samplesReady, this, &SixPositionRun::onSamples);
    connect(m_source.get(), &io::ImuSource::errorOccurred, this, &SixPositionRun::message);
    m_started = true;
    m_source->start();
    return true;
}

bool SixPositionRun::beginRecording(bool hasTemperature, QString *error)
{
    if (m_settings.source == SixPositionSettings::Source::Device) {
        QJsonObject src = m_settings.deviceDescription;
        src.insert(QStringLiteral("time_factor"), m_settings.procedure.timeFactor);
        const auto kind = store::Recording::sourceKindOf(src.value(QStringLiteral("kind")).toString(QStringLiteral("serial")));
        // Live hardware cannot be made again: every chunk is made durable.
        return m_store->beginRecording(m_settings.deviceRate, hasTemperature, kind, src, true, error);
    }
    const auto &m = m_settings.model;
    const QJsonObject src{{QStringLiteral("preset"), m.name},
                          {QStringLiteral("seed"), QString::number(m_settings.seed)},
                          {QStringLiteral("time_factor"), m_settings.procedure.timeFactor}};
    // The virtual unit's data can be made again from its seed: no fsync per chunk.
    return m_store->beginRecording(m.sampleRate, hasTemperature, store::SourceKind::Virtual, src, false, error);
}

void SixPositionRun::attachDevice(io::ImuSource *device, const QJsonObject &description)
{
    if (device && device == m_device)
        return;
    for (const auto &c : m_deviceConnections)
        disconnect(c);
    m_deviceConnections.clear();
    if (m_started)
        onLinkLost(tr("The bench device was disconnected"), true);
    m_device = device;
    if (!device)
        return;
    if (!description.isEmpty())
        m_settings.deviceDescription = description;
    // Queued: the device emits on its acquisition thread, the procedure and the store live here.
    m_deviceConnections << connect(device, &io::ImuSource::samplesReady, this, &SixPositionRun::onSamples,
                                   Qt::QueuedConnection)
                        << connect(device, &io::ImuSource::gapDetected, this, [this](const io::GapEvent &) {
                               onLinkLost(tr("The link was lost for a moment"), false);
                           }, Qt::QueuedConnection);
}

void SixPositionRun::onLinkLost(const QString &why, bool closeRecording)
{
    if (!m_procedure)
        return;
    const auto phase = m_procedure->phase();
    if (phase == calibration::SixPositionProcedure::Phase::Acquiring
        || phase == calibration::SixPositionProcedure::Phase::Disturbed) {
        const auto target = m_procedure->status().target;
        m_procedure->restartPose();
        Q_EMIT message(tr("%1 during the dwell of %2: that dwell starts again once the unit is still. "
                          "The positions acquired so far are kept.")
                           .arg(why, target ? target->name() : QString()));
    } else {
        Q_EMIT message(tr("%1. The positions acquired so far are kept.").arg(why));
    }
    if (closeRecording) {
        QString e;
        if (!m_store->finishRecording(&e))
            qCWarning(lcWizard) << "closing the recording:" << e;
    }
}

void SixPositionRun::onSamples(const SampleBlock &block)
{
    if (!m_started || !m_procedure || block.empty())
        return;
    if (!m_store->recording() && m_settings.source == SixPositionSettings::Source::Device) {
        QString e;
        if (!beginRecording(block.hasTemperature(), &e)) {
            m_started = false;
            Q_EMIT message(tr("Cannot record the bench device: %1").arg(e));
            return;
        }
    }
    if (!m_store->append(block) && m_store->recording())
        Q_EMIT message(tr("The recording stopped; the positions acquired so far are kept"));
    m_samples += qint64(block.size());
    m_procedure->push(block);
}

void SixPositionRun::stop()
{
    m_started = false;
    m_startPending = false;
    if (m_source) {
        m_source->stop();
        m_source.reset();
    }
    if (m_store) {
        QString e;
        if (!m_store->finishRecording(&e))
            qCWarning(lcWizard) << "closing the recording:" << e;
    }
}

std::optional<calibration::SixPositionResult> SixPositionRun::compute(QString *error) const
{
    if (!m_procedure)
        return std::nullopt;
    calibration::SixPositionOptions o;
    o.g = m_settings.procedure.gravity;
    o.latitude = m_settings.latitude;
    return calibration::sixPosition(m_procedure->positions(), o, error);
}

std::optional<qint64> SixPositionRun::save(const calibration::SixPositionResult &r, QString *error)
{
    m_started = false;
    if (m_source) {
        m_source->stop();
        m_source.reset();
    }
    const auto &c = m_settings.procedure;
    const QJsonObject parameters{{QStringLiteral("procedure"), QStringLiteral("six_position_wizard")},
                                 {QStringLiteral("g"), c.gravity},
                                 {QStringLiteral("dwell_s"), c.dwellSeconds},
                                 {QStringLiteral("time_factor"), c.timeFactor},
                                 {QStringLiteral("effective_dwell_s"), c.effectiveDwell()},
                                 {QStringLiteral("still_threshold_m_s2"), c.stillThreshold},
                                 {QStringLiteral("max_tilt_deg"), c.maxTiltDeg},
                                 {QStringLiteral("dwell_tilt_deg"), c.dwellTiltDeg},
                                 {QStringLiteral("fixed_order"), c.fixedOrder},
                                 {QStringLiteral("source"), m_settings.source == SixPositionSettings::Source::Device
                                                                ? QStringLiteral("device")
                                                                : QStringLiteral("virtual")},
                                 {QStringLiteral("latitude_rad"), m_settings.latitude ? QJsonValue(*m_settings.latitude) : QJsonValue()}};
    const auto id = m_store->saveResult(r, parameters, error);
    if (!id)
        return std::nullopt;
    // Read it back: a result the store cannot return was not saved (QGC #4126).
    const auto back = store::ResultRepository(m_db->db(), store::defaultActor()).byId(*id, error);
    if (!back || back->coefficients != calibration::sixPositionResultToJson(r)) {
        if (error && error->isEmpty())
            *error = tr("The stored result does not read back as saved");
        return std::nullopt;
    }
    qCInfo(lcWizard) << "calibration saved as result" << *id;
    return id;
}

std::optional<store::Result> SixPositionRun::previousCalibration() const
{
    return m_store ? m_store->previousCalibration() : std::nullopt;
}

} // namespace imulab::procedure
