#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <memory>
#include <vector>

namespace imulab::cli {

/// Exit codes of imulab-cli: 0 success, 1 the work failed (I/O, data), 2 the command line was wrong.
enum ExitCode { Ok = 0, Failed = 1, Usage = 2 };

/// Why a command stopped. Thrown; main() prints "imulab-cli COMMAND: message" and exits with `code`.
struct Failure
{
    QString message;
    int code = Failed;

    /// The command line was wrong (exit 2).
    static Failure usage(const QString &message) { return {message, Usage}; }
};

/// Standard error as a command speaks on it: every line "imulab-cli COMMAND: text".
class Messages
{
public:
    Messages(QTextStream &err, const QString &speaker) : m_err(err), m_speaker(speaker) {}
    void say(const QString &text) const;
    /// From here on the lines name this instead of the command ("db check").
    void speakAs(const QString &speaker) { m_speaker = speaker; }
    /// For lines of the command's own shape (progress).
    [[nodiscard]] QTextStream &stream() const { return m_err; }

private:
    QTextStream &m_err;
    QString m_speaker;
};

/// A positional argument: its name and line in `help` (no line: the synopsis and details describe
/// it), the message when it is missing (none: it may be left out), and an option that takes its
/// place (`--recording` for an INPUT file).
struct Positional
{
    QString name;
    QString help = {};
    QString missing = {};
    QString option = {};
};

/// One `imulab-cli <command>`: a declaration, not a subclass. Its options are declared on a
/// QCommandLineParser and its positional arguments here, so parsing, `help <command>` and the
/// errors for a bad option or a stray argument come from one description.
class Command
{
public:
    /// What the overview and `help <command>` say, and the positional arguments.
    struct About
    {
        QString name;
        QString summary;  ///< one line, for `help`
        QString synopsis; ///< arguments after the command name
        std::vector<Positional> positionals = {};
    };
    /// What the command does.
    struct Parts
    {
        std::function<QString()> details; ///< paragraphs after the option list
        std::function<void(QCommandLineParser &)> addOptions;
        /// Runs with parsed options and checked positional arguments; throws Failure.
        std::function<int(const QCommandLineParser &, Messages &)> run;
        /// Rewrites arguments QCommandLineParser cannot express (an option with an optional value).
        std::function<QStringList(const QStringList &)> normalizeArguments = {};
    };

    Command(About about, Parts parts) : m_about(std::move(about)), m_parts(std::move(parts)) {}

    [[nodiscard]] const QString &name() const { return m_about.name; }
    [[nodiscard]] const QString &summary() const { return m_about.summary; }
    /// `help <command>` text: synopsis, options, positional arguments, details.
    [[nodiscard]] QString helpText() const;
    /// Parses `args` (after the command name), checks the positional arguments and runs; throws Failure.
    int execute(const QStringList &args, Messages &messages) const;

private:
    void declare(QCommandLineParser &parser) const;
    void checkPositionals(const QCommandLineParser &parser) const;

    About m_about;
    Parts m_parts;
};

/// Every command, in the order the overview lists them.
std::vector<std::unique_ptr<Command>> allCommands();

} // namespace imulab::cli
