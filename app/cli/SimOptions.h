#pragma once

#include "sim/ImuModel.h"
#include "sim/PoseSequence.h"
#include "sim/VirtualImu.h"

#include <QCommandLineParser>

#include <cstdint>

namespace imulab::cli {

/// The virtual IMU's command-line options, shared by `simulate` and `emulate` so both describe and
/// parse them the same way.
struct SimSetup
{
    sim::ImuModel model;
    sim::Environment env;
    std::uint64_t seed = 1;
    sim::PoseSequence sequence;
    bool damaged = false;
};

/// Adds --preset --seed --rate --duration --position --sequence --transition --tilt --latitude
/// --altitude --gravity --damaged --set, with `defaultDuration` for --duration.
void addSimOptions(QCommandLineParser &p, const QString &defaultDuration);
/// Parses them; a wrong value is a usage Failure. With `zeroDurationMeansForever`, --duration 0 gives a single
/// position that lasts until the caller stops.
SimSetup parseSimOptions(const QCommandLineParser &p, bool zeroDurationMeansForever = false);
/// The synopsis fragment and the help paragraphs for those options.
QString simOptionsSynopsis();
QString simOptionsDetails();

} // namespace imulab::cli
