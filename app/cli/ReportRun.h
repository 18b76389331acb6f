#pragma once

#include "cli/Command.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>
#include <QTextStream>

#include <memory>

namespace imulab::cli {

// `report` draws with Widgets and QCustomPlot, whose libraries take as long to load as a small
// command takes to run. So imulab-cli (ReportLaunch.cpp) hands the command line to imulab-report
// (ReportRun.cpp: the same commands, with the report module); no other command loads them.

/// True in the program that draws reports (imulab-report).
bool reportDrawsHere();
/// The application object: a QApplication on the offscreen platform to draw a report (it is given
/// no arguments: it would take --session for X11 session management), else a core application.
std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv, bool drawing);
/// imulab-cli: replaces this process by imulab-report with `arguments` (the whole command line);
/// returns only on failure, having said why.
int execReport(const QStringList &arguments, QTextStream &err);
/// The command's work, where reports are drawn.
int runReport(const QCommandLineParser &parser, Messages &messages);

} // namespace imulab::cli
