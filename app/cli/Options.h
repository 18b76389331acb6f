#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>

namespace imulab::cli {

// Option values the commands share; a wrong one is a usage Failure naming the option.

/// A number in [lo, hi].
double numberOption(const QCommandLineParser &p, const QString &option, double lo, double hi);
/// A duration such as 90s, 20min or 12h, in seconds.
double durationOption(const QCommandLineParser &p, const QString &option);
/// One of `choices`: "--format: 'xml' is not csv or json".
QString choiceOption(const QCommandLineParser &p, const QString &option, const QStringList &choices);
/// -o FILE, --output FILE: where the command writes instead of standard output.
QCommandLineOption outputOption();

} // namespace imulab::cli
