#include "procedure/StepParameters.h"

#include "analysis/comparison/Verdict.h"
#include "procedure/vibration/Tracker.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QSet>

#include <cmath>

namespace imulab::procedure {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::StepParameters", s); }

using store::StepKind;

/// Checks one object's keys and values, collecting the problems with a prefix ("run 3: ").
class Checker
{
public:
    Checker(const QJsonObject &o, QString prefix, QStringList *problems) : m_o(o), m_prefix(std::move(prefix)), m_problems(problems) {}

    void say(const QString &problem) { *m_problems << m_prefix + problem; }
    /// A number in [lo, hi] (lo excluded when `openLow`); `what` names it for people.
    void number(const char *key, double lo, double hi, bool openLow, const QString &unit)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isUndefined())
            return say(tr("%1 is missing").arg(QLatin1String(key)));
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return say(tr("%1 must be a number, not '%2'").arg(QLatin1String(key), text(v)));
        const double x = v.toDouble();
        if ((openLow ? x <= lo : x < lo) || x > hi)
            say(tr("%1 = %2 %3 is outside %4%5 … %6 %3")
                    .arg(QLatin1String(key), QString::number(x), unit, openLow ? QStringLiteral("(") : QStringLiteral("["),
                         QString::number(lo), QString::number(hi)));
    }
    void duration(const char *key, double lo, double hi, bool openLow)
    {
        number(key, lo, hi, openLow, QStringLiteral("s"));
    }
    QString string(const char *key, const QStringList &allowed = {})
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isUndefined()) {
            say(tr("%1 is missing").arg(QLatin1String(key)));
            return {};
        }
        const QString s = v.toString();
        if (!v.isString() || s.trimmed().isEmpty())
            say(tr("%1 must be a text, not '%2'").arg(QLatin1String(key), text(v)));
        else if (!allowed.isEmpty() && !allowed.contains(s))
            say(tr("%1 = '%2' is not one of %3").arg(QLatin1String(key), s, allowed.join(QStringLiteral(", "))));
        return s;
    }
    void onlyKeys(const QStringList &known)
    {
        for (const QString &k : m_o.keys())
            if (!known.contains(k))
                say(tr("there is no parameter '%1' (this step has %2)").arg(k, known.join(QStringLiteral(", "))));
    }
    static QString text(const QJsonValue &v)
    {
        if (v.isString())
            return v.toString();
        if (v.isDouble())
            return QString::number(v.toDouble());
        if (v.isBool())
            return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        return v.isArray() ? QStringLiteral("[…]") : v.isObject() ? QStringLiteral("{…}") : QStringLiteral("null");
    }

private:
    const QJsonObject &m_o;
    QString m_prefix;
    QStringList *m_problems;
};

constexpr double kDay = 86400;
const QStringList kFaces{QStringLiteral("+x"), QStringLiteral("-x"), QStringLiteral("+y"),
                         QStringLiteral("-y"), QStringLiteral("+z"), QStringLiteral("-z")};

void checkSixPosition(const QJsonObject &o, QStringList *problems)
{
    Checker c(o, {}, problems);
    c.onlyKeys({QStringLiteral("dwell_s"), QStringLiteral("transition_s"), QStringLiteral("faces")});
    c.duration("dwell_s", 0, kDay, true);
    c.duration("transition_s", 0, 3600, false);
    const QJsonValue faces = o.value(QStringLiteral("faces"));
    QSet<QString> seen;
    for (const auto &f : faces.toArray()) {
        if (!kFaces.contains(f.toString()))
            c.say(tr("faces: '%1' is not one of %2").arg(Checker::text(f), kFaces.join(QStringLiteral(", "))));
        else if (seen.contains(f.toString()))
            c.say(tr("faces: %1 is named twice").arg(f.toString()));
        seen.insert(f.toString());
    }
    if (!faces.isArray() || seen.size() != 6)
        c.say(tr("faces must name each of the six faces once, in the order they are turned up (%1)")
                  .arg(kFaces.join(QStringLiteral(", "))));
}

void checkStaticAllan(const QJsonObject &o, QStringList *problems)
{
    Checker c(o, {}, problems);
    c.onlyKeys({QStringLiteral("warmup_s"), QStringLiteral("duration_s"), QStringLiteral("rate_hz"), QStringLiteral("face")});
    c.duration("warmup_s", 0, 2 * kDay, false);
    c.duration("duration_s", 0, 7 * kDay, true);
    c.number("rate_hz", 1, 2000, false, QStringLiteral("Hz"));
    c.string("face", kFaces);
}

