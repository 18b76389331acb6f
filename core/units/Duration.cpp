#include "units/Duration.h"

#include <QRegularExpression>

#include <cmath>

namespace imulab::units {

namespace {

std::optional<double> parseOne(const QString &text, bool needsUnit)
{
    static const QRegularExpression re(
        QStringLiteral(R"(^\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\s*(ms|s|sec|min|h|d)?\s*$)"));
    const auto m = re.match(text);
    if (!m.hasMatch() || (needsUnit && m.captured(2).isEmpty()))
        return std::nullopt;
    // Group 1 holds the mantissa only; re-read the whole number including any exponent.
    const QString unit = m.captured(2);
    QString number = text.trimmed();
    number.chop(unit.size());
    bool ok = false;
    const double value = number.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value) || value < 0)
        return std::nullopt;
    double scale = 1.0;
    if (unit == QLatin1String("ms"))
        scale = 1e-3;
    else if (unit == QLatin1String("min"))
        scale = 60.0;
    else if (unit == QLatin1String("h"))
        scale = 3600.0;
    else if (unit == QLatin1String("d"))
        scale = 86400.0;
    return value * scale;
}

} // namespace

std::optional<double> parseDuration(const QString &text)
{
    // "1 h 30 min" (as formatDuration writes it): parts that each name their unit, summed.
    static const QRegularExpression part(QStringLiteral(R"([0-9.eE+-]+\s*(?:ms|sec|s|min|h|d)(?![a-z]))"));
    auto it = part.globalMatch(text);
    QStringList parts;
    qsizetype covered = 0;
    while (it.hasNext()) {
        const auto m = it.next();
        if (!text.mid(covered, m.capturedStart() - covered).trimmed().isEmpty())
            return parseOne(text, false); // not a sequence of parts
        parts << m.captured();
        covered = m.capturedEnd();
    }
    if (parts.size() < 2 || !text.mid(covered).trimmed().isEmpty())
        return parseOne(text, false);
    double total = 0;
    for (const auto &p : parts) {
        const auto v = parseOne(p, true);
        if (!v)
            return std::nullopt;
        total += *v;
    }
    return total;
}

QString formatDurationExact(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0)
        return QStringLiteral("—");
    if (seconds > 0 && seconds < 1.0)
        return QStringLiteral("%1 ms").arg(seconds * 1e3, 0, 'g', 15);
    const double whole = std::floor(seconds);
    const auto total = static_cast<long long>(whole);
    const long long h = total / 3600, min = (total % 3600) / 60;
    const double s = seconds - double(h * 3600 + min * 60);
    QStringList parts;
    if (h)
        parts << QStringLiteral("%1 h").arg(h);
    if (min)
        parts << QStringLiteral("%1 min").arg(min);
    if (s > 0 || parts.isEmpty())
        parts << QStringLiteral("%1 s").arg(s, 0, 'g', 15);
    return parts.join(QLatin1Char(' '));
}

QString formatDuration(double seconds)
{
    if (!std::isfinite(seconds))
        return QStringLiteral("—");
    if (seconds < 1.0)
        return QStringLiteral("%1 ms").arg(seconds * 1e3, 0, 'g', 4);
    if (seconds < 120.0)
        return QStringLiteral("%1 s").arg(seconds, 0, 'g', 4);
    const auto total = static_cast<long long>(std::llround(seconds));
    const long long h = total / 3600, min = (total % 3600) / 60, s = total % 60;
    if (h == 0)
        return s ? QStringLiteral("%1 min %2 s").arg(min).arg(s) : QStringLiteral("%1 min").arg(min);
    return min ? QStringLiteral("%1 h %2 min").arg(h).arg(min) : QStringLiteral("%1 h").arg(h);
}

} // namespace imulab::units
