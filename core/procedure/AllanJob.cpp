#include "procedure/AllanJob.h"

#include "analysis/allan/ChannelAnalysis.h"
#include "analysis/allan/TimeBase.h"
#include "text/TextTable.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"

#include <QDateTime>
#include <QMetaObject>

#include <cmath>

namespace imulab::procedure {

std::optional<AllanCurves> computeAllanCurves(const AllanJob::Request &request,
                                              const std::function<bool(double, const QString &)> &progress, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<AllanCurves> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    // The channels by name, and the runs of evenly spaced samples τ0 and the gap check come from.
    std::vector<std::pair<QString, std::vector<double>>> columns;
    std::vector<allan::TimeRun> runs;
    double nominalPeriod = 0;
    AllanCurves out;
    QStringList names;
    for (qint64 id : request.joined)
        names << QString::number(id);
    names << QString::number(request.recordingId);
    const QString source = !request.databasePath.isEmpty() ? (request.joined.empty() ? QObject::tr("recording %1").arg(request.recordingId)
                                                                                      : QObject::tr("recordings %1 joined").arg(names.join(QLatin1String(" + "))))
                                                           : request.path;
    if (!request.databasePath.isEmpty()) {
        ChannelMask want = 0;
        std::vector<int> wanted;
        for (const QString &name : request.columns) {
            const int c = valueChannelIndex(name.toLatin1().constData());
            if (c < 0 || c > 5)
                return fail(QObject::tr("%1: unknown channel %2").arg(source, name));
            wanted.push_back(c);
            want |= valueChannelBit(c);
        }
        // Only the channels asked for, each read straight into the array the analysis keeps; the
        // time base from the chunks' spans. Read-only, so it works on a read-only lab database too.
        // Joined recordings follow one another on the wall clock: each one's times are moved to
        // where it started, so the time-base check sees (and counts) the gap between them.
        std::vector<qint64> ids = request.joined;
        ids.push_back(request.recordingId);
        std::vector<SampleBlock> blocks;
        QString openError;
        const auto connection = store::openForReading(request.databasePath, &openError);
        if (!connection)
            return fail(openError);
        QDateTime lastEnd;
        double previousEnd = 0;
        for (std::size_t k = 0; k < ids.size(); ++k) {
            const bool last = k + 1 == ids.size();
            QString readError;
            double rate = 0;
            std::vector<store::ReadSpan> spans;
            auto block = store::readRecording(*connection, ids[k], &readError, &rate, want, &spans,
                                              last ? request.t0 : -std::numeric_limits<double>::infinity(),
                                              last ? request.t1 : std::numeric_limits<double>::infinity());
            if (!block)
                return fail(readError);
            nominalPeriod = rate > 0 ? 1.0 / rate : 0.0;
            double shift = 0;
            if (ids.size() > 1) {
                // Each joined recording follows the one before by the wall-clock time between them
                // (none for one made faster than real time, whose times end when it was stored).
                const auto info = store::RecordingRepository(*connection, store::defaultActor()).byId(ids[k], &readError);
                if (!info)
                    return fail(readError);
                const QDateTime started = QDateTime::fromString(info->startedAt, Qt::ISODateWithMs);
                if (k > 0 && !spans.empty()) {
                    const double gap = std::max(0.0, double(lastEnd.msecsTo(started)) / 1e3);
                    shift = previousEnd + nominalPeriod + gap - spans.front().t0;
                    out.joinGaps.push_back(gap);
                }
                lastEnd = QDateTime::fromString(info->endedAt, Qt::ISODateWithMs);
                if (!spans.empty())
                    previousEnd = spans.back().t1 + shift;
                out.recordings.push_back(ids[k]);
            }
            for (const auto &s : spans)
                runs.push_back({s.t0 + shift, s.t1 + shift, s.n});
            blocks.push_back(std::move(*block));
        }
        if (wanted.empty())
            return fail(QObject::tr("%1: too few samples for an Allan deviation").arg(source));
        for (std::size_t i = 0; i < wanted.size(); ++i) {
            std::vector<double> values = std::move(blocks.front().values(wanted[i]));
            if (blocks.size() > 1) {
                std::size_t total = 0;
                for (const auto &b : blocks)
                    total += b.values(wanted[i]).size();
                values.reserve(total + 1);
                for (std::size_t k = 1; k < blocks.size(); ++k)
                    values.insert(values.end(), blocks[k].values(wanted[i]).begin(), blocks[k].values(wanted[i]).end());
            }
            if (values.size() < 16)
                return fail(QObject::tr("%1: too few samples for an Allan deviation").arg(source));
            columns.emplace_back(request.columns[int(i)], std::move(values));
        }
    } else {
        QString readError;
        // The time column gives τ0; it is looked up separately so a file without one fails clearly.
        text::TextTableOptions probe;
        probe.maxRows = 2;
        const auto head = text::readTextTable(request.path, probe, &readError);
        if (!head)
            return fail(readError);
        const int timeAt = head->findAny({QStringLiteral("t"), QStringLiteral("time")});
        if (timeAt < 0)
            return fail(QObject::tr("%1 has no t or time column to tell the sample rate").arg(request.path));
        text::TextTableOptions options;
        options.keep = request.columns;
        options.keep.prepend(head->columns[std::size_t(timeAt)].name);
        auto table = text::readTextTable(request.path, options, &readError);
        if (!table)
            return fail(readError);
        const auto &t = table->columns[0].values;
        if (t.size() < 16)
            return fail(QObject::tr("%1: too few samples for an Allan deviation").arg(request.path));
        runs = allan::runsOfTimes(t);
        for (const QString &name : request.columns)
            columns.emplace_back(name, std::move(table->columns[std::size_t(table->find(name))].values));
    }
    QString why;
    const auto base = allan::timeBase(runs, nominalPeriod, &why);
    if (!base)
        return fail(QStringLiteral("%1: %2").arg(source, why));

    out.tau0 = base->tau0;
    out.gaps = base->gaps;
    out.warning = allan::gapWarning(source, *base);
    allan::ChannelSettings settings;
    settings.analysis.grid = *allan::TauGrid::parse(QStringLiteral("20"), nullptr);
    settings.c = request.c;
    const double channels = double(request.columns.size());
    for (int i = 0; i < request.columns.size(); ++i) {
        const QString name = request.columns[i];
        bool stop = false;
        QString channelError;
        auto result = allan::analyseChannel(source, name, std::move(columns[std::size_t(i)].second), base->tau0, settings,
                                            &channelError, [&](double f) {
                                                stop = progress && !progress((i + f) / channels, name);
                                                return !stop;
                                            });
        if (stop)
            return fail(QString()); // cancelled: no result and no error
        if (!result)
            return fail(channelError);
        allan::AllanCurve c;
        c.channel = name;
        c.label = request.label.isEmpty() ? name : QStringLiteral("%1 · %2").arg(name, request.label);
        c.quantity = result->quantity;
        c.rows = std::move(result->curve);
        c.fit = std::move(result->fit);
        c.region = result->region;
        out.curves.push_back(std::move(c));
    }
    return out;
}

AllanJob::AllanJob(QObject *parent) : QObject(parent) { qRegisterMetaType<AllanCurves>(); }

AllanJob::~AllanJob()
{
    cancel();
    if (m_thread)
        m_thread->wait();
}

void AllanJob::cancel()
{
    if (m_cancel)
        *m_cancel = true;
}

bool AllanJob::start(const Request &request)
{
    if (m_busy)
        return false;
    if (m_thread)
        m_thread->wait(); // the previous worker has delivered its result and is about to exit
    m_busy = true;
    auto cancelFlag = std::make_shared<std::atomic<bool>>(false);
    m_cancel = cancelFlag;
    m_thread.reset(QThread::create([this, request, cancelFlag] {
        QString error;
        auto result = computeAllanCurves(
            request,
            [this, cancelFlag](double f, const QString &channel) {
                QMetaObject::invokeMethod(this, [this, f, channel] { Q_EMIT progress(int(std::lround(100 * f)), channel); },
                                          Qt::QueuedConnection);
                return !*cancelFlag;
            },
            &error);
        QMetaObject::invokeMethod(
            this,
            [this, result = std::move(result), error, cancelFlag] {
                m_busy = false;
                if (*cancelFlag)
                    Q_EMIT cancelled();
                else if (!result)
                    Q_EMIT failed(error);
                else
                    Q_EMIT finished(*result);
            },
            Qt::QueuedConnection);
    }));
    m_thread->start();
    return true;
}

} // namespace imulab::procedure
