#pragma once

#include "analysis/calibration/SixPosition.h"
#include "analysis/calibration/SixPositionProcedure.h"
#include "io/ImuSource.h"
#include "sim/ImuModel.h"
#include "store/Entities.h"

#include <QLoggingCategory>
#include <QJsonObject>
#include <QObject>
#include <QPointer>

#include <memory>
#include <optional>

Q_DECLARE_LOGGING_CATEGORY(lcWizard)

namespace imulab::io {
class SimulatedSource;
struct GapEvent;
}
namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

class SixPositionStepStore;

/// What the set-up page decides. SI inside (s, m/s², rad).
struct SixPositionSettings
{
    QString databasePath;
    QString unitSerial;
    qint64 sessionId = 0;       ///< 0: a new session with the paper's steps
    store::StepKind stepKind = store::StepKind::SixPosition;
    calibration::ProcedureConfig procedure;
    std::optional<double> latitude; ///< rad, for the gyro Earth-rate removal
    /// Where the samples come from: the wizard's own virtual IMU (with the fixture), or the bench
    /// device connected on the Live tab (serial port, replay, capture), attached with attachDevice().
    enum class Source { Virtual, Device } source = Source::Virtual;
    // The virtual IMU.
    sim::ImuModel model;
    std::uint64_t seed = 1;
    double sourceSpeed = 1.0;   ///< 1 = real time; 0 = unpaced (tests)
    // The bench device: its description (as recordings store it) and nominal rate, Hz.
    QJsonObject deviceDescription;
    double deviceRate = 0;
};

/// One run of the six-position wizard, without widgets: the database step, the source, the state
/// machine, the recording, and the result. Lives in the GUI thread; nothing in it blocks for long
/// (the recording is written by its own thread).
class SixPositionRun : public QObject
{
    Q_OBJECT
public:
    explicit SixPositionRun(QObject *parent = nullptr);
    ~SixPositionRun() override;

    /// Opens the database, finds or adds the unit, the session and its step, and loads the positions
    /// acquired earlier. False with a reason.
    bool open(const SixPositionSettings &settings, QString *error);
    /// Starts recording and the source (the virtual IMU), or the recording of the attached device.
    bool start(QString *error);
    /// Stops the source and closes the recording (what was acquired stays in the store).
    void stop();
    /// The bench device to take samples from (it lives on its acquisition thread; its batches reach
    /// the run queued). Null detaches: a dwell in progress is restarted (the unit may have been moved
    /// while no samples came) and the run's recording is closed; attaching again goes on in a new one.
    void attachDevice(io::ImuSource *device, const QJsonObject &description);
    [[nodiscard]] bool hasDevice() const { return m_device != nullptr; }

    [[nodiscard]] bool isOpen() const { return m_procedure != nullptr; }
    [[nodiscard]] calibration::SixPositionProcedure *procedure() const { return m_procedure.get(); }
    [[nodiscard]] io::SimulatedSource *source() const { return m_source.get(); }
    [[nodiscard]] const SixPositionSettings &settings() const { return m_settings; }
    [[nodiscard]] qint64 unitId() const { return m_unitId; }
    [[nodiscard]] qint64 sessionId() const { return m_sessionId; }
    [[nodiscard]] qint64 stepId() const { return m_stepId; }
    /// Whether the positions acquired earlier are still being read back (start() waits for them).
    [[nodiscard]] bool isLoading() const { return m_loading; }
    [[nodiscard]] int resumedPoses() const { return m_resumed; }
    [[nodiscard]] qint64 samplesRecorded() const { return m_samples; }

    /// The closed form over the six acquired positions.
    std::optional<calibration::SixPositionResult> compute(QString *error) const;
    /// Saves `r` as the step's calibration result and reads it back; the stored row's id.
    std::optional<qint64> save(const calibration::SixPositionResult &r, QString *error);
    /// The unit's previous calibration (another step), if any.
    [[nodiscard]] std::optional<store::Result> previousCalibration() const;

Q_SIGNALS:
    void message(const QString &text);
    /// The positions acquired earlier are restored (`count` of them); the acquisition may start.
    void storedPosesLoaded(int count);

private:
    void onSamples(const SampleBlock &block);
    void onLinkLost(const QString &why, bool closeRecording);
    bool beginRecording(bool hasTemperature, QString *error);
    void loadStoredPoses();

    SixPositionSettings m_settings;
    std::unique_ptr<store::Connection> m_db;
    std::unique_ptr<SixPositionStepStore> m_store;
    std::unique_ptr<calibration::SixPositionProcedure> m_procedure;
    std::unique_ptr<io::SimulatedSource> m_source;
    QPointer<io::ImuSource> m_device;
    QList<QMetaObject::Connection> m_deviceConnections;
    bool m_started = false;
    bool m_loading = false;
    bool m_startPending = false;
    quint64 m_generation = 0;
    qint64 m_unitId = 0, m_sessionId = 0, m_stepId = 0;
    int m_resumed = 0;
    qint64 m_samples = 0;
};

} // namespace imulab::procedure
