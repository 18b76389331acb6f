#pragma once

#include "store/Entities.h"

#include <QJsonObject>
#include <QStringList>

namespace imulab::procedure {

/// What is wrong with a step's parameters (the keys of StepPlan, SI), one sentence each; empty when
/// the step can run with them. A parameter the kind does not have is named, so a typo on the
/// command line (dwel_s) is not stored beside the value it meant to change.
QStringList checkStepParameters(store::StepKind kind, const QJsonObject &parameters);

/// A sweep run's duration: from f1 to f2 (up or down) at `rate` (Hz/s).
double sweepSeconds(double f1Hz, double f2Hz, double rateHzPerS);

} // namespace imulab::procedure
