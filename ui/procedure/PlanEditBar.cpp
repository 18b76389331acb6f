#include "procedure/PlanEditBar.h"

#include "procedure/CampaignTemplate.h"
#include "procedure/StepEditorDialog.h"
#include "store/Keywords.h"
#include "units/Duration.h"

#include <QHBoxLayout>
#include <QInputDialog>
#include <QPushButton>

namespace imulab::ui {

namespace {

constexpr store::StepKind kKinds[] = {store::StepKind::SixPosition,      store::StepKind::StaticAllan,
                                      store::StepKind::SignalTests,      store::StepKind::Vibration,
                                      store::StepKind::SixPositionAfter, store::StepKind::StaticAllanAfter,
                                      store::StepKind::SignalTestsAfter, store::StepKind::Comparison};

} // namespace

PlanEditBar::PlanEditBar(QWidget *parent) : QWidget(parent)
{
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    const auto button = [&](const QString &text, const char *name, const QString &tip) {
        auto *b = new QPushButton(text, this);
        b->setObjectName(QLatin1String(name));
        b->setToolTip(tip);
        row->addWidget(b);
        return b;
    };
    m_edit = button(tr("Parameters…"), "campaignEditStep", tr("Change the selected step's parameters before it starts"));
    m_add = button(tr("Add step…"), "campaignAddStep", tr("Add a step after the selected one, with its template's parameters"));
    m_remove = button(tr("Remove"), "campaignRemoveStep", tr("Remove the selected step (only one that has not started)"));
    m_up = button(tr("Move up"), "campaignMoveUp", tr("Do the selected step one place earlier"));
    m_down = button(tr("Move down"), "campaignMoveDown", tr("Do the selected step one place later"));
    connect(m_edit, &QPushButton::clicked, this, [this] { editParameters(m_position); });
    connect(m_add, &QPushButton::clicked, this, [this] { addAfter(m_position); });
    connect(m_remove, &QPushButton::clicked, this, [this] { remove(m_position); });
    connect(m_up, &QPushButton::clicked, this, [this] { move(m_position, -1); });
    connect(m_down, &QPushButton::clicked, this, [this] { move(m_position, 1); });
    m_editor = [this](const store::Step &s, const QString &templateName) -> std::optional<QJsonObject> {
        StepEditorDialog dialog(s.position, s.kind, s.parameters, templateName, this);
        if (dialog.exec() != QDialog::Accepted)
            return std::nullopt;
        return dialog.parameters();
    };
    m_picker = [this]() -> std::optional<store::StepKind> {
        QStringList titles;
        for (const auto k : kKinds)
            titles << procedure::stepTitle(k);
        bool ok = false;
        const QString picked = QInputDialog::getItem(this, tr("Add a step"), tr("Kind of step:"), titles, 0, false, &ok);
        const auto at = titles.indexOf(picked);
        return ok && at >= 0 ? std::optional(kKinds[at]) : std::nullopt;
    };
    update();
}

void PlanEditBar::setTarget(procedure::Campaign *campaign, int position, bool writable)
{
    m_campaign = campaign;
    m_position = position;
    m_writable = writable;
    update();
}

void PlanEditBar::update()
{
    const store::Step *s = m_campaign && m_position ? m_campaign->step(m_position) : nullptr;
    const bool pending = m_writable && s && s->status == store::StepStatus::Pending;
    const auto pendingAt = [&](int p) {
        const store::Step *o = m_campaign ? m_campaign->step(p) : nullptr;
        return o && o->status == store::StepStatus::Pending;
    };
    m_edit->setEnabled(pending);
    m_add->setEnabled(m_writable && m_campaign && (!s || pendingAt(m_position + 1) || !m_campaign->step(m_position + 1)));
    m_remove->setEnabled(pending && m_campaign->steps().size() > 1);
    m_up->setEnabled(pending && pendingAt(m_position - 1));
    m_down->setEnabled(pending && pendingAt(m_position + 1));
}

bool PlanEditBar::done(bool ok, const QString &error, const QString &what)
{
    if (!ok)
        Q_EMIT problem(error);
    else
        Q_EMIT changed(what, m_position);
    update();
    return ok;
}

bool PlanEditBar::editParameters(int position)
{
    const store::Step *s = m_campaign ? m_campaign->step(position) : nullptr;
    if (!s || !m_editor)
        return false;
    const auto edited = m_editor(*s, m_campaign->session().templateName);
    if (!edited || *edited == s->parameters)
        return false;
    QString error;
    const bool ok = m_campaign->setParameters(position, *edited, &error);
    return done(ok, error, tr("Step %1's parameters changed: planned %2 now.").arg(position).arg([&] {
                    const store::Step *now = m_campaign->step(position);
                    return now ? units::formatDuration(procedure::plannedSeconds(now->kind, now->parameters)) : QString();
                }()));
}

bool PlanEditBar::addAfter(int position)
{
    if (!m_campaign || !m_picker)
        return false;
    const auto kind = m_picker();
    if (!kind)
        return false;
    QString error;
    const int at = position + 1;
    if (m_campaign->step(position) || position == 0)
        m_position = at;
    return done(m_campaign->addStep(at, *kind, &error), error, tr("Step %1 added: %2.").arg(at).arg(procedure::stepTitle(*kind)));
}

bool PlanEditBar::remove(int position)
{
    const store::Step *s = m_campaign ? m_campaign->step(position) : nullptr;
    if (!s)
        return false;
    const QString title = procedure::stepTitle(s->kind);
    QString error;
    return done(m_campaign->removeStep(position, &error), error, tr("Step %1 (%2) removed.").arg(position).arg(title));
}

bool PlanEditBar::move(int position, int by)
{
    if (!m_campaign)
        return false;
    QString error;
    const bool ok = m_campaign->moveStep(position, position + by, &error);
    if (ok)
        m_position = position + by;
    return done(ok, error, tr("Step %1 is now step %2.").arg(position).arg(position + by));
}

} // namespace imulab::ui
