#include "lab/DisplayNames.h"

#include <QCoreApplication>

namespace imulab::ui {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::ui::DisplayNames", s); }
} // namespace

QString stepKindName(const QString &kind)
{
    const bool after = kind.endsWith(QLatin1String("_after"));
    const QString base = after ? kind.chopped(6) : kind;
    QString name;
    if (base == QLatin1String("six_position"))
        name = tr("Six-position test");
    else if (base == QLatin1String("static_allan"))
        name = tr("Static recording (Allan)");
    else if (base == QLatin1String("signal_tests"))
        name = tr("Signal tests");
    else if (base == QLatin1String("vibration"))
        name = tr("Vibration");
    else if (base == QLatin1String("comparison"))
        name = tr("Before/after comparison");
    else
        return kind;
    return after ? tr("%1, after vibration").arg(name) : name;
}

QString statusName(const QString &status)
{
    if (status == QLatin1String("pending"))
        return tr("pending");
    if (status == QLatin1String("running"))
        return tr("running");
    if (status == QLatin1String("done"))
        return tr("done");
    if (status == QLatin1String("failed"))
        return tr("failed");
    if (status == QLatin1String("skipped"))
        return tr("skipped");
    if (status == QLatin1String("aborted"))
        return tr("aborted");
    if (status == QLatin1String("recording"))
        return tr("recording");
    if (status == QLatin1String("complete"))
        return tr("complete");
    if (status == QLatin1String("interrupted"))
        return tr("interrupted");
    return status;
}

} // namespace imulab::ui
