#include "allan/AllanJob.h"

#include "analysis/allan/PhaseData.h"
#include "io/TextTable.h"
#include "store/Database.h"
#include "store/RecordingReader.h"

#include <QFileInfo>
#include <QMetaObject>

#include <cmath>

namespace imulab::ui {

QVector<AllanCurve> computeAllanCurves(const AllanJob::Request &request,
                                       const std::function<bool(double, const QString &)> &progress, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return QVector<AllanCurve>{};
    };
    // The channels by name and τ0, from a CSV file or from the lab database.
    std::vector<std::pair<QString, std::vector<double>>> columns;
    double tau0 = 0;
    const QString source = request.databasePath.isEmpty() ? request.path
                                                          : QObject::tr("recording %1").arg(request.recordingId);
    if (!request.databasePath.isEmpty()) {
        store::OpenOptions oo;
        oo.create = false;
        oo.migrate = false;
        oo.recover = false;
        oo.readOnly = true; // it only reads, and so works on a read-only lab database too
        QString openError;
        auto connection = store::Connection::open(request.databasePath, oo, &openError);
        if (!connection)
            return fail(openError);
        ChannelMask want = kTimeChannel;
        std::vector<int> wanted;
        for (const QString &name : request.columns) {
            const int c = valueChannelIndex(name.toLatin1().constData());
            if (c < 0 || c > 5)
                return fail(QObject::tr("%1: unknown channel %2").arg(source, name));
            wanted.push_back(c);
            want |= valueChannelBit(c);
        }
        // Only the channels asked for, each read straight into the array the analysis keeps.
        auto block = store::RecordingReader(connection->db()).read(request.recordingId, request.t0, request.t1, &openError, want);
        if (!block)
            return fail(openError);
        if (block->size() < 16)
            return fail(QObject::tr("%1: too few samples for an Allan deviation").arg(source));
        tau0 = (block->t.back() - block->t.front()) / double(block->size() - 1);
        for (std::size_t i = 0; i < wanted.size(); ++i)
            columns.emplace_back(request.columns[int(i)], std::move(block->values(wanted[i])));
    } else {
        io::TextTableOptions options;
        options.keep = request.columns;
        QString readError;
        // The time column gives τ0; it is looked up separately so a file without one fails clearly.
        io::TextTableOptions probe;
        probe.maxRows = 2;
        const auto head = io::readTextTable(request.path, probe, &readError);
        if (!head)
            return fail(readError);
        const int timeAt = head->findAny({QStringLiteral("t"), QStringLiteral("time")});
        if (timeAt < 0)
            return fail(QObject::tr("%1 has no t or time column to tell the sample rate").arg(request.path));
        options.keep.prepend(head->columns[std::size_t(timeAt)].name);
        auto table = io::readTextTable(request.path, options, &readError);
        if (!table)
            return fail(readError);
        const auto &t = table->columns[0].values;
        if (t.size() < 16)
            return fail(QObject::tr("%1: too few samples for an Allan deviation").arg(request.path));
        tau0 = (t.back() - t.front()) / double(t.size() - 1);
        for (const QString &name : request.columns)
            columns.emplace_back(name, std::move(table->columns[std::size_t(table->find(name))].values));
    }
    if (!(tau0 > 0))
        return fail(QObject::tr("%1: the time column does not increase").arg(source));

    allan::AllanOptions o;
    o.grid = *allan::TauGrid::parse(QStringLiteral("20"), nullptr);
    QVector<AllanCurve> curves;
    const double channels = double(request.columns.size());
    for (int i = 0; i < request.columns.size(); ++i) {
        const QString name = request.columns[i];
        std::vector<double> y = std::move(columns[std::size_t(i)].second);
        y.reserve(y.size() + 1);
        allan::rateToPhaseInPlace(y, tau0);
        bool stop = false;
        const auto result = allan::analyzePhase(y, tau0, o, [&](double f) {
            stop = progress && !progress((i + f) / channels, name);
            return !stop;
        });
        if (result.cancelled || stop)
            return {};
        if (!result.error.isEmpty())
            return fail(QStringLiteral("%1: %2: %3").arg(source, name, result.error));
        AllanCurve c;
        c.channel = name;
        c.label = request.label.isEmpty() ? name : QStringLiteral("%1 · %2").arg(name, request.label);
        c.quantity = allan::quantityForColumn(name);
        c.rows = result.rows;
        c.fit = allan::fitNoiseModel(c.rows);
        c.region = allan::biasInstabilityRegion(c.rows, request.c);
        curves.push_back(std::move(c));
    }
    return curves;
}

AllanJob::AllanJob(QObject *parent) : QObject(parent) { qRegisterMetaType<QVector<AllanCurve>>(); }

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
        const auto curves = computeAllanCurves(
            request,
            [this, cancelFlag](double f, const QString &channel) {
                QMetaObject::invokeMethod(this, [this, f, channel] { Q_EMIT progress(int(std::lround(100 * f)), channel); },
                                          Qt::QueuedConnection);
                return !*cancelFlag;
            },
            &error);
        QMetaObject::invokeMethod(
            this,
            [this, curves, error, cancelFlag] {
                m_busy = false;
                if (*cancelFlag)
                    Q_EMIT cancelled();
                else if (!error.isEmpty())
                    Q_EMIT failed(error);
                else
                    Q_EMIT finished(curves);
            },
            Qt::QueuedConnection);
    }));
    m_thread->start();
    return true;
}

} // namespace imulab::ui
