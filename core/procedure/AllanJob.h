#pragma once

#include "analysis/allan/AllanCurve.h"

#include <QObject>
#include <QStringList>
#include <QThread>
#include <QVector>

#include <vector>

#include <atomic>
#include <limits>
#include <memory>
#include <optional>

namespace imulab::procedure {

/// What an Allan job delivers: the curves, the τ0 they assume and what the time base says about it.
struct AllanCurves
{
    QVector<allan::AllanCurve> curves;
    double tau0 = 0;      ///< s
    long long gaps = 0;   ///< holes in the time base (allan::timeBase)
    QString warning;      ///< allan::gapWarning(), empty without gaps
    /// A joined analysis (Request::joined): the recordings in the order analysed, and the wall-clock
    /// seconds between the end of each and the start of the next, stated with the result.
    std::vector<long long> recordings;
    std::vector<double> joinGaps;
};

/// Reads a recording's channels and computes their OADEV curves, noise fits and bias-instability
/// regions on a worker thread. Progress arrives on the GUI thread at most ten times a second;
/// cancel() stops at the next progress report. Errors are values (failed()), never dialogs.
class AllanJob : public QObject
{
    Q_OBJECT
public:
    struct Request
    {
        QString path;        ///< a text table with a t/time column (the simulate CSV format)
        /// Or a stored recording (when databasePath is set): samples with t in [t0, t1] of recording
        /// `recordingId`, read on the worker thread through a connection of its own. Columns are
        /// acc_x … gyro_z.
        QString databasePath;
        qint64 recordingId = 0;
        /// Recordings analysed before `recordingId`, joined in this order: a static step continued
        /// after an interruption. Each whole; t0 and t1 apply to `recordingId` alone then.
        std::vector<qint64> joined;
        double t0 = -std::numeric_limits<double>::infinity();
        double t1 = std::numeric_limits<double>::infinity();
        QStringList columns; ///< channels to analyse
        QString label;       ///< appended to each curve's label ("before", a file name…)
        double c = 1.4142135623730951; ///< bias-instability region factor
    };

    explicit AllanJob(QObject *parent = nullptr);
    ~AllanJob() override;

    /// Starts unless a computation is still busy (then returns false and changes nothing).
    bool start(const Request &request);
    void cancel();
    /// Busy from start() until its result (finished, failed or cancelled) has been delivered.
    [[nodiscard]] bool isRunning() const { return m_busy; }

Q_SIGNALS:
    void progress(int percent, const QString &what);
    void finished(const imulab::procedure::AllanCurves &result);
    void failed(const QString &reason);
    void cancelled();

private:
    std::unique_ptr<QThread> m_thread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_busy = false;
};

/// The computation itself, usable without a thread (tests, the benchmark): the samples read, τ0 and
/// the gap check by allan::timeBase(), each channel by allan::analyseChannel() with OADEV at 20 τ
/// per decade and 68 % intervals, the fit when it can be made: the rules `imulab-cli allan` follows.
/// `progress` gets 0…1 and the channel name; returning false cancels (nothing, `error` empty).
std::optional<AllanCurves> computeAllanCurves(const AllanJob::Request &request,
                                              const std::function<bool(double, const QString &)> &progress,
                                              QString *error);

} // namespace imulab::procedure
Q_DECLARE_METATYPE(imulab::procedure::AllanCurves)
