#pragma once

#include "store/Entities.h"

#include <QString>
#include <QStringList>
#include <QStringView>

#include <optional>

// The one spelling of each status and kind: how the database stores it (the schema's CHECK lists) and
// how imulab-cli prints it. Repositories convert at the store's edge, both ways; everyone else holds
// the enums. A spelling that is none of these is refused, never read as a default.
namespace imulab::store {

QString keyword(SessionStatus v);
QString keyword(StepKind v);
QString keyword(StepStatus v);
QString keyword(SourceKind v);
QString keyword(RecordingStatus v);
QString keyword(SegmentKind v);
QString keyword(ResultKind v);

/// The value spelled `text` exactly, or nullopt.
template <typename E>
std::optional<E> fromKeyword(QStringView text);
/// Every spelling of E, in the enum's order.
template <typename E>
QStringList keywords();

/// Sets *error: `what` (e.g. "the status of recording 12") is `text`, which is none of `known`.
void unknownKeyword(const QString &text, const QString &what, const QStringList &known, QString *error);
/// The value of a keyword column read back from the database, or nullopt and an error naming `what`
/// and the spelling this build does not know.
template <typename E>
std::optional<E> keywordFromDatabase(const QString &text, const QString &what, QString *error)
{
    if (const auto v = fromKeyword<E>(text))
        return v;
    unknownKeyword(text, what, keywords<E>(), error);
    return std::nullopt;
}

} // namespace imulab::store
