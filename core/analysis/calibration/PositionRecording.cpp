#include "analysis/calibration/PositionRecording.h"

#include "text/TextTable.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace imulab::calibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::calibration", s); }

QStringList names(const QString &prefix, QChar axis)
{
    // acc_x, acc_x_counts, accx, ax … in order of preference
    const QStringList stems = prefix == QLatin1String("acc") ? QStringList{QStringLiteral("acc"), QStringLiteral("accel")}
                                                             : QStringList{QStringLiteral("gyro"), QStringLiteral("gyr")};
    QStringList out;
    for (const auto &s : stems) {
        out << s + QLatin1Char('_') + axis << s + QLatin1Char('_') + axis + QStringLiteral("_counts") << s + axis;
    }
    out << (prefix == QLatin1String("acc") ? QStringLiteral("a") : QStringLiteral("w")) + axis;
    return out;
}
} // namespace

std::optional<InputUnit> parseInputUnit(units::Quantity quantity, const QString &text)
{
    const QString t = text.trimmed().toLower();
    if (t == QLatin1String("counts") || t == QLatin1String("a.u.") || t == QLatin1String("raw"))
        return InputUnit::rawCounts();
    if (const auto f = units::parseUnit(quantity, t))
        return InputUnit{*f};
    return std::nullopt;
}

QString inputUnitName(units::Quantity quantity, InputUnit unit)
{
    if (unit.counts())
        return QStringLiteral("counts");
    return quantity == units::Quantity::Acceleration ? QStringLiteral("m/s^2") : QStringLiteral("rad/s");
}

std::optional<std::vector<Section>> parseSections(const QByteArray &json, std::size_t rows, QString *error)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = pe.error != QJsonParseError::NoError ? tr("not JSON: %1 at offset %2").arg(pe.errorString()).arg(pe.offset)
                                                      : tr("expected a JSON object {label: {\"start\": i, \"end\": j}}");
        return std::nullopt;
    }
    std::vector<Section> out;
    const QJsonObject o = doc.object();
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QJsonObject s = it.value().toObject();
        const QJsonValue start = s.value(QLatin1String("start")), end = s.value(QLatin1String("end"));
        if (!start.isDouble() || !end.isDouble()) {
            *error = tr("section '%1': needs numeric \"start\" and \"end\" (row indices, end exclusive)").arg(it.key());
            return std::nullopt;
        }
        const double b = start.toDouble(), e = end.toDouble();
        if (b < 0 || e <= b || e > double(rows) || b != std::floor(b) || e != std::floor(e)) {
            *error = tr("section '%1': rows %2–%3 are not a range inside the %4 data rows")
                         .arg(it.key())
                         .arg(b)
                         .arg(e)
                         .arg(rows);
            return std::nullopt;
        }
        Section sec{it.key(), std::size_t(b), std::size_t(e), std::nullopt};
        if (s.contains(QLatin1String("up"))) {
            const QJsonArray a = s.value(QLatin1String("up")).toArray();
            const Eigen::Vector3d u(a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble());
            if (a.size() != 3 || !(u.norm() > 0.5 && u.norm() < 2)) {
                *error = tr("section '%1': \"up\" must be a unit vector [x, y, z] in sensor axes").arg(it.key());
                return std::nullopt;
            }
            sec.up = u.normalized();
        } else if (const auto o = parsePositionLabel(it.key())) {
            sec.up = o->up();
        }
        out.push_back(sec);
    }
    std::sort(out.begin(), out.end(), [](const Section &a, const Section &b) { return a.begin < b.begin; });
    return out;
}

