#include "procedure/SixPositionStepStore.h"

#include "analysis/calibration/CalibrationJson.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"

#include <QJsonArray>

#include <algorithm>
#include <set>

namespace imulab::procedure {

using namespace store; // the repositories this step store is made of

namespace {
constexpr SegmentKind kPosition = SegmentKind::Position;
constexpr SegmentKind kExcluded = SegmentKind::Excluded;
constexpr SegmentKind kDisturbed = SegmentKind::Disturbed;
constexpr SegmentKind kWithdrawn = SegmentKind::Withdrawn;

void fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
}
} // namespace

SixPositionStepStore::SixPositionStepStore(const Connection &connection, qint64 unitId, qint64 sessionId, qint64 stepId)
    : m_db(connection), m_unitId(unitId), m_sessionId(sessionId), m_stepId(stepId)
{
}

SixPositionStepStore::~SixPositionStepStore()
{
    if (m_writer) {
        QString ignored;
        m_writer->finish(&ignored);
    }
}

int SixPositionStepStore::StoredPoses::count() const
{
    return int(std::count_if(poses.begin(), poses.end(), [](const auto &p) { return p.has_value(); }));
}

std::array<std::optional<calibration::AcquiredPose>, 6> SixPositionStepStore::load(QString *error)
{
    const StoredPoses stored = loadFrom(m_db, m_sessionId, m_stepId, error);
    adopt(stored);
    return stored.poses;
}

void SixPositionStepStore::adopt(const StoredPoses &stored)
{
    for (std::size_t i = 0; i < 6; ++i)
        if (stored.poses[i])
            m_poseRecording[i] = stored.recordings[i];
}

SixPositionStepStore::StoredPoses SixPositionStepStore::loadFrom(const Connection &db, qint64 sessionId,
                                                                 qint64 stepId, QString *error)
{
    StoredPoses stored;
    auto &out = stored.poses;
    RecordingRepository recordings(db, defaultActor());
    RecordingFilter filter;
    filter.sessionId = sessionId;
    auto list = recordings.list(filter, error);
    // Newest recording first; inside one, the latest segment wins.
    std::sort(list.begin(), list.end(), [](const Recording &a, const Recording &b) { return a.id > b.id; });
    std::array<bool, 6> decided{};
    RecordingReader reader(db);
    for (const Recording &r : list) {
        if (r.stepId != stepId)
            continue;
        auto segs = recordings.segments(r.id, error);
        std::sort(segs.begin(), segs.end(), [](const Segment &a, const Segment &b) {
            return a.tEnd != b.tEnd ? a.tEnd > b.tEnd : a.id > b.id;
        });
        for (const Segment &s : segs) {
            const auto o = calibration::parsePositionLabel(s.label);
            if (!o || decided[std::size_t(o->index())] || (s.kind != kPosition && s.kind != kWithdrawn))
                continue;
            const int i = o->index();
            decided[std::size_t(i)] = true;
            if (s.kind == kWithdrawn)
                continue;
            calibration::AcquiredPose pose;
            pose.tStart = s.tStart;
            pose.tEnd = s.tEnd;
            for (const Segment &d : segs)
                if (d.label == s.label && (d.kind == kExcluded || d.kind == kDisturbed) && d.tStart >= s.tStart
                    && d.tEnd <= s.tEnd)
                    pose.disturbances.push_back({d.tStart, d.tEnd, d.kind == kExcluded});
            auto block = reader.read(r.id, s.tStart, s.tEnd, error);
            if (!block)
                continue;
            calibration::Channels acc, gyro;
            std::vector<double> temp;
            for (std::size_t k = 0; k < block->size(); ++k) {
                const double t = block->t[k];
                const bool out = std::any_of(pose.disturbances.begin(), pose.disturbances.end(), [t](const auto &d) {
                    return d.excluded && t >= d.tStart && t <= d.tEnd;
                });
                if (out)
                    continue;
                for (int a = 0; a < 3; ++a) {
                    acc[std::size_t(a)].push_back(block->acc[std::size_t(a)][k]);
                    gyro[std::size_t(a)].push_back(block->gyro[std::size_t(a)][k]);
                }
                if (block->hasTemperature())
                    temp.push_back(block->temp[k]);
            }
            if (acc[0].size() < 2)
                continue;
            calibration::Section sec{o->name(), 0, acc[0].size(), o->up()};
            pose.stats = calibration::positionStats(sec, acc, gyro, temp);
            out[std::size_t(i)] = pose;
            stored.recordings[std::size_t(i)] = r.id;
        }
    }
    return stored;
}

