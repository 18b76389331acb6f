#include "text/TextTable.h"

#include <QCoreApplication>
#include <QFile>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

namespace imulab::text {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::text::TextTable", s); }

struct Field
{
    const char *begin;
    const char *end;
};

/// Splits one line. The delimiter is chosen once per file from the first row: semicolon, then
/// comma, then tab, else runs of whitespace.
void split(const char *b, const char *e, char delimiter, std::vector<Field> &out)
{
    out.clear();
    auto trim = [](const char *&fb, const char *&fe) {
        while (fb < fe && (*fb == ' ' || *fb == '\t' || *fb == '"'))
            ++fb;
        while (fe > fb && (fe[-1] == ' ' || fe[-1] == '\t' || fe[-1] == '"'))
            --fe;
    };
    if (delimiter == ' ') {
        const char *p = b;
        while (p < e) {
            while (p < e && (*p == ' ' || *p == '\t'))
                ++p;
            if (p >= e)
                break;
            const char *s = p;
            while (p < e && *p != ' ' && *p != '\t')
                ++p;
            out.push_back({s, p});
        }
        return;
    }
    const char *s = b;
    for (const char *p = b;; ++p) {
        if (p == e || *p == delimiter) {
            const char *fb = s, *fe = p;
            trim(fb, fe);
            out.push_back({fb, fe});
            if (p == e)
                break;
            s = p + 1;
        }
    }
}

enum class Parse { Number, NotNumber, NotFinite };

Parse parseNumber(const Field &f, double &value)
{
    const char *b = f.begin;
    if (b < f.end && *b == '+')
        ++b; // from_chars does not take a leading '+'
    const auto r = std::from_chars(b, f.end, value);
    if (r.ec == std::errc::result_out_of_range)
        return Parse::NotFinite;
    if (r.ec != std::errc() || r.ptr != f.end || b == f.end)
        return Parse::NotNumber;
    return std::isfinite(value) ? Parse::Number : Parse::NotFinite;
}

/// "-0,0501": a number written with a decimal comma, which the C locale does not read.
bool isDecimalCommaNumber(const Field &f)
{
    const char *comma = static_cast<const char *>(std::memchr(f.begin, ',', static_cast<std::size_t>(f.end - f.begin)));
    if (!comma || std::memchr(comma + 1, ',', static_cast<std::size_t>(f.end - comma - 1)))
        return false;
    std::string dotted(f.begin, f.end);
    dotted[static_cast<std::size_t>(comma - f.begin)] = '.';
    double v = 0;
    return parseNumber(Field{dotted.data(), dotted.data() + dotted.size()}, v) == Parse::Number;
}

QString fieldText(const Field &f) { return QString::fromUtf8(f.begin, static_cast<int>(f.end - f.begin)); }

/// The one message for a cell that should be a number, wherever it sits: its row, column and text.
QString notANumber(std::size_t row, const QString &column, const Field &cell)
{
    if (isDecimalCommaNumber(cell)) {
        QString dotted = fieldText(cell);
        dotted.replace(QLatin1Char(','), QLatin1Char('.'));
        return tr("row %1, column '%2': '%3' is not a number: the decimal separator is a point ('%4')")
            .arg(row).arg(column, fieldText(cell), dotted);
    }
    return tr("row %1, column '%2': '%3' is not a number").arg(row).arg(column, fieldText(cell));
}

char chooseDelimiter(const char *b, const char *e)
{
    if (e <= b)
        return ' ';
    // A semicolon before a comma: where both appear, the comma is a decimal comma ("0,5;-0,0501").
    for (char d : {';', ',', '\t'})
        if (std::memchr(b, d, static_cast<std::size_t>(e - b)))
            return d;
    return ' ';
}

} // namespace

int TextTable::find(const QString &nameOrPosition) const
{
    bool isNumber = false;
    const int position = nameOrPosition.toInt(&isNumber);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (isNumber ? filePosition[i] == position
                     : columns[i].name.compare(nameOrPosition, Qt::CaseInsensitive) == 0)
            return static_cast<int>(i);
    }
    return -1;
}

int TextTable::findAny(const QStringList &names) const
{
    for (const auto &n : names)
        for (std::size_t i = 0; i < columns.size(); ++i)
            if (columns[i].name.compare(n, Qt::CaseInsensitive) == 0)
                return static_cast<int>(i);
    return -1;
}

