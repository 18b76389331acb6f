#pragma once

#include "procedure/vibration/Schedule.h"

#include <QString>

#include <optional>

class QWidget;

/// The two questions the tracker page asks the operator at the shaker, one modal dialog each.
namespace imulab::ui {

struct AbortDetails
{
    procedure::vibration::Reason reason = procedure::vibration::Reason::Other;
    std::optional<double> levelDb; ///< the excess at a limit abort, when given
    QString text;
};

/// Why the run stopped: the reason, the level at the abort and what happened; nullopt when cancelled.
std::optional<AbortDetails> askAbortDetails(QWidget *parent);
/// The engineering decision after an overtest, "continue|repeat|new-unit: why" (the why required);
/// nullopt when cancelled.
std::optional<QString> askDecisionText(QWidget *parent);

} // namespace imulab::ui
