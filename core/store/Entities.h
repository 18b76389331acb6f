#pragma once

#include "model/AcquisitionCounters.h"
#include "model/SampleBlock.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

// The rows of the lab database as plain values. Physical quantities are SI; times of day are
// ISO 8601 UTC strings as stored; ids are 0 until the row exists. Statuses and kinds are enums here;
// the database (and imulab-cli's output) spells them as keywords: store/Keywords.h.
namespace imulab::store {

enum class SessionStatus { Planned, Running, Complete, Aborted };
/// The steps of the paper's procedure; the *After ones repeat a characterisation after vibration.
enum class StepKind {
    SixPosition,
    StaticAllan,
    SignalTests,
    Vibration,
    SixPositionAfter,
    StaticAllanAfter,
    SignalTestsAfter,
    Comparison,
};
enum class StepStatus { Pending, Running, Done, Failed, Skipped };
/// Where a recording's samples came from: the virtual IMU, a serial device, or a file (or a replay).
enum class SourceKind { Virtual, Serial, Import };
enum class RecordingStatus { Recording, Complete, Interrupted };
/// What a labelled time span of a recording is: a six-position face (and a face's disturbed, excluded
/// or withdrawn stretch), or a stretch where samples were missing (gap) or arrived in a burst.
enum class SegmentKind { Position, Gap, Burst, Excluded, Disturbed, Withdrawn };
enum class ResultKind { Calibration, Allan, SignalTest, Comparison };

struct Unit
{
    qint64 id = 0;
    QString serial;
    QString model;
    QString manufacturer;
    std::optional<double> accelRange; ///< m/s², full scale (±)
    std::optional<double> gyroRange;  ///< rad/s, full scale (±)
    QString notes;
    QString createdAt;
    QString updatedAt;
};

struct Step
{
    qint64 id = 0;
    qint64 sessionId = 0;
    int position = 0;  ///< order inside the session, from 1
    StepKind kind = StepKind::SixPosition;
    StepStatus status = StepStatus::Pending;
    QString startedAt;
    QString endedAt;
    QString notes;
    QJsonObject parameters; ///< the step's plan (durations, rates, runs), SI; editable until it starts
    QString operatorName;   ///< who last started or ended it
    QString reason;         ///< why it was skipped, redone or run out of order (the last one given)
    QJsonObject state;      ///< what it has done so far (shaker time credited, runs recorded), for resuming
};

/// One reliability test campaign on one unit.
struct Session
{
    qint64 id = 0;
    qint64 unitId = 0;
    QString operatorName;
    QString procedure = QStringLiteral("de-pasquale-soma-2010");
    QString templateName; ///< the campaign template it was made from ("paper", "quick", "custom"); empty before campaigns
    SessionStatus status = SessionStatus::Planned;
    QString startedAt;
    QString endedAt;
    QString notes;
    QString createdAt;
    std::vector<Step> steps;

    /// The ordered steps of the paper's procedure: characterise, vibrate, characterise again, compare.
    static std::vector<Step> paperSteps();
};

struct Channel
{
    QString name;
    QString unit;
};

struct Recording
{
    qint64 id = 0;
    qint64 unitId = 0;
    std::optional<qint64> sessionId;
    std::optional<qint64> stepId;
    SourceKind sourceKind = SourceKind::Virtual;
    QJsonObject source;    ///< preset/seed, port/protocol/settings, or file
    double sampleRate = 0; ///< Hz, nominal
    bool hasTemperature = false;
    QString startedAt;
    QString endedAt;
    std::optional<double> tFirst; ///< s, source time of the first stored sample
    std::optional<double> tLast;
    qint64 sampleCount = 0;
    qint64 chunkCount = 0;
    AcquisitionCounters counters; ///< the part a recording stores: frames, checksum errors, missing samples, gaps, reconnections
    RecordingStatus status = RecordingStatus::Recording;
    QString error;
    QString contentHash; ///< hex SHA-256 over the chunks' SHA-256 digests, empty while recording
    QString notes;
    std::vector<Channel> channels; ///< in blob order; the device counter follows as uint64

    /// The value channels it has, from `channels` (all six motion channels when none are listed).
    [[nodiscard]] ChannelMask valueChannels() const;
    /// "acc_x, acc_y, acc_z, temp": the channels it has, for people and listings.
    [[nodiscard]] QString channelList() const;
    /// t, acc_x..z, gyro_x..z[, temp] with their SI units.
    static std::vector<Channel> standardChannels(bool withTemperature);
    /// t and the value channels of `mask`, in blob order, with their SI units.
    static std::vector<Channel> channelsFor(ChannelMask mask);
    /// What a recording from a bench source is, by the source description's `kind` (serial, virtual,
    /// replay, capture): a replay of a stored recording or of a raw capture is data imported again.
    static SourceKind sourceKindOf(QStringView deviceKind);
};

/// A labelled time span of a recording, e.g. one face of the six-position test.
struct Segment
{
    qint64 id = 0;
    qint64 recordingId = 0;
    double tStart = 0; ///< s, source time
    double tEnd = 0;
    QString label;     ///< +x, -x, +y, -y, +z, -z (for a gap: the samples missing)
    SegmentKind kind = SegmentKind::Position;
};

struct AllanPoint
{
    QString channel;
    double tau = 0;  ///< s
    double adev = 0; ///< channel unit
    std::optional<double> adevError;
    std::optional<qint64> clusters;
};

struct ResultInput
{
    qint64 recordingId = 0;
    QString contentHash; ///< filled from the recording when the result is stored
};

/// A calibration or Allan result with what produced it. Never edited: a correction is a new row
/// whose `supersedes` names the old one.
struct Result
{
    qint64 id = 0;
    ResultKind kind = ResultKind::Calibration;
    qint64 unitId = 0;
    std::optional<qint64> sessionId;
    std::optional<qint64> stepId;
    QJsonObject parameters;
    QJsonObject coefficients;
    QString inputsHash;
    QString softwareVersion;
    QString createdAt;
    QString createdBy;
    std::optional<qint64> supersedes;
    QString reason;
    std::vector<ResultInput> inputs;
    std::vector<AllanPoint> allanCurve;
};

struct AuditEntry
{
    qint64 id = 0;
    QString at;
    QString actor;
    QString action; ///< create, update, status, delete, correct, recover, import, ...
    QString entity; ///< unit, session, step, recording, segment, result, database
    std::optional<qint64> entityId;
    QJsonObject details;
};

} // namespace imulab::store
