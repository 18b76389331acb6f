#include "store/RecordingCsv.h"

#include "platform/OutputFile.h"

#include "text/TextTable.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/Sql.h"
#include "text/Numbers.h"
#include "units/Unit.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <string>

namespace imulab::store {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::store::RecordingCsv", s); }

/// "acc_x [m/s^2]", "acc_x (g)" or plain "acc_x" → name and unit (lower case).
std::pair<QString, QString> splitHeader(const QString &header)
{
    static const QRegularExpression re(QStringLiteral(R"(^\s*([^\[\(]*?)\s*[\[\(]\s*([^\]\)]*?)\s*[\]\)]\s*$)"));
    const auto m = re.match(header);
    if (m.hasMatch())
        return {m.captured(1).toLower(), m.captured(2).toLower()};
    return {header.trimmed().toLower(), QString()};
}

/// SI factor for a unit of a column `quantity` (t, acc, gyro, temp), or nullopt when the unit is not
/// one we know. No unit is the SI one: imulab's own files write it, others may not.
std::optional<double> factor(const QString &quantity, const QString &unit)
{
    const auto q = quantity == QLatin1String("t")      ? units::Quantity::Time
                   : quantity == QLatin1String("acc")  ? units::Quantity::Acceleration
                   : quantity == QLatin1String("gyro") ? units::Quantity::AngularRate
                   : quantity == QLatin1String("temp") ? std::optional(units::Quantity::Temperature)
                                                       : std::nullopt;
    if (!q)
        return std::nullopt;
    if (unit.trimmed().isEmpty())
        return 1.0;
    return units::parseUnit(*q, unit);
}

} // namespace

bool isKnownCsvUnit(const QString &quantity, const QString &unit) { return factor(quantity, unit.toLower()).has_value(); }

namespace {

struct Column
{
    int index = -1;
    double scale = 1;
};

} // namespace

bool exportRecordingCsv(const Connection &db, qint64 recordingId, const QString &csvPath, QString *error)
{
    const auto rec = RecordingRepository(db, defaultActor()).byId(recordingId, error);
    if (!rec)
        return fail(error, error && !error->isEmpty() ? *error : tr("no recording with id %1").arg(recordingId));
    platform::OutputFile::Options target;
    target.expectedBytes = rec->sampleCount * qint64(20 * (1 + rec->channels.size()) + 4); // about 20 characters a value
    QString why;
    const auto file = platform::OutputFile::open(csvPath, target, &why);
    if (!file)
        return fail(error, why);
    // The recording's own channels only: an accelerometer-only unit exports t, acc_x … acc_z.
    const ChannelMask channels = rec->valueChannels();
    std::string out = "t [s]";
    for (const auto &c : Recording::channelsFor(channels))
        if (c.name != QLatin1String("t"))
            out += ',' + c.name.toStdString() + " [" + c.unit.toStdString() + ']';
    out += ",counter\r\n";
    auto sink = [&](const SampleBlock &b) {
        for (std::size_t i = 0; i < b.size(); ++i) {
            text::appendShortest(out, b.t[i]);
            for (int c = 0; c < kValueChannels; ++c)
                if (channels & valueChannelBit(c)) {
                    out += ',';
                    text::appendShortest(out, b.values(c)[i]);
                }
            out += ',';
            out += std::to_string(b.counter[i]);
            out += "\r\n";
        }
        if (out.size() > (1u << 20)) {
            if (!file->write(out.data(), out.size()))
                return false;
            out.clear();
        }
        return true;
    };
    QString readError;
    if (!RecordingReader(db).forEachChunk(recordingId, sink, &readError)) {
        if (readError.isEmpty())
            file->commit(&readError); // the write error that stopped the sink
        return fail(error, readError + file->failureNote());
    }
    file->write(out.data(), out.size()); // a failure is kept for commit()
    if (!file->commit(&why))
        return fail(error, why + file->failureNote());
    return true;
}

