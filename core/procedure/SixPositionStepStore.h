#pragma once

#include "analysis/calibration/SixPosition.h"
#include "analysis/calibration/SixPositionProcedure.h"
#include "procedure/StepResult.h"
#include "store/Entities.h"
#include "store/RecordingWriter.h"

#include <QJsonObject>

#include <array>
#include <memory>
#include <optional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

/// The six-position step of a session in the lab database: one recording per run of the wizard with
/// a labelled `position` segment per acquired pose (plus `excluded` / `disturbed` spans and a
/// `withdrawn` mark when a pose is redone), and the calibration result that links the recordings it
/// used. Reopening the step finds the positions already acquired (resume).
class SixPositionStepStore
{
public:
    /// On `connection`, which outlives the store (its recording writer opens one of its own).
    SixPositionStepStore(const store::Connection &connection, qint64 unitId, qint64 sessionId, qint64 stepId);
    ~SixPositionStepStore();

    /// What earlier runs of a step left: each position's statistics and the recording it lies in.
    struct StoredPoses
    {
        std::array<std::optional<calibration::AcquiredPose>, 6> poses;
        std::array<qint64, 6> recordings{};
        [[nodiscard]] int count() const;
    };
    /// The positions acquired in earlier runs of the step, newest first wins, withdrawn ones left out;
    /// their statistics recomputed from the stored samples without the excluded spans. Reads only, on
    /// any connection: a worker thread with its own keeps a long step from pausing the GUI.
    static StoredPoses loadFrom(const store::Connection &connection, qint64 sessionId, qint64 stepId, QString *error);
    /// Takes over what loadFrom() found (the result links those recordings).
    void adopt(const StoredPoses &stored);
    /// loadFrom() on this store's connection, adopted.
    std::array<std::optional<calibration::AcquiredPose>, 6> load(QString *error);

    /// Opens the run's recording and its writer (`durable`: synchronous=FULL, for live hardware).
    bool beginRecording(double sampleRate, bool hasTemperature, store::SourceKind sourceKind, const QJsonObject &source,
                        bool durable, QString *error);
    [[nodiscard]] bool recording() const { return m_writer != nullptr; }
    [[nodiscard]] qint64 recordingId() const { return m_recordingId; }
    bool append(const SampleBlock &block);
    /// Labels an acquired pose in the run's recording.
    bool markPose(int index, const calibration::AcquiredPose &pose, QString *error);
    /// Notes that a pose is to be redone (it no longer counts on reopening).
    bool markWithdrawn(int index, double t, QString *error);
    /// Closes the run's recording (complete).
    bool finishRecording(QString *error);


    /// Stores the calibration result of the step with every recording its positions came from, and
    /// marks the step done. Closes the run's recording first.
    /// A redo's result supersedes the step's earlier one (`supersedes`).
    std::optional<qint64> saveResult(const calibration::SixPositionResult &r, const QJsonObject &parameters,
                                     QString *error, const std::optional<Supersedes> &supersedes = std::nullopt);
    /// The unit's latest current calibration result from another step, if any.
    [[nodiscard]] std::optional<store::Result> previousCalibration(QString *error = nullptr) const;

private:
    const store::Connection &m_db;
    qint64 m_unitId, m_sessionId, m_stepId;
    qint64 m_recordingId = 0;
    std::unique_ptr<store::RecordingWriter> m_writer;
    std::array<qint64, 6> m_poseRecording{}; ///< where each acquired pose lies
};

} // namespace imulab::procedure
