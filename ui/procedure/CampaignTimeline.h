#pragma once

#include <QDateTime>
#include <QTableWidget>

#include <vector>

namespace imulab::procedure {
class Campaign;
}

namespace imulab::ui {

/// A campaign's steps as a timeline (objectName campaignSteps): one row per step with its status
/// (coloured), the planned start and end (the steps before it, their actual times where they ran,
/// and the planned durations), the actual start and end, how long it took, who moved it last and why,
/// and the ids of the recordings and results it produced. The next step is in bold with a ▶. A
/// double-click on a step's recordings asks Review to open one (recordingActivated).
class CampaignTimeline : public QTableWidget
{
    Q_OBJECT
public:
    enum Column { Position, Title, Status, Planned, PlannedStart, PlannedEnd, Started, Ended, Took, Operator, Reason,
                  Recordings, Results, ColumnCount };

    explicit CampaignTimeline(QWidget *parent = nullptr);

    /// Fills the rows from `campaign` at `now`; keeps the selected step selected.
    void fill(const procedure::Campaign &campaign, const QDateTime &now = QDateTime::currentDateTimeUtc());
    void clearSteps();
    /// The step position of `row`, 0 for none.
    [[nodiscard]] int positionAt(int row) const;
    [[nodiscard]] int rowOf(int position) const;
    /// The selected step, 0 for none.
    [[nodiscard]] int selectedPosition() const;
    /// The recording ids listed for the step in `row`.
    [[nodiscard]] std::vector<qint64> recordingIds(int row) const;
    [[nodiscard]] std::vector<qint64> resultIds(int row) const;

Q_SIGNALS:
    void recordingActivated(qint64 recordingId);
    /// A double-click on a step's results: the newest one.
    void resultActivated(qint64 resultId);

private:
    void cellActivated(int row, int column);
};

} // namespace imulab::ui