std::optional<qint64> importRecordingCsv(const Connection &db, qint64 unitId, const QString &csvPath,
                                         const CsvImportOptions &options, QString *error)
{
    QString e;
    const auto table = text::readTextTable(csvPath, {}, &e);
    if (!table) {
        fail(error, e);
        return std::nullopt;
    }
    if (!table->hasHeader) {
        fail(error, tr("%1:1: a header line is needed to know the columns (t, any of acc_x..acc_z and gyro_x..gyro_z[, temp][, counter])").arg(csvPath));
        return std::nullopt;
    }
    // Recognise columns by name; the unit comes from the options, else the header, else SI.
    struct Wanted
    {
        const char *quantity;
        QStringList names;
    };
    const Wanted wanted[] = {
        {"t", {"t", "time", "timestamp"}},
        {"acc", {"acc_x", "ax", "accel_x"}}, {"acc", {"acc_y", "ay", "accel_y"}}, {"acc", {"acc_z", "az", "accel_z"}},
        {"gyro", {"gyro_x", "gx", "rate_x"}}, {"gyro", {"gyro_y", "gy", "rate_y"}}, {"gyro", {"gyro_z", "gz", "rate_z"}},
        {"temp", {"temp", "temperature"}},    {"counter", {"counter", "count", "sample"}},
    };
    Column columns[9];
    for (int w = 0; w < 9; ++w) {
        for (std::size_t i = 0; i < table->columns.size(); ++i) {
            const auto [name, unit] = splitHeader(table->columns[i].name);
            if (!wanted[w].names.contains(name))
                continue;
            if (!table->columns[i].numeric) {
                fail(error, tr("%1: column '%2' is not numeric").arg(csvPath, table->columns[i].name));
                return std::nullopt;
            }
            const QString quantity = QLatin1String(wanted[w].quantity);
            QString declared = quantity == QLatin1String("t")      ? options.timeUnit
                               : quantity == QLatin1String("acc")  ? options.accelUnit
                               : quantity == QLatin1String("gyro") ? options.gyroUnit
                                                                   : QString();
            const QString used = declared.isEmpty() ? unit : declared.toLower();
            const auto f = quantity == QLatin1String("counter") ? std::optional<double>(1.0) : factor(quantity, used);
            if (!f) {
                fail(error, tr("%1:1: unknown unit '%2' for column '%3'").arg(csvPath, used, table->columns[i].name));
                return std::nullopt;
            }
            columns[w] = {static_cast<int>(i), *f};
            break;
        }
    }
    // Any subset of the six motion channels: accelerometer-only and gyro-only units are normal.
    ChannelMask channels = 0;
    for (int w = 1; w <= 7; ++w)
        if (columns[w].index >= 0)
            channels |= valueChannelBit(w - 1);
    if (!(channels & kMotionChannels)) {
        fail(error, tr("%1:1: no acceleration or rate column (acc_x … acc_z, gyro_x … gyro_z; the header has: %2)")
                        .arg(csvPath)
                        .arg([&] {
                            QStringList n;
                            for (const auto &c : table->columns)
                                n << c.name;
                            return n.join(QStringLiteral(", "));
                        }()));
        return std::nullopt;
    }
    const std::size_t rows = table->rowCount();
    auto value = [&](int w, std::size_t row) {
        const double v = table->columns[static_cast<std::size_t>(columns[w].index)].values[row];
        return columns[w].scale == 1.0 ? v : v * columns[w].scale; // SI stays bit-exact
    };

    double rate = options.sampleRate.value_or(0);
    if (columns[0].index >= 0) {
        for (std::size_t i = 1; i < rows; ++i)
            if (value(0, i) <= value(0, i - 1)) {
                fail(error, tr("%1:%2: time does not increase (%3 after %4)")
                                .arg(csvPath)
                                .arg(table->lineOfRow[i])
                                .arg(value(0, i), 0, 'g', 17)
                                .arg(value(0, i - 1), 0, 'g', 17));
                return std::nullopt;
            }
        if (!options.sampleRate) {
            if (rows < 2) {
                fail(error, tr("%1: one sample gives no rate; give it").arg(csvPath));
                return std::nullopt;
            }
            std::vector<double> dt(rows - 1);
            for (std::size_t i = 1; i < rows; ++i)
                dt[i - 1] = value(0, i) - value(0, i - 1);
            std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
            rate = 1.0 / dt[dt.size() / 2];
            // Sample times printed with limited digits give 99.99999… Hz; a lab rate is a round number.
            if (std::abs(rate - std::round(rate)) < 1e-6 * rate)
                rate = std::round(rate);
        }
    } else if (!options.sampleRate) {
        fail(error, tr("%1: no time column; give the sample rate").arg(csvPath));
        return std::nullopt;
    }
    if (!(rate > 0) || !std::isfinite(rate)) {
        fail(error, tr("%1: the sample rate must be positive").arg(csvPath));
        return std::nullopt;
    }

    QFile raw(csvPath);
    QCryptographicHash fileHash(QCryptographicHash::Sha256);
    if (raw.open(QIODevice::ReadOnly))
        fileHash.addData(&raw);
    Recording r;
    r.unitId = unitId;
    r.sessionId = options.sessionId;
    r.stepId = options.stepId;
    r.sourceKind = SourceKind::Import;
    r.source = {{QStringLiteral("file"), QFileInfo(csvPath).absoluteFilePath()},
                {QStringLiteral("sha256"), QString::fromLatin1(fileHash.result().toHex())},
                {QStringLiteral("rows"), static_cast<qint64>(rows)}};
    r.sampleRate = rate;
    r.channels = Recording::channelsFor(channels);
    SampleBlock b;
    b.reserve(rows, r.hasTemperature);
    for (std::size_t i = 0; i < rows; ++i) {
        b.t.push_back(columns[0].index >= 0 ? value(0, i) : static_cast<double>(i) / rate);
        for (int c = 0; c < kValueChannels; ++c)
            if (channels & valueChannelBit(c))
                b.values(c).push_back(value(1 + c, i));
        b.counter.push_back(columns[8].index >= 0 ? static_cast<std::uint64_t>(value(8, i)) : i);
    }
    // One transaction, nested in the caller's (the unit an import adds): a failure leaves nothing.
    return RecordingWriter::storeWhole(db, r, b, error);
}

} // namespace imulab::store
