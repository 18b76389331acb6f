#pragma once

#include "sim/ImuModel.h"
#include "sim/PoseSequence.h"
#include "sim/VirtualImu.h"

#include <QCommandLineParser>

#include <cstdint>
#include <optional>
#include <vector>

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
    std::vector<sim::SineMotion> excitation; ///< --excite: a shaker under the fixture (signal tests)
};

/// Adds --preset --seed --rate --duration --position --sequence --transition --tilt --latitude
/// --altitude --gravity --damaged --set --excite, with `defaultDuration` for --duration.
void addSimOptions(QCommandLineParser &p, const QString &defaultDuration);
/// Parses them; a wrong value is a usage Failure. With `zeroDurationMeansForever`, --duration 0 gives a single
/// position that lasts until the caller stops.
SimSetup parseSimOptions(const QCommandLineParser &p, bool zeroDurationMeansForever = false);
/// One --excite: "y:sine:0.3g:6Hz", "y:chirp:0.3g:5Hz:10Hz:0.5[:up]"; nullopt with why.
std::optional<sim::SineMotion> parseExcitation(const QString &spec, QString *why);
/// The synopsis fragment and the help paragraphs for those options.
QString simOptionsSynopsis();
QString simOptionsDetails();

} // namespace imulab::cli
