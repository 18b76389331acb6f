// A virtual unit's static recording written into a lab database, as the store benchmarks need one.
#pragma once

#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/UnitRepository.h"

#include <optional>

namespace imulab::bench {

/// `hours` of the `paper` preset at its 100 Hz, seed `seed`, unit BENCH, not durable (re-creatable);
/// the recording's id, or nullopt with `error`.
inline std::optional<qint64> writeStaticRecording(const QString &path, double hours, std::uint64_t seed, QString *error)
{
    auto c = store::Connection::open(path, {}, error);
    if (!c)
        return std::nullopt;
    const auto unit = store::UnitRepository(c->db(), QStringLiteral("bench")).findOrAdd(QStringLiteral("BENCH"), error);
    if (!unit)
        return std::nullopt;
    const auto model = *sim::preset(QStringLiteral("paper"));
    store::Recording r;
    r.unitId = unit->id;
    r.sampleRate = model.sampleRate;
    if (!store::RecordingRepository(c->db(), QStringLiteral("bench")).create(r, error))
        return std::nullopt;
    store::WriterOptions o;
    o.durable = false;
    store::RecordingWriter w(path, r.id, o);
    if (!w.start(error))
        return std::nullopt;
    sim::VirtualImu imu(model, sim::Environment::torino(), seed);
    const auto total = static_cast<std::size_t>(hours * 3600 * model.sampleRate);
    for (std::size_t done = 0; done < total; done += 1000)
        w.append(imu.generate(1000));
    if (!w.finish(error))
        return std::nullopt;
    return r.id;
}

} // namespace imulab::bench
