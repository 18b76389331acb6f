#include "analysis/vibration/ProfileJson.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace imulab::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::vibration", s); }

/// Reads keys of one object, collecting what is missing or not a number.
class Reader
{
public:
    Reader(const QJsonObject &o, QString where, QStringList &errors) : m_o(o), m_where(std::move(where)), m_errors(errors) {}

    double number(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isDouble()) {
            m_errors << (v.isUndefined() ? tr("%1: '%2' is missing") : tr("%1: '%2' is not a number"))
                            .arg(m_where, QLatin1String(key));
            return 0;
        }
        return v.toDouble();
    }
    std::optional<double> optionalNumber(const char *key)
    {
        if (!m_o.contains(QLatin1String(key)) || m_o.value(QLatin1String(key)).isNull())
            return std::nullopt;
        return number(key);
    }
    double numberOr(const char *key, double fallback) { return optionalNumber(key).value_or(fallback); }
    QJsonArray array(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isUndefined() && !v.isArray())
            m_errors << tr("%1: '%2' is not a list").arg(m_where, QLatin1String(key));
        return v.toArray();
    }
    QJsonObject object(const QJsonValue &v, const QString &what)
    {
        if (!v.isObject())
            m_errors << tr("%1: %2 is not an object").arg(m_where, what);
        return v.toObject();
    }

private:
    QJsonObject m_o;
    QString m_where;
    QStringList &m_errors;
};

QString modeKeyword(SweepMode m) { return m == SweepMode::Linear ? QStringLiteral("linear") : QStringLiteral("log"); }
} // namespace

QJsonObject toJson(const Profile &p)
{
    QJsonArray breakpoints, bands, sines;
    for (const Breakpoint &b : p.breakpoints)
        breakpoints.append(QJsonObject{{"f_hz", b.frequencyHz}, {"asd_g2_per_hz", b.asd}});
    for (const NarrowBand &b : p.narrowBands)
        bands.append(QJsonObject{{"f_lo_hz", b.fLoHz},
                                 {"f_hi_hz", b.fHiHz},
                                 {"asd_g2_per_hz", b.asd},
                                 {"sweep_rate_hz_per_s", b.sweepRateHzPerS}});
    for (const SineSweep &s : p.sineSweeps) {
        QJsonObject o{{"f1_hz", s.f1Hz}, {"f2_hz", s.f2Hz}, {"amplitude_g_peak", s.amplitudeG}, {"mode", modeKeyword(s.mode)}};
        o.insert(s.mode == SweepMode::Linear ? QStringLiteral("rate_hz_per_s") : QStringLiteral("rate_oct_per_min"), s.rate);
        sines.append(o);
    }
    QJsonObject o{{"name", p.name},
                  {"description", p.description},
                  {"breakpoints", breakpoints},
                  {"narrow_bands", bands},
                  {"sine_sweeps", sines},
                  {"tolerances", QJsonObject{{"alarm_db", p.tolerances.alarmDb},
                                             {"abort_db", p.tolerances.abortDb},
                                             {"grms_fraction", p.tolerances.grmsFraction}}}};
    if (p.broadbandSweepRateHzPerS)
        o.insert(QStringLiteral("broadband_sweep_rate_hz_per_s"), *p.broadbandSweepRateHzPerS);
    if (p.sectionDurationS)
        o.insert(QStringLiteral("section_duration_s"), *p.sectionDurationS);
    return o;
}

std::optional<Profile> profileFromJson(const QJsonObject &o, QString *error)
{
    QStringList errors;
    Reader top(o, tr("profile"), errors);
    Profile p;
    p.name = o.value(QLatin1String("name")).toString();
    p.description = o.value(QLatin1String("description")).toString();
    if (!o.value(QLatin1String("breakpoints")).isArray())
        errors << tr("profile: 'breakpoints' is missing or not a list");
    const QJsonArray breakpoints = top.array("breakpoints");
    for (qsizetype i = 0; i < breakpoints.size(); ++i) {
        const QString where = tr("breakpoint %1").arg(i + 1);
        Reader r(top.object(breakpoints[i], where), where, errors);
        p.breakpoints.push_back({r.number("f_hz"), r.number("asd_g2_per_hz")});
    }
    p.broadbandSweepRateHzPerS = top.optionalNumber("broadband_sweep_rate_hz_per_s");
    const QJsonArray bands = top.array("narrow_bands");
    for (qsizetype i = 0; i < bands.size(); ++i) {
        const QString where = tr("narrow band %1").arg(i + 1);
        Reader r(top.object(bands[i], where), where, errors);
        p.narrowBands.push_back(
            {r.number("f_lo_hz"), r.number("f_hi_hz"), r.number("asd_g2_per_hz"), r.number("sweep_rate_hz_per_s")});
    }
    const QJsonArray sines = top.array("sine_sweeps");
    for (qsizetype i = 0; i < sines.size(); ++i) {
        const QString where = tr("sine sweep %1").arg(i + 1);
        const QJsonObject so = top.object(sines[i], where);
        Reader r(so, where, errors);
        SineSweep s;
        s.f1Hz = r.number("f1_hz");
        s.f2Hz = r.number("f2_hz");
        s.amplitudeG = r.number("amplitude_g_peak");
        const QString mode = so.value(QLatin1String("mode")).toString();
        if (mode == QLatin1String("linear")) {
            s.mode = SweepMode::Linear;
            s.rate = r.number("rate_hz_per_s");
        } else if (mode == QLatin1String("log")) {
            s.mode = SweepMode::Logarithmic;
            s.rate = r.number("rate_oct_per_min");
        } else {
            errors << tr("%1: 'mode' is '%2', not linear or log").arg(where, mode);
        }
        p.sineSweeps.push_back(s);
    }
    if (o.contains(QLatin1String("tolerances"))) {
        const QJsonObject t = top.object(o.value(QLatin1String("tolerances")), QStringLiteral("'tolerances'"));
        Reader r(t, tr("tolerances"), errors);
        p.tolerances.alarmDb = r.numberOr("alarm_db", p.tolerances.alarmDb);
        p.tolerances.abortDb = r.numberOr("abort_db", p.tolerances.abortDb);
        p.tolerances.grmsFraction = r.numberOr("grms_fraction", p.tolerances.grmsFraction);
    }
    p.sectionDurationS = top.optionalNumber("section_duration_s");
    if (errors.isEmpty())
        errors = validate(p);
    if (!errors.isEmpty()) {
        if (error)
            *error = errors.join(QLatin1Char('\n'));
        return std::nullopt;
    }
    return p;
}

} // namespace imulab::vibration
