#pragma once

#include "procedure/Campaign.h"

#include <QString>

#include <cstdint>
#include <functional>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

/// How a campaign runs on the virtual IMU.
struct VirtualRunOptions
{
    QString preset = QStringLiteral("paper");
    std::uint64_t seed = 1;
    /// Bench time per wall-clock second: 1 = real time, 1000 = a 12 h recording in 43 s, 0 = as fast as
    /// the machine goes. Anything but 1 is a demo and says so in each recording's source.
    double timeFactor = 1.0;
    /// The paper's damage after the vibration (off: the same unit after as before, a control run).
    bool damage = true;
};

/// Runs the steps of a campaign on the virtual IMU, into the lab database, as the bench would: the six
/// positions (one recording with a labelled segment per face, then the calibration result), the
/// static recording (warm-up, recording, then the Allan result with intervals and the noise fit), the
/// signal-test runs (the unit on a shaker, sine and sweep, one recording each, linked to the step),
/// and the vibration (the virtual shaker's events in the step's vibration log). After the
/// vibration, the unit carries the paper's damage in proportion to the endurance time credited (unless
/// the options say no). The comparison is the analysis of what the others stored (runComparisonStep),
/// as on a real bench.
///
/// On the calling thread; a long step reports progress and may be cancelled through `progress`.
class VirtualStepRunner
{
public:
    /// 0…1 of the step and what it is doing; returning false cancels (the step stays running).
    using Progress = std::function<bool(double fraction, const QString &what)>;

    VirtualStepRunner(const store::Connection &db, Campaign &campaign, VirtualRunOptions options);

    /// Runs the running step `position` to its end and marks it done; a redo's results supersede the
    /// step's earlier ones with the step's reason. False with a reason on failure or cancel.
    bool run(int position, const Progress &progress, QString *error);

private:
    bool runSixPosition(const store::Step &step, const Progress &progress, QString *error);
    bool runStatic(const store::Step &step, const Progress &progress, QString *error);
    bool runSignalTests(const store::Step &step, const Progress &progress, QString *error);
    bool runVibration(const store::Step &step, const Progress &progress, QString *error);
    /// Sleeps so that `benchSeconds` of bench time take benchSeconds / timeFactor of wall time since
    /// the last pace(0).
    void pace(double benchSeconds);

    const store::Connection &m_db;
    Campaign &m_campaign;
    VirtualRunOptions m_options;
    qint64 m_paceStartMs = 0;
};

} // namespace imulab::procedure
