// `report` as imulab-cli runs it: handed on to imulab-report, next to this program in a build tree
// or in ../libexec/imulab when installed.
#include "cli/ReportRun.h"

#include "platform/OutputFile.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <cerrno>
#include <unistd.h>
#include <vector>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::ReportCommand", s); }
} // namespace

bool reportDrawsHere() { return false; }

std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv, bool) { return std::make_unique<QCoreApplication>(argc, argv); }

int execReport(const QStringList &arguments, QTextStream &err)
{
    const QString dir = QCoreApplication::applicationDirPath();
    const QStringList places{dir + QStringLiteral("/imulab-report"), dir + QStringLiteral("/../libexec/imulab/imulab-report")};
    for (const QString &place : places) {
        if (!QFileInfo(place).isExecutable())
            continue;
        std::vector<QByteArray> args{QFile::encodeName(place)};
        for (qsizetype i = 1; i < arguments.size(); ++i)
            args.push_back(arguments[i].toLocal8Bit());
        std::vector<char *> argv;
        for (auto &a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        err.flush();
        ::execv(argv[0], argv.data());
        err << tr("imulab-cli report: cannot run %1: %2").arg(place, platform::systemError(errno)) << '\n';
        return Failed;
    }
    err << tr("imulab-cli report: imulab-report, which draws the reports, is not installed (looked for %1)")
               .arg(places.join(QStringLiteral(", ")))
        << '\n';
    return Failed;
}

int runReport(const QCommandLineParser &, Messages &messages)
{
    messages.say(tr("reports are drawn by imulab-report"));
    return Failed;
}

} // namespace imulab::cli