std::optional<TextTable> readTextTable(const QString &path, const TextTableOptions &options, QString *error)
{
    auto fail = [&](qint64 line, const QString &what) -> std::optional<TextTable> {
        if (error)
            *error = line > 0 ? QStringLiteral("%1:%2: %3").arg(path).arg(line).arg(what)
                              : QStringLiteral("%1: %2").arg(path, what);
        return std::nullopt;
    };

    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(0, file.errorString());
    const qint64 size = file.size();
    // Map the file when possible; a pipe or special file is read whole instead.
    const uchar *mapped = size > 0 ? file.map(0, size) : nullptr;
    QByteArray contents;
    if (!mapped) {
        contents = file.readAll();
        if (file.error() != QFileDevice::NoError)
            return fail(0, file.errorString());
    }
    const char *data = mapped ? reinterpret_cast<const char *>(mapped) : contents.constData();
    const char *end = data + (mapped ? size : contents.size());

    TextTable table;
    table.path = path;
    std::vector<Field> fields;
    std::vector<int> keepAt; // file field index → column index, or −1
    char delimiter = 0;
    qint64 line = 0;
    bool layoutKnown = false;

    for (const char *p = data; p < end;) {
        const char *nl = static_cast<const char *>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
        const char *le = nl ? nl : end;
        const char *ls = p;
        p = nl ? nl + 1 : end;
        ++line;
        if (le > ls && le[-1] == '\r')
            --le;
        const std::size_t length = le > ls ? static_cast<std::size_t>(le - ls) : 0;
        const char *hash = length ? static_cast<const char *>(std::memchr(ls, '#', length)) : nullptr;
        if (hash)
            le = hash;
        const char *q = ls;
        while (q < le && (*q == ' ' || *q == '\t'))
            ++q;
        if (q == le)
            continue; // blank or comment-only

        if (!delimiter)
            delimiter = chooseDelimiter(ls, le);
        split(ls, le, delimiter, fields);

        if (!layoutKnown) {
            layoutKnown = true;
            table.fieldCount = static_cast<int>(fields.size());
            double v;
            bool anyNumber = false;
            for (const auto &f : fields)
                anyNumber = anyNumber || parseNumber(f, v) != Parse::NotNumber || isDecimalCommaNumber(f);
            table.hasHeader = !anyNumber;
            QStringList names;
            for (std::size_t i = 0; i < fields.size(); ++i)
                names << (table.hasHeader ? QString::fromUtf8(fields[i].begin, static_cast<int>(fields[i].end - fields[i].begin))
                                          : QString::number(i + 1));
            keepAt.assign(fields.size(), -1);
            auto keepColumn = [&](int i) {
                if (keepAt[i] >= 0)
                    return;
                keepAt[i] = static_cast<int>(table.columns.size());
                table.columns.push_back(TextColumn{names[i], true, {}, {}});
                table.filePosition.push_back(i + 1);
            };
            if (options.keep.isEmpty()) {
                for (int i = 0; i < names.size(); ++i)
                    keepColumn(i);
            } else {
                for (const auto &k : options.keep) {
                    bool isNumber = false;
                    const int pos = k.toInt(&isNumber);
                    int found = -1;
                    for (int i = 0; i < names.size() && found < 0; ++i)
                        if (isNumber ? pos == i + 1 : names[i].compare(k, Qt::CaseInsensitive) == 0)
                            found = i;
                    if (found < 0)
                        return fail(line, tr("no column '%1' (columns: %2)").arg(k, names.join(QStringLiteral(", "))));
                    keepColumn(found);
                }
            }
            if (table.hasHeader)
                continue;
        }

        if (static_cast<int>(fields.size()) != table.fieldCount)
            return fail(line, tr("%1 fields, expected %2").arg(fields.size()).arg(table.fieldCount));
        const bool firstRow = table.lineOfRow.empty();
        const std::size_t row = table.lineOfRow.size() + 1; // 1-based data row, for messages
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const int c = keepAt[i];
            if (c < 0)
                continue;
            TextColumn &col = table.columns[c];
            double v = 0;
            const Parse r = parseNumber(fields[i], v);
            if (r == Parse::NotFinite)
                return fail(line, tr("row %1, column '%2': '%3' is not a finite number").arg(row).arg(col.name, fieldText(fields[i])));
            // One rule wherever the cell sits: a column is text only when none of its cells is a
            // number (position labels); a decimal comma is never taken for text.
            if (r == Parse::NotNumber && isDecimalCommaNumber(fields[i]))
                return fail(line, notANumber(row, col.name, fields[i]));
            if (firstRow)
                col.numeric = r == Parse::Number;
            if (col.numeric) {
                if (r != Parse::Number)
                    return fail(line, notANumber(row, col.name, fields[i]));
                col.values.push_back(v);
            } else if (r == Parse::Number) {
                // Text above numbers: the first cell was the odd one out.
                return fail(table.lineOfRow.front(), tr("row 1, column '%1': '%2' is not a number (the column holds numbers from row %3)")
                                                         .arg(col.name, col.text.front()).arg(row));
            } else {
                col.text << fieldText(fields[i]);
            }
        }
        table.lineOfRow.push_back(line);
        if (options.maxRows && table.lineOfRow.size() >= options.maxRows)
            break;
    }
    if (table.lineOfRow.empty())
        return fail(0, layoutKnown ? tr("no data rows") : tr("no data (empty file or only comments)"));
    return table;
}

} // namespace imulab::text