std::optional<PositionRecording> readPositionRecording(const QString &path, const PositionRecordingOptions &options, QString *error)
{
    QString e;
    const auto table = text::readTextTable(path, {}, &e);
    if (!table) {
        *error = e;
        return std::nullopt;
    }
    PositionRecording s;
    s.accUnit = options.accUnit;
    s.gyroUnit = options.gyroUnit;
    const double accFactor = options.accUnit.toSi.value_or(1.0); // counts stay counts
    const double gyroFactor = options.gyroUnit.toSi.value_or(1.0);
    for (int a = 0; a < 3; ++a) {
        const QChar axis = QLatin1Char("xyz"[a]);
        const int ci = table->findAny(names(QStringLiteral("acc"), axis));
        if (ci < 0 || !table->columns[std::size_t(ci)].numeric) {
            *error = tr("%1: no numeric accelerometer column acc_%2 (expected acc_x, acc_y, acc_z)").arg(path, axis);
            return std::nullopt;
        }
        s.acc[a] = table->columns[std::size_t(ci)].values;
        for (auto &v : s.acc[a])
            v *= accFactor;
        const int gi = table->findAny(names(QStringLiteral("gyro"), axis));
        if (gi >= 0 && table->columns[std::size_t(gi)].numeric) {
            s.gyro[a] = table->columns[std::size_t(gi)].values;
            for (auto &v : s.gyro[a])
                v *= gyroFactor;
        }
    }
    if (s.gyro[0].empty() || s.gyro[1].empty() || s.gyro[2].empty())
        s.gyro = Channels{};
    const int ti = table->findAny({QStringLiteral("t"), QStringLiteral("t_s"), QStringLiteral("time")});
    if (ti >= 0 && table->columns[std::size_t(ti)].numeric) {
        s.t = table->columns[std::size_t(ti)].values;
        // As allan and import: a repeated or backward time is a broken file, not a rate to guess.
        for (std::size_t i = 1; i < s.t.size(); ++i)
            if (!(s.t[i] > s.t[i - 1])) {
                *error = tr("%1:%2: time does not increase (%3 after %4)")
                             .arg(path)
                             .arg(table->lineOfRow[i])
                             .arg(s.t[i], 0, 'g', 17)
                             .arg(s.t[i - 1], 0, 'g', 17);
                return std::nullopt;
            }
    }
    const int tempi = table->findAny({QStringLiteral("temp"), QStringLiteral("temperature")});
    if (tempi >= 0 && table->columns[std::size_t(tempi)].numeric)
        s.temperature = table->columns[std::size_t(tempi)].values;

    if (!options.sectionsFile.isEmpty()) {
        QFile f(options.sectionsFile);
        if (!f.open(QIODevice::ReadOnly)) {
            *error = QStringLiteral("%1: %2").arg(options.sectionsFile, f.errorString());
            return std::nullopt;
        }
        const auto sections = parseSections(f.readAll(), s.rows(), &e);
        if (!sections) {
            *error = QStringLiteral("%1: %2").arg(options.sectionsFile, e);
            return std::nullopt;
        }
        s.sections = *sections;
        return s;
    }
    int li = -1;
    if (!options.labelsColumn.isEmpty()) {
        li = table->find(options.labelsColumn);
        if (li < 0 || table->columns[std::size_t(li)].numeric) {
            *error = tr("%1: --labels: no text column '%2'").arg(path, options.labelsColumn);
            return std::nullopt;
        }
    } else {
        li = table->findAny({QStringLiteral("label"), QStringLiteral("labels"), QStringLiteral("position"), QStringLiteral("part")});
        if (li >= 0 && table->columns[std::size_t(li)].numeric)
            li = -1;
    }
    if (li >= 0) {
        const QStringList &labels = table->columns[std::size_t(li)].text;
        std::size_t begin = 0;
        for (std::size_t i = 1; i <= std::size_t(labels.size()); ++i) {
            if (i == std::size_t(labels.size()) || labels[qsizetype(i)] != labels[qsizetype(begin)]) {
                Section sec{labels[qsizetype(begin)].trimmed(), begin, i, std::nullopt};
                if (const auto o = parsePositionLabel(sec.label))
                    sec.up = o->up();
                s.sections.push_back(sec);
                begin = i;
            }
        }
    }
    return s;
}

} // namespace imulab::calibration
