#include "cli/Command.h"

#include "cli/Commands.h"

#include <QCoreApplication>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::Command", s); }
} // namespace

void Messages::say(const QString &text) const
{
    // Said when it happens: record and emulate run for hours.
    m_err << QStringLiteral("imulab-cli %1: %2").arg(m_speaker, text) << '\n' << Qt::flush;
}

void Command::declare(QCommandLineParser &parser) const
{
    m_parts.addOptions(parser);
    for (const auto &p : m_about.positionals)
        if (!p.help.isEmpty())
            parser.addPositionalArgument(p.name, p.help);
}

QString Command::helpText() const
{
    QCommandLineParser parser;
    declare(parser);
    QString text = QStringLiteral("usage: imulab-cli %1 %2\n\n%3\n\n").arg(name(), m_about.synopsis, summary());
    // QCommandLineParser::helpText() starts with its own "Usage:" line; keep only the options part.
    const QString generated = parser.helpText();
    const auto optionsAt = generated.indexOf(QLatin1String("Options:"));
    if (optionsAt >= 0)
        text += generated.mid(optionsAt).trimmed() + QStringLiteral("\n\n");
    return text + m_parts.details().trimmed() + QLatin1Char('\n');
}

void Command::checkPositionals(const QCommandLineParser &parser) const
{
    const QStringList given = parser.positionalArguments();
    const auto &declared = m_about.positionals;
    for (qsizetype i = 0; i < qsizetype(declared.size()); ++i) {
        const Positional &p = declared[std::size_t(i)];
        const bool replaced = !p.option.isEmpty() && parser.isSet(p.option);
        if (replaced && i < given.size())
            throw Failure::usage(tr("give an %1 file or --%2, not both").arg(p.name, p.option));
        if (!replaced && i >= given.size() && !p.missing.isEmpty())
            throw Failure::usage(p.missing);
    }
    if (given.size() > qsizetype(declared.size()))
        throw Failure::usage(tr("unexpected argument '%1'").arg(given[qsizetype(declared.size())]));
}

int Command::execute(const QStringList &args, Messages &messages) const
{
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    declare(parser);
    const QStringList normal = m_parts.normalizeArguments ? m_parts.normalizeArguments(args) : args;
    if (!parser.parse(QStringList{QStringLiteral("imulab-cli")} + normal))
        throw Failure::usage(parser.errorText());
    checkPositionals(parser);
    return m_parts.run(parser, messages);
}

std::vector<std::unique_ptr<Command>> allCommands()
{
    std::vector<std::unique_ptr<Command>> list;
    for (auto make : {simulateCommand, allanCommand, calibrateCommand, dbCommand, unitsCommand, sessionsCommand,
                      recordingsCommand, exportCommand, importCommand, convertCommand, emulateCommand, recordCommand,
                      campaignCommand, vibrationCommand, sinefitCommand, compareCommand, reportCommand})
        list.push_back(make());
    return list;
}

} // namespace imulab::cli
