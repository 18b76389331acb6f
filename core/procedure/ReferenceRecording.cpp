#include "procedure/ReferenceRecording.h"

#include "procedure/Campaign.h"
#include "store/RecordingReader.h"
#include "store/RecordingWriter.h"

#include <QCoreApplication>

#include <algorithm>

namespace imulab::procedure {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::ReferenceRecording", s); }

std::optional<qint64> fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return std::nullopt;
}
} // namespace

std::optional<qint64> storeReferenceRecording(const store::Connection &db, const Campaign &campaign, int position, int runIndex,
                                              const SignalRun &run, const TimeSeries &series, store::SourceKind kind,
                                              const QJsonObject &origin, QString *error)
{
    const auto step = campaign.step(position);
    if (!step)
        return fail(error, tr("no step %1 in campaign %2").arg(position).arg(campaign.session().id));
    if (series.size() < 2 || series.t.size() != series.y.size())
        return fail(error, tr("the reference record holds %1 samples").arg(series.size()));
    for (std::size_t i = 1; i < series.size(); ++i)
        if (!(series.t[i] > series.t[i - 1]))
            return fail(error, tr("the reference record's time does not increase at sample %1").arg(i + 1));
    const int axis = std::clamp(run.axis, 0, 2);
    store::Recording r;
    r.unitId = campaign.session().unitId;
    r.sessionId = campaign.session().id;
    r.stepId = step->id;
    r.sourceKind = kind;
    QJsonObject source = origin;
    source.insert(QStringLiteral("reference_for"), QJsonObject{{QStringLiteral("run"), runIndex}, {QStringLiteral("name"), run.name}});
    r.source = source;
    r.sampleRate = double(series.size() - 1) / (series.t.back() - series.t.front());
    r.channels = store::Recording::channelsFor(valueChannelBit(axis));
    r.notes = tr("reference accelerometer, run '%1'").arg(run.name);
    SampleBlock b;
    b.t = series.t;
    b.acc[std::size_t(axis)] = series.y;
    b.counter.resize(series.size());
    for (std::size_t i = 0; i < b.counter.size(); ++i)
        b.counter[i] = i;
    return store::RecordingWriter::storeWhole(db, r, b, error);
}

std::optional<TimeSeries> readReferenceRecording(const store::Connection &db, qint64 recordingId, int axis, QString *error)
{
    const int k = std::clamp(axis, 0, 2);
    auto b = store::readRecording(db, recordingId, error, nullptr, valueChannelBit(k) | kTimeChannel);
    if (!b)
        return std::nullopt;
    return TimeSeries{std::move(b->t), std::move(b->acc[std::size_t(k)])};
}

} // namespace imulab::procedure
