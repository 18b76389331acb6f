#pragma once

#include "io/protocol/FrameDecoder.h"

#include <QCommandLineParser>

#include <memory>

namespace imulab::cli {

/// --protocol and the per-protocol decoder options (MAVLink filters, text column mapping and units),
/// shared by the commands that decode a device's bytes.
void addDecoderOptions(QCommandLineParser &p);
/// --protocol; a missing or unknown one is a usage Failure (emulate speaks it, the others decode it).
io::protocol::Protocol protocolOption(const QCommandLineParser &p);
/// A usage Failure for a missing or unknown protocol or a bad option value.
std::unique_ptr<io::protocol::FrameDecoder> decoderFromOptions(const QCommandLineParser &p);
QString decoderOptionsDetails();

} // namespace imulab::cli
