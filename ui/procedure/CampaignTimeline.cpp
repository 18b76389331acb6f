#include "procedure/CampaignTimeline.h"

#include "Theme.h"
#include "lab/DisplayNames.h"
#include "procedure/Campaign.h"
#include "units/Duration.h"

#include <QCursor>
#include <QHeaderView>
#include <QMenu>

#include <algorithm>
#include <set>

namespace imulab::ui {

namespace {
constexpr int kIdsRole = Qt::UserRole + 1; ///< QList<qint64> as QVariantList on the Recordings / Results cells

QDateTime parseTime(const QString &iso)
{
    QDateTime t = QDateTime::fromString(iso, Qt::ISODateWithMs);
    if (!t.isValid())
        t = QDateTime::fromString(iso, Qt::ISODate);
    return t;
}

QString timeText(const QDateTime &t)
{
    return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) : QString();
}

/// A tint that reads on the light and the dark palette alike.
QColor statusTint(store::StepStatus status)
{
    const bool dark = Theme::instance().kind() == Theme::Kind::Dark;
    switch (status) {
    case store::StepStatus::Running: return dark ? QColor(0x1f, 0x4e, 0x79) : QColor(0xcf, 0xe2, 0xf3);
    case store::StepStatus::Done: return dark ? QColor(0x27, 0x5e, 0x2f) : QColor(0xd4, 0xed, 0xd4);
    case store::StepStatus::Failed: return dark ? QColor(0x7a, 0x26, 0x26) : QColor(0xf6, 0xd0, 0xd0);
    case store::StepStatus::Skipped: return dark ? QColor(0x6e, 0x55, 0x1c) : QColor(0xfb, 0xe8, 0xc0);
    case store::StepStatus::Pending: break;
    }
    return {};
}

/// The next step, while it waits.
QColor nextTint()
{
    return Theme::instance().kind() == Theme::Kind::Dark ? QColor(0x5a, 0x52, 0x20) : QColor(0xff, 0xf4, 0xb8);
}

QString resultKindName(store::ResultKind kind)
{
    switch (kind) {
    case store::ResultKind::Calibration: return CampaignTimeline::tr("calibration");
    case store::ResultKind::Allan: return CampaignTimeline::tr("Allan");
    case store::ResultKind::SignalTest: return CampaignTimeline::tr("signal test");
    case store::ResultKind::Comparison: return CampaignTimeline::tr("comparison");
    }
    return {};
}

QTableWidgetItem *cell(const QString &text, const QString &tip = {})
{
    auto *i = new QTableWidgetItem(text);
    i->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    if (!tip.isEmpty())
        i->setToolTip(tip);
    return i;
}
} // namespace

CampaignTimeline::CampaignTimeline(QWidget *parent) : QTableWidget(0, ColumnCount, parent)
{
    setObjectName(QStringLiteral("campaignSteps"));
    // Times of day in the bench's local time (when to come back); the store keeps them in UTC.
    setHorizontalHeaderLabels({tr("#"), tr("Step"), tr("Status"), tr("Planned"), tr("Planned start (local)"),
                               tr("Planned end (local)"), tr("Started (local)"), tr("Ended (local)"), tr("Took"), tr("Operator"), tr("Reason"), tr("Recordings"),
                               tr("Results")});
    horizontalHeaderItem(Planned)->setToolTip(tr("Bench time the step's plan takes (its parameters)"));
    horizontalHeaderItem(PlannedStart)->setToolTip(
        tr("Local time. Steps that ran: their actual start; the others: after the step before them, at the "
           "earliest now, with the planned durations"));
    horizontalHeaderItem(Took)->setToolTip(tr("Wall-clock time from the step's start to its end (or to now)"));
    horizontalHeaderItem(Recordings)->setToolTip(tr("Recording ids; double-click to open one in Review"));
    horizontalHeaderItem(Results)->setToolTip(tr("Result ids and kinds; a superseded result (a redo replaced it) is marked"));
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setWordWrap(false);
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setSectionResizeMode(Reason, QHeaderView::Stretch);
    connect(this, &QTableWidget::cellDoubleClicked, this, &CampaignTimeline::cellActivated);
}

void CampaignTimeline::clearSteps() { setRowCount(0); }

