#pragma once

#include "cli/Command.h"
#include "store/Database.h"

#include <QJsonObject>
#include <QStringList>

#include <memory>
#include <vector>

namespace imulab::cli {

/// What the store's commands share: the --db option (default: the GUI's lab database), opening it
/// with one-line errors, and listings as CSV or JSON.
namespace storecli {

/// The listings' two output formats (--format csv|json).
enum class Format { Csv, Json };

void addDatabaseOption(QCommandLineParser &parser);
void addFormatOption(QCommandLineParser &parser);
/// The --db path (or the default); from here on no output of this process may be written onto it.
QString databasePath(const QCommandLineParser &parser);
/// An existing lab database: listings, exports and analyses never create one.
store::OpenOptions existingDatabase();
/// Opens the database; throws Failure with the reason. Only commands that record or import pass
/// options with `create`; a new file is announced here, or, when the caller takes the `report`, by
/// the caller once it is sure to keep it.
std::unique_ptr<store::Connection> open(const QCommandLineParser &parser, const Messages &messages,
                                        const store::OpenOptions &options = existingDatabase(),
                                        store::OpenReport *report = nullptr);
/// Writes `bytes` to the -o target (`-` or none: standard output) with platform::OutputFile's
/// guarantees; throws Failure with the reason.
void writeOutput(const QString &path, const QByteArray &bytes);
/// --format; anything but csv or json is a usage Failure.
Format format(const QCommandLineParser &parser);
/// Writes rows with `columns` (in that order) to stdout: RFC 4180 CSV with a header, or a JSON array.
/// False when standard output cannot take it (a full disk, a closed pipe); main() then says so.
bool printRows(Format format, const QStringList &columns, const std::vector<QJsonObject> &rows);
qint64 idOption(const QCommandLineParser &parser, const QString &option);

} // namespace storecli

} // namespace imulab::cli
