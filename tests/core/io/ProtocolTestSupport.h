#pragma once
// Shared by the decoder suites: the refdata vector-file reader and helpers that feed a decoder in
// pieces, so every suite checks framing the same way.

#include "io/protocol/FrameDecoder.h"

#include <QByteArray>
#include <QFile>
#include <QMap>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

namespace testsupport {

/// One "[name]" block of a refdata vector file: its key = value lines.
struct Vector
{
    QString name;
    QMap<QString, QString> keys;
    [[nodiscard]] QByteArray bytes() const
    {
        if (keys.contains(QStringLiteral("hex")))
            return QByteArray::fromHex(keys.value(QStringLiteral("hex")).remove(QLatin1Char(' ')).toLatin1());
        return keys.value(QStringLiteral("line")).toLatin1() + "\r\n";
    }
    [[nodiscard]] bool accept() const { return keys.value(QStringLiteral("expect")).startsWith(QLatin1String("accept")); }
};

inline QString refdata(const QString &rel) { return qEnvironmentVariable("IMULAB_REFDATA") + QStringLiteral("/protocols/") + rel; }

inline std::vector<Vector> readVectors(const QString &file)
{
    std::vector<Vector> out;
    QFile f(refdata(file));
    if (!f.open(QIODevice::ReadOnly))
        return out;
    for (const QByteArray &raw : f.readAll().split('\n')) {
        const QString line = QString::fromUtf8(raw).trimmed();
        if (line.startsWith(QLatin1Char('#')) || line.isEmpty())
            continue;
        if (line.startsWith(QLatin1Char('[')) && line.endsWith(QLatin1Char(']'))) {
            out.push_back({line.mid(1, line.size() - 2), {}});
            continue;
        }
        const auto eq = line.indexOf(QLatin1Char('='));
        if (eq > 0 && !out.empty())
            out.back().keys.insert(line.left(eq).trimmed(), line.mid(eq + 1).trimmed());
    }
    return out;
}

/// "a=1 b=(2,3) c=4" → {a:"1", b:"(2,3)", c:"4"}; values stop at the next space.
inline QMap<QString, QString> fields(const QString &text)
{
    QMap<QString, QString> m;
    for (const QString &tok : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        const auto eq = tok.indexOf(QLatin1Char('='));
        if (eq > 0)
            m.insert(tok.left(eq), tok.mid(eq + 1));
    }
    return m;
}

/// "(1,-2,3)" → {1,-2,3}
inline std::vector<double> tuple(QString s)
{
    s.remove(QLatin1Char('(')).remove(QLatin1Char(')')).remove(QLatin1Char(';'));
    std::vector<double> v;
    for (const QString &p : s.split(QLatin1Char(','), Qt::SkipEmptyParts))
        v.push_back(p.toDouble());
    return v;
}

using Factory = std::function<std::unique_ptr<imulab::io::protocol::FrameDecoder>()>;

struct Result
{
    imulab::SampleBlock block;
    imulab::AcquisitionCounters counters;
};

inline Result decodeAll(const Factory &make, const QByteArray &data)
{
    auto d = make();
    Result r;
    d->feed(data.constData(), std::size_t(data.size()), r.block);
    r.counters = d->counters();
    return r;
}

/// Feeds `data` as [0, cut) then [cut, end).
inline Result decodeSplit(const Factory &make, const QByteArray &data, int cut)
{
    auto d = make();
    Result r;
    d->feed(data.constData(), std::size_t(cut), r.block);
    d->feed(data.constData() + cut, std::size_t(data.size() - cut), r.block);
    r.counters = d->counters();
    return r;
}

/// Exact equality including NaN == NaN, for comparing two decodes of the same bytes.
inline bool sameSamples(const imulab::SampleBlock &a, const imulab::SampleBlock &b)
{
    const auto eq = [](const std::vector<double> &x, const std::vector<double> &y) {
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] == y[i] || (x[i] != x[i] && y[i] != y[i])))
                return false;
        return true;
    };
    bool ok = eq(a.t, b.t) && eq(a.temp, b.temp) && a.counter == b.counter;
    for (int k = 0; k < 3; ++k)
        ok = ok && eq(a.acc[k], b.acc[k]) && eq(a.gyro[k], b.gyro[k]);
    return ok;
}

} // namespace testsupport
