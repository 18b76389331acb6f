#include "cli/StoreCli.h"

#include "platform/OutputFile.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

#include <charconv>
#include <cstdio>

namespace imulab::cli::storecli {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::storecli", s); }

QString csvField(const QJsonValue &v)
{
    QString text;
    if (v.isDouble()) {
        const double d = v.toDouble();
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        text = QString::fromLatin1(buf, static_cast<int>(r.ptr - buf));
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

std::unique_ptr<store::Connection> open(const QCommandLineParser &parser, const QString &command, QTextStream &err,
                                        const store::OpenOptions &options, store::OpenReport *reportOut)
{
    QString error;
    store::OpenReport local;
    store::OpenReport &report = reportOut ? *reportOut : local;
    auto c = store::Connection::open(databasePath(parser), options, &error, &report);
    if (!c)
        err << QStringLiteral("imulab-cli %1: %2").arg(command, error) << '\n';
    else if (report.created && !reportOut) // a caller that asks for the report says it when it is true
        err << tr("imulab-cli %1: created new lab database %2").arg(command, c->path()) << '\n';
    return c;
}

bool writeOutput(const QString &path, const QByteArray &bytes, const QString &command, QTextStream &err)
{
    QString error;
    if (platform::OutputFile::writeAll(path, bytes, &error))
        return true;
    err << QStringLiteral("imulab-cli %1: %2").arg(command, error) << '\n';
    return false;
}

QString format(const QCommandLineParser &parser)
{
    const QString f = parser.value(QStringLiteral("format"));
    if (f != QLatin1String("csv") && f != QLatin1String("json"))
        throw UsageError{tr("--format: '%1' is not csv or json").arg(f)};
    return f;
}

bool printRows(const QString &format, const QStringList &columns, const std::vector<QJsonObject> &rows)
{
    QByteArray out;
    if (format == QLatin1String("json")) {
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
        throw UsageError{tr("--%1: '%2' is not an id (a positive integer)").arg(option, parser.value(option))};
    return id;
}

} // namespace imulab::cli::storecli
