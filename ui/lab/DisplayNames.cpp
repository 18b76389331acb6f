#include "lab/DisplayNames.h"

#include <QCoreApplication>

namespace imulab::ui {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::ui::DisplayNames", s); }
} // namespace

QString stepKindName(store::StepKind kind)
{
    using K = store::StepKind;
    switch (kind) {
    case K::SixPosition: return tr("Six-position test");
    case K::StaticAllan: return tr("Static recording (Allan)");
    case K::SignalTests: return tr("Signal tests");
    case K::Vibration: return tr("Vibration");
    case K::SixPositionAfter: return tr("%1, after vibration").arg(tr("Six-position test"));
    case K::StaticAllanAfter: return tr("%1, after vibration").arg(tr("Static recording (Allan)"));
    case K::SignalTestsAfter: return tr("%1, after vibration").arg(tr("Signal tests"));
    case K::Comparison: return tr("Before/after comparison");
    }
    return {};
}

QString statusName(store::SessionStatus status)
{
    using S = store::SessionStatus;
    switch (status) {
    case S::Planned: return tr("planned");
    case S::Running: return tr("running");
    case S::Complete: return tr("complete");
    case S::Aborted: return tr("aborted");
    }
    return {};
}

QString statusName(store::StepStatus status)
{
    using S = store::StepStatus;
    switch (status) {
    case S::Pending: return tr("pending");
    case S::Running: return tr("running");
    case S::Done: return tr("done");
    case S::Failed: return tr("failed");
    case S::Skipped: return tr("skipped");
    }
    return {};
}

QString statusName(store::RecordingStatus status)
{
    using S = store::RecordingStatus;
    switch (status) {
    case S::Recording: return tr("recording");
    case S::Complete: return tr("complete");
    case S::Interrupted: return tr("interrupted");
    }
    return {};
}

} // namespace imulab::ui