void CampaignTimeline::fill(const procedure::Campaign &campaign, const QDateTime &now)
{
    const int selected = selectedPosition();
    const auto &steps = campaign.steps();
    const auto next = campaign.nextStep();
    setRowCount(int(steps.size()));
    // The forecast: a step that ran starts when it did; the next one after the end of the one before,
    // at the earliest now.
    QDateTime cursor = now;
    if (const QDateTime t = parseTime(campaign.session().startedAt); t.isValid())
        cursor = t;
    for (int row = 0; row < int(steps.size()); ++row) {
        const store::Step &s = steps[std::size_t(row)];
        const double planned = procedure::plannedSeconds(s.kind, s.parameters);
        const QDateTime started = parseTime(s.startedAt), ended = parseTime(s.endedAt);
        QDateTime plannedStart;
        if (started.isValid())
            plannedStart = started;
        else
            plannedStart = std::max(cursor, now);
        const QDateTime plannedEnd = plannedStart.addMSecs(qint64(planned * 1000));
        if (ended.isValid() && s.status != store::StepStatus::Running)
            cursor = ended;
        else if (s.status == store::StepStatus::Running)
            cursor = std::max(plannedEnd, now);
        else if (s.status == store::StepStatus::Pending)
            cursor = plannedEnd;

        const bool isNext = next && *next == s.position;
        setItem(row, Position, cell((isNext ? QStringLiteral("▶ ") : QString()) + QString::number(s.position),
                                    isNext ? tr("The next step") : QString()));
        item(row, Position)->setData(Qt::UserRole, s.position);
        setItem(row, Title, cell(procedure::stepTitle(s.kind)));
        setItem(row, Status, cell(statusName(s.status)));
        setItem(row, Planned, cell(planned > 0 ? units::formatDuration(planned) : tr("—"),
                                   planned > 0 ? QString() : tr("An analysis, no bench time")));
        setItem(row, PlannedStart, cell(timeText(plannedStart)));
        setItem(row, PlannedEnd, cell(planned > 0 ? timeText(plannedEnd) : QString()));
        setItem(row, Started, cell(timeText(started)));
        setItem(row, Ended, cell(s.status == store::StepStatus::Running ? QString() : timeText(ended)));
        QString took;
        if (started.isValid()) {
            const QDateTime until = ended.isValid() && s.status != store::StepStatus::Running ? ended : now;
            took = units::formatDuration(std::max(0.0, double(started.msecsTo(until)) / 1000.0));
        }
        setItem(row, Took, cell(took));
        setItem(row, Operator, cell(s.operatorName));
        setItem(row, Reason, cell(s.reason, s.reason));

        QStringList recText;
        QVariantList recIds;
        for (const auto &r : campaign.recordings(s.position)) {
            recText << QString::number(r.id);
            recIds << r.id;
        }
        auto *rec = cell(recText.join(QStringLiteral(", ")),
                         recIds.isEmpty() ? QString() : tr("Double-click to open in Review"));
        rec->setData(kIdsRole, recIds);
        setItem(row, Recordings, rec);

        const auto results = campaign.results(s.position);
        std::set<qint64> superseded;
        for (const auto &r : results)
            if (r.supersedes)
                superseded.insert(*r.supersedes);
        QStringList resText;
        QVariantList resIds;
        for (const auto &r : results) {
            QString t = tr("%1 %2").arg(r.id).arg(resultKindName(r.kind));
            if (superseded.count(r.id))
                t = tr("%1 (superseded)").arg(t);
            resText << t;
            resIds << r.id;
        }
        auto *res = cell(resText.join(QStringLiteral(", ")));
        res->setData(kIdsRole, resIds);
        setItem(row, Results, res);

        const QColor tint = isNext && s.status == store::StepStatus::Pending ? nextTint() : statusTint(s.status);
        QFont font = this->font();
        font.setBold(isNext);
        for (int c = 0; c < ColumnCount; ++c) {
            QTableWidgetItem *i = this->item(row, c);
            i->setFont(font);
            if (tint.isValid()) {
                i->setBackground(tint);
                i->setForeground(Theme::instance().kind() == Theme::Kind::Dark ? QColor(0xf0, 0xf0, 0xf0) : QColor(Qt::black));
            }
        }
    }
    // Only the technician's choice is kept selected: a selection made here would hide the next step's
    // highlight and the status colours under the selection colour.
    if (const int keep = selected > 0 ? rowOf(selected) : -1; keep >= 0)
        selectRow(keep);
    else
        clearSelection();
}

int CampaignTimeline::positionAt(int row) const
{
    const QTableWidgetItem *i = row >= 0 && row < rowCount() ? item(row, Position) : nullptr;
    return i ? i->data(Qt::UserRole).toInt() : 0;
}

int CampaignTimeline::rowOf(int position) const
{
    for (int row = 0; row < rowCount(); ++row)
        if (positionAt(row) == position)
            return row;
    return -1;
}

int CampaignTimeline::selectedPosition() const
{
    const auto rows = selectionModel() ? selectionModel()->selectedRows() : QModelIndexList{};
    return rows.isEmpty() ? 0 : positionAt(rows.first().row());
}

namespace {
std::vector<qint64> idsOf(const QTableWidgetItem *i)
{
    std::vector<qint64> ids;
    if (i)
        for (const auto &v : i->data(kIdsRole).toList())
            ids.push_back(v.toLongLong());
    return ids;
}
} // namespace

std::vector<qint64> CampaignTimeline::recordingIds(int row) const { return idsOf(item(row, Recordings)); }
std::vector<qint64> CampaignTimeline::resultIds(int row) const { return idsOf(item(row, Results)); }

void CampaignTimeline::cellActivated(int row, int column)
{
    if (column == Results) {
        const auto results = resultIds(row);
        if (!results.empty())
            Q_EMIT resultActivated(results.back());
        return;
    }
    if (column != Recordings)
        return;
    const auto ids = recordingIds(row);
    if (ids.size() == 1) {
        Q_EMIT recordingActivated(ids.front());
        return;
    }
    if (ids.empty())
        return;
    // Several (the signal-test runs): pick one.
    QMenu menu(this);
    for (qint64 id : ids)
        menu.addAction(tr("Open recording %1 in Review").arg(id), this, [this, id] { Q_EMIT recordingActivated(id); });
    menu.exec(QCursor::pos());
}

} // namespace imulab::ui
