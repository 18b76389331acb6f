#include "procedure/vibration/EventLogCsv.h"

#include <QCoreApplication>
#include <QMap>

#include <cmath>
#include <limits>
#include <optional>

namespace imulab::procedure::vibration {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::vibration::EventLogCsv", s); }

/// One CSV record of one line (RFC 4180 quoting, no line breaks inside a field); nullopt when a quote
/// is left open.
std::optional<QStringList> fields(const QString &line)
{
    QStringList out;
    QString field;
    bool quoted = false, wasQuoted = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                field += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"') && field.trimmed().isEmpty()) {
            quoted = wasQuoted = true;
            field.clear();
        } else if (c == QLatin1Char(',')) {
            out << (wasQuoted ? field : field.trimmed());
            field.clear();
            wasQuoted = false;
        } else {
            field += c;
        }
    }
    if (quoted)
        return std::nullopt;
    out << (wasQuoted ? field : field.trimmed());
    return out;
}

/// The section a row names: "x endurance" (or x:endurance, x/endurance), or the axis alone.
std::optional<int> sectionOf(const QString &text, const Plan &plan, const ScheduleState &state, QString *why)
{
    QString spec = text.trimmed().toLower();
    spec.replace(QLatin1Char(':'), QLatin1Char(' ')).replace(QLatin1Char('/'), QLatin1Char(' '));
    const QStringList words = spec.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    const auto axis = words.isEmpty() ? std::nullopt : parseAxis(words.first());
    if (!axis || words.size() > 2) {
        *why = tr("'%1' is not a section (x functional-1, y endurance, z functional-2) or an axis (x, y, z)").arg(text);
        return std::nullopt;
    }
    if (words.size() == 2) {
        const auto kind = parseSection(words[1]);
        const auto at = kind ? plan.find(*axis, *kind) : std::nullopt;
        if (!at)
            *why = tr("the plan has no section '%1'").arg(text);
        return at;
    }
    if (state.current && plan.sections[std::size_t(*state.current)].axis == *axis)
        return state.current;
    if (state.pendingDecision && plan.sections[std::size_t(*state.pendingDecision)].axis == *axis)
        return state.pendingDecision;
    for (std::size_t i = 0; i < state.sections.size(); ++i)
        if (plan.sections[i].axis == *axis && state.sections[i].status != SectionStatus::Complete)
            return int(i);
    *why = tr("every section of axis %1 is complete").arg(axisName(*axis));
    return std::nullopt;
}

} // namespace

EventLogImport readEventLog(const QByteArray &csv, const Plan &plan, const std::vector<Event> &logged, const QString &operatorName)
{
    EventLogImport out;
    std::vector<Event> so = logged; // what each row is checked against: the log, then the rows before it
    qint64 provisionalId = std::numeric_limits<qint64>::max() / 2;
    QMap<QString, int> column;
    const QStringList lines = QString::fromUtf8(csv).split(QLatin1Char('\n'));
    for (int n = 0; n < lines.size(); ++n) {
        const int lineNo = n + 1;
        QString line = lines[n];
        if (line.endsWith(QLatin1Char('\r')))
            line.chop(1);
        if (line.trimmed().isEmpty() || line.trimmed().startsWith(QLatin1Char('#')))
            continue;
        const auto f = fields(line);
        auto fail = [&](const QString &why) { out.errors << tr("line %1: %2").arg(lineNo).arg(why); };
        if (!f) {
            fail(tr("a quoted field is not closed"));
            continue;
        }
        if (column.isEmpty()) { // the header
            for (int i = 0; i < f->size(); ++i)
                column.insert((*f)[i].toLower() == QLatin1String("axis") ? QStringLiteral("section") : (*f)[i].toLower(), i);
            QStringList missing;
            for (const char *need : {"utc", "event", "section"})
                if (!column.contains(QLatin1String(need)))
                    missing << QLatin1String(need);
            if (!missing.isEmpty()) {
                fail(tr("the header must name the columns utc, event and section (or axis); missing: %1").arg(missing.join(QStringLiteral(", "))));
                return out; // nothing below can be read
            }
            continue;
        }
        auto cell = [&](const char *name) {
            const int i = column.value(QLatin1String(name), -1);
            return i >= 0 && i < f->size() ? (*f)[i] : QString();
        };
        if (f->size() > column.size()) {
            fail(tr("%1 fields where the header has %2").arg(f->size()).arg(column.size()));
            continue;
        }
        Event e;
        e.operatorName = cell("operator").isEmpty() ? operatorName : cell("operator");
        e.text = cell("text");
        QDateTime utc = QDateTime::fromString(cell("utc"), Qt::ISODateWithMs);
        if (utc.isValid() && utc.timeSpec() == Qt::LocalTime)
            utc.setTimeSpec(Qt::UTC);
        if (!utc.isValid()) {
            fail(tr("'%1' is not an ISO 8601 time (2026-12-21T08:00:00Z)").arg(cell("utc")));
            continue;
        }
        e.utc = utc.toUTC();
        const auto type = parseEventType(cell("event"));
        if (!type) {
            fail(tr("'%1' is not an event (start, pause, resume, level, alarm, abort, complete, dut-failure, inspection, "
                    "note, decision)")
                     .arg(cell("event")));
            continue;
        }
        e.type = *type;
        if (!cell("level_db").isEmpty()) {
            bool ok = false;
            e.levelDb = cell("level_db").toDouble(&ok);
            if (!ok || !std::isfinite(*e.levelDb)) {
                fail(tr("level_db '%1' is not a number of dB").arg(cell("level_db")));
                continue;
            }
        }
        if (!cell("reason").isEmpty()) {
            const auto r = parseReason(cell("reason"));
            if (!r) {
                fail(tr("'%1' is not a reason (operator, control-loss, alarm-limit, abort-limit, grms-limit, drive-limit, "
                        "displacement-limit, interlock, power-loss, other)")
                         .arg(cell("reason")));
                continue;
            }
            e.reason = *r;
        } else if (e.type == EventType::Abort) {
            e.reason = Reason::Other;
        }
        QString why;
        const auto at = sectionOf(cell("section"), plan, replay(plan, so, e.utc), &why);
        if (!at) {
            fail(why);
            continue;
        }
        e.axis = plan.sections[std::size_t(*at)].axis;
        e.section = plan.sections[std::size_t(*at)].kind;
        if (const QString refused = refuse(plan, so, e); !refused.isEmpty()) {
            fail(refused);
            continue;
        }
        out.events.push_back(e);
        e.id = ++provisionalId; // checked rows stand for the next ones, as they will once stored
        so.push_back(e);
    }
    if (column.isEmpty())
        out.errors << tr("the file has no header line (utc,event,section,level_db,reason,text)");
    else if (out.events.empty() && out.errors.isEmpty())
        out.errors << tr("the file has no events");
    return out;
}

} // namespace imulab::procedure::vibration
