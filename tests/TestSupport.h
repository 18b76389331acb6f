#pragma once
// Small helpers shared by the test executables.

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

namespace imulab::test {

/// What a run of the real imulab-cli binary printed and returned.
struct CliRun
{
    int code = -1; ///< exit code; -1 timed out, -2 crashed
    QString out, err;
    [[nodiscard]] int errLines() const { return int(err.count(QLatin1Char('\n'))); }
    /// The last line on stdout (commands that create a recording print its id there).
    [[nodiscard]] QString lastLine() const { return out.trimmed().split(QLatin1Char('\n')).last().trimmed(); }
};

#ifdef IMULAB_CLI_PATH
/// Runs imulab-cli with `args`; `environment` entries are added to (or override) the test's own.
inline CliRun runCli(const QStringList &args, const QProcessEnvironment &environment = {}, int timeoutMs = 300000)
{
    QProcess p;
    if (!environment.isEmpty()) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(environment);
        p.setProcessEnvironment(env);
    }
    p.start(QStringLiteral(IMULAB_CLI_PATH), args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, QStringLiteral("timed out")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}
#endif

/// A tool of the machine (poppler's pdftotext, pdfinfo, pdfimages) run to its end; a tool that is
/// missing comes back as code -1 with a reason naming the package the deps script installs.
inline CliRun runTool(const QString &name, const QStringList &args)
{
    QProcess p;
    p.start(name, args);
    if (!p.waitForFinished(60000))
        return {-1, {}, QStringLiteral("%1 did not start or finish (poppler-utils: packaging/install-deps.sh)").arg(name)};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

/// The text of a PDF (pdftotext) with every run of white space made one space, for contains();
/// empty with a warning when it cannot be read.
inline QString pdfText(const QString &pdf)
{
    const CliRun r = runTool(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    if (r.code != 0)
        qWarning("pdftotext %s: %s", qPrintable(pdf), qPrintable(r.err));
    return r.code == 0 ? r.out.simplified() : QString();
}

/// Writes `contents` to `name` inside `dir` and returns the path.
inline QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &contents)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(contents);
    return path;
}

} // namespace imulab::test