bool SixPositionStepStore::beginRecording(double sampleRate, bool hasTemperature, SourceKind sourceKind,
                                          const QJsonObject &source, bool durable, QString *error)
{
    if (m_writer)
        return true;
    Recording r;
    r.unitId = m_unitId;
    r.sessionId = m_sessionId;
    r.stepId = m_stepId;
    r.sourceKind = sourceKind;
    r.source = source;
    r.sampleRate = sampleRate;
    r.hasTemperature = hasTemperature;
    r.channels = Recording::standardChannels(hasTemperature);
    r.notes = QStringLiteral("six-position wizard");
    if (!RecordingRepository(m_db, defaultActor()).create(r, error))
        return false;
    m_recordingId = r.id;
    WriterOptions options;
    options.durable = durable;
    m_writer = std::make_unique<RecordingWriter>(m_db.path(), r.id, options);
    if (!m_writer->start(error)) {
        m_writer.reset();
        return false;
    }
    SessionRepository(m_db, defaultActor()).setStepStatus(m_stepId, StepStatus::Running, nullptr);
    return true;
}

bool SixPositionStepStore::append(const SampleBlock &block) { return m_writer && m_writer->append(block); }

bool SixPositionStepStore::markPose(int index, const calibration::AcquiredPose &pose, QString *error)
{
    if (!m_recordingId) {
        fail(error, QStringLiteral("no recording is open"));
        return false;
    }
    RecordingRepository recordings(m_db, defaultActor());
    const QString label = calibration::Orientation::fromIndex(index).name();
    for (const auto &d : pose.disturbances) {
        Segment s{0, m_recordingId, d.tStart, d.tEnd, label, d.excluded ? kExcluded : kDisturbed};
        if (!recordings.addSegment(s, error))
            return false;
    }
    Segment s{0, m_recordingId, pose.tStart, pose.tEnd, label, kPosition};
    if (!recordings.addSegment(s, error))
        return false;
    m_poseRecording[std::size_t(index)] = m_recordingId;
    return true;
}

bool SixPositionStepStore::markWithdrawn(int index, double t, QString *error)
{
    m_poseRecording[std::size_t(index)] = 0;
    if (!m_recordingId) {
        fail(error, QStringLiteral("no recording is open"));
        return false;
    }
    Segment s{0, m_recordingId, t, t, calibration::Orientation::fromIndex(index).name(), kWithdrawn};
    return RecordingRepository(m_db, defaultActor()).addSegment(s, error).has_value();
}

bool SixPositionStepStore::finishRecording(QString *error)
{
    if (!m_writer)
        return true;
    const bool ok = m_writer->finish(error);
    m_writer.reset();
    return ok;
}

std::optional<qint64> SixPositionStepStore::saveResult(const calibration::SixPositionResult &r,
                                                       const QJsonObject &parameters, QString *error,
                                                       const std::optional<Supersedes> &supersedes)
{
    if (!finishRecording(error))
        return std::nullopt;
    Result res;
    res.kind = ResultKind::Calibration;
    res.unitId = m_unitId;
    res.sessionId = m_sessionId;
    res.stepId = m_stepId;
    res.parameters = parameters;
    res.coefficients = calibration::sixPositionResultToJson(r);
    std::set<qint64> ids(m_poseRecording.begin(), m_poseRecording.end());
    ids.erase(0);
    for (qint64 id : ids)
        res.inputs.push_back({id, {}});
    const auto id = storeStepResult(m_db, res, supersedes, error);
    if (id)
        SessionRepository(m_db, defaultActor()).setStepStatus(m_stepId, StepStatus::Done, nullptr);
    return id;
}

std::optional<Result> SixPositionStepStore::previousCalibration(QString *error) const
{
    const auto all = ResultRepository(m_db, defaultActor()).forUnit(m_unitId, true, error);
    for (auto it = all.rbegin(); it != all.rend(); ++it)
        if (it->kind == ResultKind::Calibration && it->stepId != m_stepId)
            return *it;
    return std::nullopt;
}

} // namespace imulab::procedure
