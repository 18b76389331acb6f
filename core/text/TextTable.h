#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace imulab::text {

/// A column of a text table: numbers, or text (position labels and the like).
struct TextColumn
{
    QString name;                ///< header name, or "1", "2", … without a header
    bool numeric = true;
    std::vector<double> values;  ///< numeric columns
    QStringList text;            ///< text columns
};

/// A table read from a text file: comma, semicolon, tab or whitespace separated, `#` comments,
/// an optional header row (a first row none of whose fields is a number).
struct TextTable
{
    QString path;
    bool hasHeader = false;
    std::vector<TextColumn> columns;
    std::vector<qint64> lineOfRow; ///< 1-based file line of each data row, for messages
    /// Number of fields in the file's rows, including columns not kept.
    int fieldCount = 0;

    [[nodiscard]] std::size_t rowCount() const { return lineOfRow.size(); }
    /// Finds a column by header name (case-insensitive) or, always, by 1-based position
    /// among the file's fields ("3"). Returns the index in `columns`, or -1.
    [[nodiscard]] int find(const QString &nameOrPosition) const;
    /// The first kept column whose name is one of `names` (case-insensitive), or -1.
    [[nodiscard]] int findAny(const QStringList &names) const;
    std::vector<int> filePosition; ///< 1-based field position of each kept column
};

struct TextTableOptions
{
    /// Keep only these columns (names or 1-based positions); empty keeps all. Lets a caller read a
    /// 24-hour 1 kHz file one channel at a time instead of holding every channel at once.
    QStringList keep;
    /// Stop after this many data rows (0 = all): a cheap look at the header and the first values.
    std::size_t maxRows = 0;
};

/// Reads a whole table. On failure returns nullopt and a one-line reason "FILE:LINE: what".
/// Rejected: an unreadable file, no data rows, rows with a different number of fields,
/// NaN or infinite values, an unknown kept column, and a cell that is not a number in a column
/// that holds numbers anywhere, in its first row as in any other ("FILE:LINE: row R, column 'C':
/// 'abc' is not a number"). A number with a decimal comma ("-0,0501") is always that error. A
/// column is text (position labels) only when none of its cells is a number.
std::optional<TextTable> readTextTable(const QString &path, const TextTableOptions &options, QString *error);

} // namespace imulab::text
