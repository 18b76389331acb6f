#include "procedure/DemoBuilder.h"

#include "sim/PoseSequence.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"

#include <QCoreApplication>
#include <QThread>

#include <cmath>

namespace imulab::procedure {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::DemoBuilder", s); }

struct DemoRecording
{
    store::StepKind stepKind;
    QString sequence;
    bool damaged;
    std::uint64_t seed;
    QString notes;
};

qint64 stepId(const store::Session &s, store::StepKind kind)
{
    for (const auto &st : s.steps)
        if (st.kind == kind)
            return st.id;
    return 0;
}
} // namespace

bool buildDemo(const QString &databasePath, const DemoContents &contents,
               const std::function<bool(double)> &progress, QString *error)
{
    store::OpenOptions options;
    auto c = store::Connection::open(databasePath, options, error);
    if (!c)
        return false;
    const QString actor = store::defaultActor();
    const auto model = sim::preset(QStringLiteral("paper"));
    if (!model) {
        *error = tr("the virtual IMU preset \"paper\" is missing");
        return false;
    }
    store::Unit unit;
    unit.serial = contents.serial;
    unit.model = tr("Virtual IMU (paper preset)");
    unit.manufacturer = QStringLiteral("imulab");
    unit.accelRange = model->accel.range;
    unit.gyroRange = model->gyro.range;
    unit.notes = tr("Demo unit made by the virtual IMU: its recordings show every screen of the bench application.");
    if (!store::UnitRepository(c->db(), actor).add(unit, error))
        return false;
    store::Session session;
    session.unitId = unit.id;
    session.operatorName = actor;
    session.notes = tr("Demo session: the paper's procedure on a virtual unit, before and after vibration.");
    store::SessionRepository sessions(c->db(), actor);
    if (!sessions.add(session, error))
        return false;
    const auto full = sessions.byId(session.id, error);
    if (!full)
        return false;
    sessions.setStatus(session.id, store::SessionStatus::Running, error);

    const QString dwell = QString::number(contents.dwellSeconds) + QLatin1Char('s');
    QStringList faces;
    for (const char *f : {"+x", "-x", "+y", "-y", "+z", "-z"})
        faces << QLatin1String(f) + QLatin1Char(':') + dwell;
    const QString sixPosition = faces.join(QLatin1Char(','));
    const QString stat = QStringLiteral("+z:") + QString::number(contents.staticSeconds) + QLatin1Char('s');
    const DemoRecording plan[] = {
        {store::StepKind::SixPosition, sixPosition, false, 5, tr("Six positions, before vibration")},
        {store::StepKind::StaticAllan, stat, false, 6, tr("Static, z up, before vibration")},
        {store::StepKind::SixPositionAfter, sixPosition, true, 11, tr("Six positions, after vibration")},
        {store::StepKind::StaticAllanAfter, stat, true, 12, tr("Static, z up, after vibration")},
    };
    double total = 0;
    for (const auto &r : plan)
        total += sim::PoseSequence::parse(r.sequence, error)->totalDuration();
    double done = 0;

    store::RecordingRepository recordings(c->db(), actor);
    for (const auto &r : plan) {
        auto seq = sim::PoseSequence::parse(r.sequence, error);
        if (!seq)
            return false;
        if (seq->dwells.size() > 1)
            seq->transition = contents.transitionSeconds;
        const sim::ImuModel m = r.damaged ? sim::DamageModel::paperVibration().apply(*model) : *model;
        sim::VirtualImu imu(m, sim::Environment::torino(), r.seed);
        store::Recording rec;
        rec.unitId = unit.id;
        rec.sessionId = session.id;
        rec.stepId = stepId(*full, r.stepKind);
        rec.sourceKind = store::SourceKind::Virtual;
        rec.sampleRate = m.sampleRate;
        rec.hasTemperature = m.temperature.enabled;
        rec.notes = r.notes;
        rec.source = {{QStringLiteral("preset"), m.name},
                      {QStringLiteral("seed"), QString::number(r.seed)},
                      {QStringLiteral("damaged"), r.damaged},
                      {QStringLiteral("sequence"), r.sequence},
                      {QStringLiteral("demo"), true}};
        if (!recordings.create(rec, error))
            return false;
        // Running while its recording is written, so the step has a start time as a real one would.
        if (rec.stepId && !sessions.setStepStatus(*rec.stepId, store::StepStatus::Running, error))
            return false;
        store::WriterOptions wo;
        wo.durable = false; // re-creatable from the seed
        store::RecordingWriter writer(c->path(), rec.id, wo);
        if (!writer.start(error))
            return false;
        const double before = done;
        const double length = seq->totalDuration();
        bool cancelled = false;
        sim::runSequence(imu, *seq, static_cast<std::size_t>(std::ceil(m.sampleRate)), [&](const SampleBlock &b) {
            if (!writer.append(b))
                return false;
            if (progress && !b.empty() && !progress((before + std::min(b.t.back(), length)) / total)) {
                cancelled = true;
                return false;
            }
            return true;
        });
        if (!writer.finish(error))
            return false;
        if (cancelled) {
            *error = tr("cancelled");
            return false;
        }
        done += length;
        if (seq->dwells.size() > 1) {
            double t = 0;
            for (std::size_t i = 0; i < seq->dwells.size(); ++i) {
                if (i > 0)
                    t += std::llround(seq->transition * m.sampleRate) / m.sampleRate;
                const double len = std::llround(seq->dwells[i].duration * m.sampleRate) / m.sampleRate;
                store::Segment s{0, rec.id, t, t + len, sim::faceName(seq->dwells[i].pose.up), store::SegmentKind::Position};
                if (!recordings.addSegment(s, error))
                    return false;
                t += len;
            }
        }
        if (rec.stepId && !sessions.setStepStatus(*rec.stepId, store::StepStatus::Done, error))
            return false;
    }
    if (progress)
        progress(1.0);
    return true;
}

DemoBuilder::DemoBuilder(QObject *parent) : QObject(parent) {}

DemoBuilder::~DemoBuilder()
{
    if (m_thread) {
        m_thread->requestInterruption();
        m_thread->wait();
    }
}

void DemoBuilder::start(const QString &databasePath, const DemoContents &contents)
{
    if (m_thread)
        return;
    auto result = std::make_shared<std::pair<bool, QString>>(false, QString());
    m_thread = QThread::create([this, databasePath, contents, result] {
        int last = -1;
        result->first = buildDemo(databasePath, contents, [this, &last](double f) {
            const int percent = static_cast<int>(f * 100);
            if (percent != last) {
                last = percent;
                Q_EMIT progress(percent); // queued to the GUI: this object lives there
            }
            return !QThread::currentThread()->isInterruptionRequested();
        }, &result->second);
    });
    connect(m_thread, &QThread::finished, this, [this, result] {
        m_thread->deleteLater();
        m_thread = nullptr;
        Q_EMIT finished(result->first, result->second);
    });
    m_thread->start(QThread::LowPriority);
}

} // namespace imulab::procedure
