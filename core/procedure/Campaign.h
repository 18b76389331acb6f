#pragma once

#include "procedure/CampaignTemplate.h"
#include "store/Entities.h"

#include <QDateTime>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace imulab::store {
class Connection;
}

namespace imulab::procedure {

/// A reliability campaign for one unit: a session made from a template, whose steps run in the
/// paper's order over days. This is its state machine on the lab database; no GUI, no threads.
/// Each transition is one store write, audited; reopening the campaign (a restart of the app, another
/// bench) reads it back where it stood.
///
/// The rules: one step runs at a time; a step starts in order, or out of order with a reason (an
/// *after* step before the vibration is done is the case the paper warns of); a done or skipped step
/// is redone with a reason, its old results kept and superseded by the new ones; a skip and a failure
/// need a reason; the campaign is complete when every step is done or skipped.
class Campaign
{
public:
    /// Creates the campaign for the unit with `unitSerial` from `plan` (the unit must exist).
    static std::optional<qint64> create(const store::Connection &db, const QString &unitSerial, const CampaignTemplate &plan,
                                        const QString &operatorName, QString *error);
    /// Reads campaign (session) `sessionId`; nullopt with a reason when there is none.
    static std::optional<Campaign> open(const store::Connection &db, qint64 sessionId, const QString &actor, QString *error);

    [[nodiscard]] const store::Session &session() const { return m_session; }
    [[nodiscard]] const std::vector<store::Step> &steps() const { return m_session.steps; }
    [[nodiscard]] const store::Step *step(int position) const;
    [[nodiscard]] QString unitSerial() const { return m_serial; }
    /// Reads the campaign again (after another connection or a runner moved it).
    bool reload(QString *error);

    /// The step to run next: the first one neither done nor skipped (nullopt when none is left).
    [[nodiscard]] std::optional<int> nextStep() const;
    [[nodiscard]] std::optional<int> runningStep() const;
    [[nodiscard]] bool complete() const;

    /// Whether step `position` may start now: at once, with a reason (`why` says what it excuses), or not.
    struct StartCheck
    {
        enum class Verdict { Allowed, NeedsReason, Refused } verdict = Verdict::Allowed;
        QString why;
    };
    [[nodiscard]] StartCheck checkStart(int position) const;
    /// Starts (or redoes) step `position`; `reason` is required when checkStart() says so.
    bool start(int position, const QString &reason, QString *error);
    /// The running step is done (its recordings and results are in the store).
    bool finish(int position, QString *error);
    bool fail(int position, const QString &reason, QString *error);
    bool skip(int position, const QString &reason, QString *error);
    /// Replaces the parameters of a pending step.
    bool setParameters(int position, const QJsonObject &parameters, QString *error);
    /// A custom plan: a step of `kind` with its template's default parameters inserted at
    /// `position`, a step removed, or moved to `to`; only among steps that have not started.
    bool addStep(int position, store::StepKind kind, QString *error);
    bool removeStep(int position, QString *error);
    bool moveStep(int from, int to, QString *error);
    /// Notes what the running step has done so far (for resume).
    bool setState(int position, const QJsonObject &state, QString *error);

    /// A static recording step left running with its last recording interrupted (the app closed,
    /// the power cut, a stop) and no choice made yet: on reopening the technician either continues
    /// with a new recording of the time still missing (the step then has several, analysed joined,
    /// the gaps between them stated) or restarts (the interrupted one stays linked to the step and is
    /// left out of the analysis).
    struct Interruption
    {
        store::Recording recording;
        double recordedSeconds = 0; ///< of the step's planned recording, kept so far (joined ones included)
        double plannedSeconds = 0;
    };
    [[nodiscard]] std::optional<Interruption> interruption(int position) const;
    bool continueAfterInterruption(int position, QString *error);
    bool restartAfterInterruption(int position, const QString &reason, QString *error);
    /// What a static step's runner records and analyses, from its state: the recordings the next one
    /// is joined to, and the seconds of the planned recording still to record.
    struct StaticPlan
    {
        std::vector<qint64> joined;
        double remainingSeconds = 0;
    };
    /// nullopt with why when an interruption waits for its choice.
    [[nodiscard]] std::optional<StaticPlan> staticPlan(int position, QString *why) const;

    /// The recordings and the results a step produced, oldest first; superseded results included
    /// (Result::supersedes names what a newer one replaced).
    [[nodiscard]] std::vector<store::Recording> recordings(int position, QString *error = nullptr) const;
    [[nodiscard]] std::vector<store::Result> results(int position, QString *error = nullptr) const;
    /// The step's current (not superseded) result of `kind`, if any.
    [[nodiscard]] std::optional<store::Result> currentResult(int position, store::ResultKind kind) const;
    /// The same among the results `which` accepts (one of a step's several signal-test runs).
    [[nodiscard]] std::optional<store::Result> currentResult(int position, store::ResultKind kind,
                                                             const std::function<bool(const store::Result &)> &which) const;
    /// Every current result of `kind` of the step (a step's signal-test runs), oldest first.
    [[nodiscard]] std::vector<store::Result> currentResults(int position, store::ResultKind kind) const;

    /// Where the campaign stands, for a list and the campaign page.
    struct Progress
    {
        int done = 0;   ///< steps done or skipped
        int total = 0;
        QString current;                 ///< "vibration y endurance", "static recording (Allan), after", or empty
        double plannedSeconds = 0;       ///< all steps
        double spentSeconds = 0;         ///< from the first start to now, or to the last end
        double remainingSeconds = 0;     ///< planned time of the steps not done (the running one in part)
        std::optional<QDateTime> eta;    ///< now + remaining, while not complete
    };
    [[nodiscard]] Progress progress(const QDateTime &now = QDateTime::currentDateTimeUtc()) const;
    /// "5/8 steps, vibration y endurance"
    [[nodiscard]] QString summary() const;

    /// The fraction of the planned endurance time the vibration step has credited (0…1): what the
    /// virtual unit's damage is scaled by.
    [[nodiscard]] double enduranceCredited() const;
    /// Who acts on the campaign (the audit log's actor).
    [[nodiscard]] const QString &actor() const { return m_actor; }

private:
    Campaign(const store::Connection &db, QString actor) : m_db(&db), m_actor(std::move(actor)) {}
    bool setStatus(int position, store::StepStatus status, const QString &reason, QString *error);
    /// The step, or nullptr and "no step N".
    const store::Step *existing(int position, QString *error) const;
    const store::Connection *m_db;
    QString m_actor;
    store::Session m_session;
    QString m_serial;
    /// The session's recordings and the unit's results, read on first use after each reload().
    mutable std::optional<std::vector<store::Recording>> m_recordings;
    mutable std::optional<std::vector<store::Result>> m_results;
};

/// Where a session stands as a campaign, and in one line ("5/8 steps, vibration y endurance"), from
/// the session alone (a list of sessions needs no Campaign each).
Campaign::Progress campaignProgress(const store::Session &session, const QDateTime &now = QDateTime::currentDateTimeUtc());
QString campaignSummary(const store::Session &session);

/// The section of a vibration step that is running or next, from its state ("y endurance"); empty when
/// all are credited.
QString currentVibrationSection(const store::Step &step);

} // namespace imulab::procedure