void checkSignalTests(const QJsonObject &o, QStringList *problems)
{
    Checker c(o, {}, problems);
    c.onlyKeys({QStringLiteral("runs")});
    const QJsonArray runs = o.value(QStringLiteral("runs")).toArray();
    if (runs.isEmpty())
        return c.say(tr("runs: the step has no run"));
    QSet<QString> names;
    for (int i = 0; i < runs.size(); ++i) {
        const QJsonObject r = runs[i].toObject();
        Checker rc(r, tr("run %1: ").arg(i + 1), problems);
        const QString name = rc.string("name");
        if (names.contains(name))
            rc.say(tr("the name '%1' is used by another run").arg(name));
        names.insert(name);
        const QString kind = rc.string("kind", {QStringLiteral("sine"), QStringLiteral("sweep")});
        rc.string("axis", {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
        rc.number("amplitude_g", 0, 50, true, QStringLiteral("g"));
        rc.duration("duration_s", 0, 3600, true);
        if (kind == QLatin1String("sweep")) {
            rc.onlyKeys({QStringLiteral("name"), QStringLiteral("kind"), QStringLiteral("axis"), QStringLiteral("amplitude_g"),
                         QStringLiteral("f1_hz"), QStringLiteral("f2_hz"), QStringLiteral("rate_hz_per_s"),
                         QStringLiteral("duration_s")});
            rc.number("f1_hz", 0, 1000, true, QStringLiteral("Hz"));
            rc.number("f2_hz", 0, 1000, true, QStringLiteral("Hz"));
            rc.number("rate_hz_per_s", 0, 100, true, QStringLiteral("Hz/s"));
            const double f1 = r.value(QStringLiteral("f1_hz")).toDouble(), f2 = r.value(QStringLiteral("f2_hz")).toDouble();
            const double rate = r.value(QStringLiteral("rate_hz_per_s")).toDouble();
            if (f1 > 0 && f1 == f2)
                rc.say(tr("a sweep needs two different frequencies (f1_hz = f2_hz = %1 Hz)").arg(f1));
            else if (f1 > 0 && f2 > 0 && rate > 0) {
                const double planned = sweepSeconds(f1, f2, rate), d = r.value(QStringLiteral("duration_s")).toDouble();
                if (std::fabs(d - planned) > 1e-3)
                    rc.say(tr("duration_s = %1 s, but %2 → %3 Hz at %4 Hz/s takes %5 s")
                               .arg(d).arg(f1).arg(f2).arg(rate).arg(planned));
            }
        } else if (kind == QLatin1String("sine")) {
            rc.onlyKeys({QStringLiteral("name"), QStringLiteral("kind"), QStringLiteral("axis"), QStringLiteral("amplitude_g"),
                         QStringLiteral("frequency_hz"), QStringLiteral("duration_s")});
            rc.number("frequency_hz", 0, 1000, true, QStringLiteral("Hz"));
            // Fewer than ten cycles cannot tell the amplitude's stability.
            const double f = r.value(QStringLiteral("frequency_hz")).toDouble(), d = r.value(QStringLiteral("duration_s")).toDouble();
            if (f > 0 && d > 0 && f * d < 10)
                rc.say(tr("%1 s at %2 Hz is %3 cycles; a sine run needs at least 10").arg(d).arg(f).arg(f * d));
        }
    }
}

void checkVibration(const QJsonObject &o, QStringList *problems)
{
    Checker c(o, {}, problems);
    c.onlyKeys({QStringLiteral("profile"), QStringLiteral("sections"), QStringLiteral("axis_mapping"), QStringLiteral("profiles")});
    const QJsonArray sections = o.value(QStringLiteral("sections")).toArray();
    if (sections.isEmpty())
        return c.say(tr("sections: the step has no section"));
    for (int i = 0; i < sections.size(); ++i) {
        const QJsonObject s = sections[i].toObject();
        Checker sc(s, tr("section %1: ").arg(i + 1), problems);
        sc.onlyKeys({QStringLiteral("axis"), QStringLiteral("kind"), QStringLiteral("duration_s")});
        sc.string("axis", {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
        sc.string("kind", {QStringLiteral("functional"), QStringLiteral("endurance")});
        sc.duration("duration_s", 0, 7 * kDay, true);
    }
    if (!problems->isEmpty())
        return;
    QString why;
    if (!vibration::planOfStep(o, &why))
        c.say(why);
}

void checkComparison(const QJsonObject &o, QStringList *problems)
{
    Checker c(o, {}, problems);
    c.onlyKeys({QStringLiteral("c"), QStringLiteral("gravity_window_s"), QStringLiteral("criteria")});
    c.number("c", 1, 10, true, QString());
    c.duration("gravity_window_s", 0, kDay, true);
    const QJsonValue criteria = o.value(QStringLiteral("criteria"));
    QString why;
    if (!criteria.isUndefined() && !criteria.isObject())
        c.say(tr("criteria: an object of criterion: value"));
    else if (criteria.toObject().contains(QStringLiteral("region_factor")))
        c.say(tr("criteria: the region factor is the step's c"));
    else if (!comparison::Criteria::fromJson(criteria.toObject(), &why))
        c.say(why);
}

} // namespace

double sweepSeconds(double f1Hz, double f2Hz, double rateHzPerS) { return std::fabs(f2Hz - f1Hz) / rateHzPerS; }

QStringList checkStepParameters(StepKind kind, const QJsonObject &parameters)
{
    QStringList problems;
    switch (kind) {
    case StepKind::SixPosition:
    case StepKind::SixPositionAfter: checkSixPosition(parameters, &problems); break;
    case StepKind::StaticAllan:
    case StepKind::StaticAllanAfter: checkStaticAllan(parameters, &problems); break;
    case StepKind::SignalTests:
    case StepKind::SignalTestsAfter: checkSignalTests(parameters, &problems); break;
    case StepKind::Vibration: checkVibration(parameters, &problems); break;
    case StepKind::Comparison: checkComparison(parameters, &problems); break;
    }
    return problems;
}

} // namespace imulab::procedure
