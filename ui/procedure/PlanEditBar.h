#pragma once

#include "procedure/Campaign.h"

#include <QJsonObject>
#include <QWidget>

#include <functional>
#include <optional>

class QPushButton;

namespace imulab::ui {

/// The campaign's plan, changed before its steps start: the selected step's parameters (the step
/// editor), a step added after it, removed, or moved up or down. Only steps that have not started
/// change; what the store refuses goes out through problem(), what it did through changed().
class PlanEditBar : public QWidget
{
    Q_OBJECT
public:
    /// Edits a step's parameters: the new ones, or nullopt when the technician cancels.
    using ParameterEditor = std::function<std::optional<QJsonObject>(const store::Step &, const QString &templateName)>;
    /// Picks the kind of step to add; nullopt when cancelled.
    using KindPicker = std::function<std::optional<store::StepKind>()>;

    explicit PlanEditBar(QWidget *parent = nullptr);
    /// The campaign and the step the buttons act on (nullptr / 0: none), and whether it may change.
    void setTarget(procedure::Campaign *campaign, int position, bool writable);
    void setParameterEditor(ParameterEditor editor) { m_editor = std::move(editor); }
    void setKindPicker(KindPicker picker) { m_picker = std::move(picker); }

    bool editParameters(int position);
    bool addAfter(int position);
    bool remove(int position);
    bool move(int position, int by);

Q_SIGNALS:
    /// The plan changed (`what`, for the status line); `select` is the step to show selected.
    void changed(const QString &what, int select);
    void problem(const QString &message);

private:
    bool done(bool ok, const QString &error, const QString &what);
    void update();

    procedure::Campaign *m_campaign = nullptr;
    int m_position = 0;
    bool m_writable = false;
    ParameterEditor m_editor;
    KindPicker m_picker;
    QPushButton *m_edit, *m_add, *m_remove, *m_up, *m_down;
};

} // namespace imulab::ui
