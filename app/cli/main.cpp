// imulab-cli: the batch face of IMU Reliability Lab. Machine-readable output on stdout,
// messages on stderr, a one-line reason and a non-zero exit on bad input.
#include "cli/Command.h"
#include "cli/ReportRun.h"

#include "imulab/version.h"
#include "platform/OutputFile.h"

#include <QCoreApplication>

#include <cstring>
#include <memory>

#include <cerrno>
#include <cstdio>

using namespace imulab::cli;

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab-cli", s); }

void printOverview(QTextStream &out, const std::vector<std::unique_ptr<Command>> &commands)
{
    out << tr("usage: imulab-cli <command> [options]") << "\n\n"
        << tr("IMU Reliability Lab %1, batch analyses for the MEMS IMU reliability procedure.")
               .arg(QLatin1String(imulab::kVersion))
        << "\n\n"
        << tr("Commands:") << '\n';
    for (const auto &c : commands)
        out << "  " << c->name().leftJustified(12) << c->summary() << '\n';
    out << "  " << QStringLiteral("help").leftJustified(12) << tr("List the commands, or document one: help <command>")
        << "\n\n"
        << tr("Exit status: 0 success, 1 the work failed, 2 wrong command line.") << '\n';
}

const Command *find(const std::vector<std::unique_ptr<Command>> &commands, const QString &name)
{
    for (const auto &c : commands)
        if (c->name() == name)
            return c.get();
    return nullptr;
}

/// Standard output took everything (a full disk or a closed pipe fails the command, exit 1).
int checkedStandardOutput(int status, QTextStream &err)
{
    errno = 0;
    if ((std::fflush(stdout) != 0 || std::ferror(stdout)) && status == Ok) { // a failed command has said why
        // A failed flush empties the buffer: the reason is the one the first failure gave.
        const int saved = imulab::platform::OutputFile::standardOutputError();
        const int e = errno ? errno : saved ? saved : EIO;
        err << tr("imulab-cli: cannot write to standard output: %1").arg(imulab::platform::systemError(e)) << '\n';
        return Failed;
    }
    return status;
}

int run(QCoreApplication &app, const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace

int main(int argc, char **argv)
{
    // `report` draws plots with QCustomPlot, a widget: imulab-cli hands it to imulab-report, which
    // draws on a QApplication on the offscreen platform (ReportRun.h); every other command stays a
    // plain core application. The command line is read here, before any application object takes
    // what it knows of it (a QApplication would take --session).
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    const bool report = argc > 1 && std::strcmp(argv[1], "report") == 0;
    const bool drawing = report && reportDrawsHere();
    const std::unique_ptr<QCoreApplication> application = makeApplication(argc, argv, drawing);
    QCoreApplication &app = *application;
    if (report && !drawing) { // imulab-cli: imulab-report draws it (ReportRun.h)
        QTextStream err(stderr);
        return execReport(arguments, err);
    }
    imulab::platform::OutputFile::installSignalHandlers();
    // Help and version text is gathered and written once, so a write error has its reason.
    QString text;
    QTextStream out(&text), err(stderr);
    const int status = run(app, arguments, out, err);
    out.flush();
    if (QString error; !text.isEmpty() && status == Ok && !imulab::platform::OutputFile::writeAll(QString(), text.toUtf8(), &error)) {
        err << QStringLiteral("imulab-cli: %1").arg(error) << '\n';
        return Failed;
    }
    return checkedStandardOutput(status, err);
}

namespace {

int run(QCoreApplication &app, const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    app.setOrganizationName(QStringLiteral("imulab"));
    app.setApplicationName(QStringLiteral("imulab-cli"));
    app.setApplicationVersion(QLatin1String(imulab::kVersion));

    const auto commands = allCommands();
    QStringList args = arguments.mid(1);

    if (args.isEmpty()) {
        printOverview(err, commands);
        return Usage;
    }
    const QString name = args.takeFirst();
    if (name == QLatin1String("help") || name == QLatin1String("--help") || name == QLatin1String("-h")) {
        if (args.isEmpty()) {
            printOverview(out, commands);
            return Ok;
        }
        if (const Command *c = find(commands, args.first())) {
            out << c->helpText();
            return Ok;
        }
        err << tr("imulab-cli: no such command '%1'; 'imulab-cli help' lists them").arg(args.first()) << '\n';
        return Usage;
    }
    if (name == QLatin1String("--version")) {
        out << "imulab-cli " << imulab::kVersion << '\n';
        return Ok;
    }
    const Command *command = find(commands, name);
    if (!command) {
        err << tr("imulab-cli: unknown command '%1'; 'imulab-cli help' lists them").arg(name) << '\n';
        return Usage;
    }
    Messages messages(err, name);
    try {
        return command->execute(args, messages);
    } catch (const Failure &f) {
        messages.say(f.message);
        return f.code;
    }
}

} // namespace
