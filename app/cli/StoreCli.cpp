#include "cli/StoreCli.h"

#include "cli/Options.h"
#include "platform/OutputFile.h"
#include "text/Numbers.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

namespace imulab::cli::storecli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::storecli", s); }

QString csvField(const QJsonValue &v)
{
    QString text;
    if (v.isDouble()) {
        text = text::shortest(v.toDouble());
    } else if (v.isBool()) {
        text = v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    } else if (!v.isNull() && !v.isUndefined()) {
        text = v.toString();
    }
    if (text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) || text.contains(QLatin1Char('\n')) ||
        text.contains(QLatin1Char('\r'))) {
        text.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        text = QLatin1Char('"') + text + QLatin1Char('"');
    }
    return text;
}

} // namespace

void addDatabaseOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("db"), tr("Lab database (default: the app's, %1).").arg(store::defaultDatabasePath()),
                      tr("FILE")});
}

void addFormatOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("format"), tr("Output format: csv (default) or json."), tr("FORMAT"), QStringLiteral("csv")});
}

QString databasePath(const QCommandLineParser &parser)
{
    const QString path = parser.isSet(QStringLiteral("db")) ? parser.value(QStringLiteral("db")) : store::defaultDatabasePath();
    // Protected for the whole run: an analysis closes the database before it writes its -o file.
    platform::OutputFile::protect(path);
    return path;
}

store::OpenOptions existingDatabase()
{
    store::OpenOptions o;
    o.create = false;
    return o;
}

std::unique_ptr<store::Connection> open(const QCommandLineParser &parser, const Messages &messages,
                                        const store::OpenOptions &options, store::OpenReport *reportOut)
{
    QString error;
    store::OpenReport local;
    store::OpenReport &report = reportOut ? *reportOut : local;
    auto c = store::Connection::open(databasePath(parser), options, &error, &report);
    if (!c)
        throw Failure{error};
    if (report.created && !reportOut) // a caller that asks for the report says it when it is true
        messages.say(tr("created new lab database %1").arg(c->path()));
    return c;
}

void writeOutput(const QString &path, const QByteArray &bytes)
{
    if (QString error; !platform::OutputFile::writeAll(path, bytes, &error))
        throw Failure{error};
}

Format format(const QCommandLineParser &parser)
{
    const QString f = choiceOption(parser, QStringLiteral("format"), {QStringLiteral("csv"), QStringLiteral("json")});
    return f == QLatin1String("json") ? Format::Json : Format::Csv;
}

bool printRows(Format format, const QStringList &columns, const std::vector<QJsonObject> &rows)
{
    QByteArray out;
    if (format == Format::Json) {
        QJsonArray array;
        for (const auto &r : rows)
            array.append(r);
        out = QJsonDocument(array).toJson(QJsonDocument::Indented);
    } else {
        QStringList lines{columns.join(QLatin1Char(','))};
        for (const auto &r : rows) {
            QStringList fields;
            for (const auto &c : columns)
                fields << csvField(r.value(c));
            lines << fields.join(QLatin1Char(','));
        }
        out = (lines.join(QStringLiteral("\r\n")) + QStringLiteral("\r\n")).toUtf8();
    }
    QString error; // main() reports a failed standard output
    return platform::OutputFile::writeAll(QString(), out, &error);
}

qint64 idOption(const QCommandLineParser &parser, const QString &option)
{
    bool ok = false;
    const qint64 id = parser.value(option).toLongLong(&ok);
    if (!ok || id <= 0)
        throw Failure::usage(tr("--%1: '%2' is not an id (a positive integer)").arg(option, parser.value(option)));
    return id;
}

} // namespace imulab::cli::storecli
