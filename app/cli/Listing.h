#pragma once

#include "cli/Command.h"
#include "cli/StoreCli.h"
#include "store/Keywords.h"
#include "store/UnitRepository.h"

#include <QJsonObject>
#include <QJsonValue>

#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace imulab::cli {

/// One column of a listing: its name (CSV header, JSON key), what `help` says of it in brackets (a
/// unit, or how it is written; empty: nothing), and its value in a row: a field of the row, or a
/// function of the row (and of the format, for a value that CSV and JSON write differently).
template <typename Item>
struct Column
{
    using Value = std::function<QJsonValue(const Item &, storecli::Format)>;

    Column(QString name, QString note, Value value) : name(std::move(name)), note(std::move(note)), value(std::move(value)) {}
    Column(QString name, QString note, std::function<QJsonValue(const Item &)> value)
        : Column(std::move(name), std::move(note), [value](const Item &i, storecli::Format) { return value(i); })
    {
    }
    /// A field of the row (or of a row it extends); an empty optional is null.
    template <typename Field, typename Class>
    Column(QString name, QString note, Field Class::*field)
        : Column(std::move(name), std::move(note), [field](const Item &i, storecli::Format) { return json(i.*field); })
    {
        static_assert(std::is_base_of_v<Class, Item>);
    }

    QString name;
    QString note;
    Value value;

private:
    template <typename T>
    static QJsonValue json(const T &v)
    {
        if constexpr (std::is_enum_v<T>)
            return store::keyword(v); // a status or kind: its keyword, as the database spells it
        else
            return QJsonValue(v);
    }
    template <typename T>
    static QJsonValue json(const std::optional<T> &v) { return v ? QJsonValue(*v) : QJsonValue(); }
};

/// "Columns: id, rate (Hz), samples." from the names and notes.
QString columnsLine(const std::vector<std::pair<QString, QString>> &namesAndNotes);

/// What a listing is made of: its columns, the help after its "Columns:" line, its filter options,
/// and its rows (checking the filters, then opening the database with storecli::open; throws Failure).
template <typename Item>
struct ListingParts
{
    std::vector<Column<Item>> columns;
    QString notes;
    std::function<void(QCommandLineParser &)> addFilters;
    std::function<std::vector<Item>(const QCommandLineParser &, const Messages &)> list;
};

/// A command that lists rows of the lab database as CSV or JSON: --db, --format and its own filters.
/// The one column list makes both the help's "Columns:" line and every row, so they agree.
template <typename Item>
std::unique_ptr<Command> listing(Command::About about, ListingParts<Item> parts)
{
    auto shared = std::make_shared<const ListingParts<Item>>(std::move(parts));
    auto details = [shared] {
        std::vector<std::pair<QString, QString>> named;
        for (const auto &c : shared->columns)
            named.emplace_back(c.name, c.note);
        return columnsLine(named) + QLatin1Char('\n') + shared->notes;
    };
    auto addOptions = [shared](QCommandLineParser &p) {
        storecli::addDatabaseOption(p);
        storecli::addFormatOption(p);
        shared->addFilters(p);
    };
    auto run = [shared](const QCommandLineParser &p, Messages &messages) {
        const storecli::Format format = storecli::format(p);
        QStringList names;
        for (const auto &c : shared->columns)
            names << c.name;
        std::vector<QJsonObject> rows;
        for (const auto &item : shared->list(p, messages)) {
            QJsonObject row;
            for (const auto &c : shared->columns)
                row.insert(c.name, c.value(item, format));
            rows.push_back(row);
        }
        storecli::printRows(format, names, rows);
        return int(Ok);
    };
    return std::make_unique<Command>(std::move(about), Command::Parts{details, addOptions, run});
}

/// A row of a listing with the serial of its unit (sessions and recordings name their unit).
template <typename Row>
struct OfUnit : Row
{
    QString unit;
};

/// The unit that --unit SERIAL names (none without --unit); throws Failure when the lab has no such unit.
std::optional<qint64> unitOption(const QCommandLineParser &p, const store::UnitRepository &units);

/// The rows `Repository::list` gives for `filter` narrowed by --unit SERIAL, each with its unit's
/// serial (sessions, recordings); throws Failure.
template <typename Repository, typename Filter>
auto listOfUnits(const QCommandLineParser &p, const Messages &messages, Filter filter)
{
    const auto c = storecli::open(p, messages);
    const store::UnitRepository units(c->db(), store::defaultActor());
    filter.unitId = unitOption(p, units);
    QString error;
    auto rows = Repository(c->db(), store::defaultActor()).list(filter, &error);
    if (!error.isEmpty())
        throw Failure{error};
    std::vector<OfUnit<typename decltype(rows)::value_type>> out;
    for (auto &r : rows) {
        const auto u = units.byId(r.unitId);
        out.push_back({std::move(r), u ? u->serial : QString()});
    }
    return out;
}

} // namespace imulab::cli
