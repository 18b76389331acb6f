#include "cli/StoredRecording.h"

#include "cli/Command.h"
#include "cli/StoreCli.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::StoredRecording", s); }
}

void addStoredRecordingOptions(QCommandLineParser &p)
{
    storecli::addDatabaseOption(p);
    p.addOption({QStringLiteral("recording"), tr("Analyse this stored recording instead of an INPUT file."), tr("ID")});
}

bool wantsStoredRecording(const QCommandLineParser &p) { return p.isSet(QStringLiteral("recording")); }

StoredRecording loadStoredRecording(const QCommandLineParser &p, ChannelMask want)
{
    const qint64 id = storecli::idOption(p, QStringLiteral("recording"));
    const QString db = storecli::databasePath(p);
    if (!QFileInfo::exists(db))
        throw Failure{tr("%1: no such lab database").arg(db)};
    // Open the file first: an error about it names it once, not after "recording N in FILE" again.
    QString why;
    const auto c = store::openForReading(db, &why);
    if (!c)
        throw Failure{why};
    StoredRecording r;
    r.description = tr("recording %1 in %2").arg(id).arg(db);
    auto samples = store::readRecording(*c, id, &why, &r.sampleRate, want, &r.spans);
    if (!samples)
        throw Failure{QStringLiteral("%1: %2").arg(r.description, why)};
    r.samples = std::move(*samples);
    r.segments = store::RecordingRepository(*c, store::defaultActor()).segments(id, &why);
    if (!why.isEmpty())
        throw Failure{QStringLiteral("%1: %2").arg(r.description, why)};
    return r;
}

} // namespace imulab::cli
