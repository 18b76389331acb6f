#include "io/ReferenceFile.h"

#include "io/WavFile.h"
#include "text/TextTable.h"
#include "units/Units.h"

#include <QCoreApplication>

namespace imulab::io {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::io::ReferenceFile", s); }

std::optional<TimeSeries> fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return std::nullopt;
}

std::optional<TimeSeries> fromWav(const QString &path, const ReferenceFileOptions &o, QString *source, QString *error)
{
    if (!o.fullScaleV || !o.mvPerG)
        return fail(error, tr("%1: a WAV file holds fractions of full scale: give the volts at full scale and the sensitivity (mV/g)")
                               .arg(path));
    const auto wav = readWav(path, error);
    if (!wav)
        return std::nullopt;
    bool ok = o.column.isEmpty();
    const int channel = ok ? 1 : o.column.toInt(&ok);
    if (!ok || channel < 1 || channel > int(wav->channels.size()))
        return fail(error, tr("%1: channel '%2' is not one of 1 … %3").arg(path, o.column).arg(wav->channels.size()));
    if (source)
        *source = tr("%1, channel %2 (%3 Hz, %4-bit %5)")
                      .arg(path)
                      .arg(channel)
                      .arg(wav->sampleRate)
                      .arg(wav->bitsPerSample)
                      .arg(wav->floatingPoint ? tr("float") : tr("PCM"));
    const auto &values = wav->channels[std::size_t(channel - 1)];
    TimeSeries r;
    r.t.resize(values.size());
    r.y.resize(values.size());
    const double toSi = *o.fullScaleV * 1000 / *o.mvPerG * units::kStandardGravity;
    for (std::size_t i = 0; i < values.size(); ++i) {
        r.t[i] = o.wavStartS + double(i) / wav->sampleRate;
        r.y[i] = values[i] * toSi;
    }
    return r;
}

} // namespace

std::optional<TimeSeries> readReferenceFile(const QString &path, const ReferenceFileOptions &o, QString *source, QString *error)
{
    if (path.endsWith(QLatin1String(".wav"), Qt::CaseInsensitive))
        return fromWav(path, o, source, error);
    auto table = text::readTextTable(path, {}, error);
    if (!table)
        return std::nullopt;
    const int timeAt = table->findAny({QStringLiteral("t"), QStringLiteral("t_s"), QStringLiteral("time")});
    if (timeAt < 0)
        return fail(error, tr("%1: the reference needs a time column (t, t_s or time)").arg(path));
    QString column = o.column;
    if (column.isEmpty())
        for (std::size_t i = 0; i < table->columns.size() && column.isEmpty(); ++i)
            if (int(i) != timeAt && table->columns[i].numeric)
                column = table->columns[i].name;
    const int at = table->find(column);
    if (at < 0 || !table->columns[std::size_t(at)].numeric)
        return fail(error, tr("%1: no numeric reference column '%2'").arg(path, column));
    if (source)
        *source = tr("%1, column %2").arg(path, column);
    TimeSeries r{std::move(table->columns[std::size_t(timeAt)].values), std::move(table->columns[std::size_t(at)].values)};
    for (std::size_t i = 1; i < r.t.size(); ++i)
        if (!(r.t[i] > r.t[i - 1]))
            return fail(error, tr("%1, column %2: time does not increase at row %3").arg(path, column).arg(i + 1));
    if (o.mvPerG)
        for (double &v : r.y)
            v *= units::kStandardGravity / *o.mvPerG;
    for (double &t : r.t)
        t += o.tableOffsetS;
    return r;
}

} // namespace imulab::io
