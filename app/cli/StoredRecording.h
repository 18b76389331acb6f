#pragma once

#include "model/SampleBlock.h"
#include "store/Entities.h"

#include <QCommandLineParser>
#include <QString>

#include "store/RecordingReader.h"

#include <vector>

namespace imulab::cli {

/// A recording read from the lab database, for commands that take `--db FILE --recording ID` in
/// place of an input file.
struct StoredRecording
{
    QString description; ///< "recording 12 in lab.sqlite", for messages
    SampleBlock samples;
    double sampleRate = 0;
    std::vector<store::Segment> segments; ///< labelled positions, if any
    std::vector<store::ReadSpan> spans;   ///< where the samples came from, per chunk (the time base)
};

/// Declares --db and --recording.
void addStoredRecordingOptions(QCommandLineParser &parser);
/// True when the command line names a stored recording (then no INPUT file may be given).
bool wantsStoredRecording(const QCommandLineParser &parser);
/// Reads it (only the channels `want` names); throws Failure with a one-line reason naming the
/// database and the recording.
StoredRecording loadStoredRecording(const QCommandLineParser &parser, ChannelMask want = store::RecordingReader::kEverything);

} // namespace imulab::cli
