#include "cli/Options.h"

#include "cli/Command.h"
#include "units/Duration.h"

#include <QCoreApplication>

#include <cmath>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::Options", s); }
} // namespace

double numberOption(const QCommandLineParser &p, const QString &option, double lo, double hi)
{
    bool ok = false;
    const double v = p.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < lo || v > hi)
        throw Failure::usage(tr("--%1: '%2' is not a number in [%3, %4]").arg(option, p.value(option)).arg(lo).arg(hi));
    return v;
}

double durationOption(const QCommandLineParser &p, const QString &option)
{
    const auto d = units::parseDuration(p.value(option));
    if (!d)
        throw Failure::usage(tr("--%1: '%2' is not a duration such as 90s, 20min or 12h").arg(option, p.value(option)));
    return *d;
}

QString choiceOption(const QCommandLineParser &p, const QString &option, const QStringList &choices)
{
    const QString v = p.value(option);
    if (choices.contains(v))
        return v;
    const QString list = choices.size() < 2 ? choices.join(QString())
                                            : tr("%1 or %2").arg(choices.mid(0, choices.size() - 1).join(QStringLiteral(", ")),
                                                                 choices.last());
    throw Failure::usage(tr("--%1: '%2' is not %3").arg(option, v, list));
}

QCommandLineOption outputOption()
{
    return {{QStringLiteral("o"), QStringLiteral("output")}, tr("Write to FILE instead of standard output."), tr("FILE")};
}

} // namespace imulab::cli
