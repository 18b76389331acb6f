// The recording writer and reader on real files: bit-exact round trips, range reads, the min/max
// overview against brute force, reading while writing, counters, locking, crash recovery, and waiting
// for other writers' locks.
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace imulab;
using namespace imulab::store;

namespace {

bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool sameBits(const SampleBlock &a, const SampleBlock &b)
{
    bool same = sameBits(a.t, b.t) && sameBits(a.temp, b.temp) && a.counter == b.counter;
    for (int i = 0; i < 3; ++i)
        same = same && sameBits(a.acc[i], b.acc[i]) && sameBits(a.gyro[i], b.gyro[i]);
    return same;
}

SampleBlock slice(const SampleBlock &b, double t0, double t1)
{
    SampleBlock out;
    for (std::size_t i = 0; i < b.size(); ++i) {
        if (b.t[i] < t0 || b.t[i] > t1)
            continue;
        out.t.push_back(b.t[i]);
        out.counter.push_back(b.counter[i]);
        for (int c = 0; c < 3; ++c) {
            out.acc[c].push_back(b.acc[c][i]);
            out.gyro[c].push_back(b.gyro[c][i]);
        }
        if (b.hasTemperature())
            out.temp.push_back(b.temp[i]);
    }
    return out;
}

} // namespace

class TestRecordingWriter : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<Connection> m_c;
    qint64 m_unit = 0;

    qint64 newRecording(double rate, bool temp)
    {
        Recording r;
        r.unitId = m_unit;
        r.sampleRate = rate;
        r.hasTemperature = temp;
        QString error;
        if (!RecordingRepository(m_c->db(), QStringLiteral("t")).create(r, &error))
            qFatal("%s", qPrintable(error));
        return r.id;
    }

    /// Records `seconds` of the virtual IMU in 20 ms blocks and returns everything handed over.
    SampleBlock record(qint64 id, const QString &preset, double rate, double seconds, double dropProbability = 0)
    {
        auto model = *sim::preset(preset);
        model.sampleRate = rate;
        model.dropProbability = dropProbability;
        sim::VirtualImu imu(model, sim::Environment::torino(), 3);
        WriterOptions o;
        o.durable = false;
        RecordingWriter w(m_path, id, o);
        QString error;
        if (!w.start(&error))
            qFatal("%s", qPrintable(error));
        SampleBlock all;
        const auto periods = static_cast<std::size_t>(std::lround(rate * seconds));
        const auto block = std::max<std::size_t>(1, static_cast<std::size_t>(rate / 50));
        for (std::size_t done = 0; done < periods; done += block) {
            SampleBlock b = imu.generate(std::min(block, periods - done));
            all.append(b);
            w.append(std::move(b));
        }
        if (!w.finish(&error))
            qFatal("%s", qPrintable(error));
        return all;
    }

private Q_SLOTS:
    void init()
    {
        m_path = m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction()));
        QString error;
        m_c = Connection::open(m_path, {}, &error);
        QVERIFY2(m_c, qPrintable(error));
        m_unit = UnitRepository(m_c->db(), QStringLiteral("t")).findOrAdd(QStringLiteral("W-1"), &error)->id;
    }
    void cleanup() { m_c.reset(); }

    void samplesReadBackExactToTheBitWithTemperature()
    {
        const qint64 id = newRecording(200, true);
        const SampleBlock written = record(id, QStringLiteral("consumer"), 200, 10.3);
        QString error;
        const auto back = RecordingReader(m_c->db()).readAll(id, &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->hasTemperature());
        QVERIFY(sameBits(*back, written));
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->status, RecordingStatus::Complete);
        QCOMPARE(r->sampleCount, qint64(written.size()));
        QCOMPARE(r->chunkCount, qint64(11)); // 1 s chunks; the last holds the 0.3 s left
        QCOMPARE(*r->tFirst, written.t.front());
        QCOMPARE(*r->tLast, written.t.back());
        QCOMPARE(r->contentHash.size(), 64);
        QVERIFY2(RecordingReader(m_c->db()).verify(id, &error), qPrintable(error));
    }

    void chunksAreLittleEndianChannelArraysOfAboutOneSecond()
    {
        const qint64 id = newRecording(100, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 3);
        Statement q(m_c->db(), QStringLiteral("SELECT n, data FROM chunks WHERE recording_id = ? ORDER BY seq"));
        QVERIFY(q.exec({id}) && q.next());
        QCOMPARE(q.value(0).toInt(), 100);
        const QByteArray data = q.value(1).toByteArray();
        QCOMPARE(data.size(), 100 * 8 * 8);
        // acc_z of sample 5: the fourth array; bytes least significant first.
        quint64 bits = 0;
        for (int k = 7; k >= 0; --k)
            bits = (bits << 8) | static_cast<unsigned char>(data[3 * 800 + 5 * 8 + k]);
        double v;
        std::memcpy(&v, &bits, 8);
        QCOMPARE(v, written.acc[2][5]);
    }

    void aTimeRangeReturnsExactlyItsSamples()
    {
        const qint64 id = newRecording(100, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 20);
        QString error;
        for (auto [a, b] : {std::pair{3.255, 7.5}, std::pair{0.0, 0.0}, std::pair{19.0, 100.0}, std::pair{-5.0, 0.5},
                            std::pair{30.0, 40.0}}) {
            const auto part = RecordingReader(m_c->db()).read(id, a, b, &error);
            QVERIFY2(part, qPrintable(error));
            QVERIFY2(sameBits(*part, slice(written, a, b)), qPrintable(QStringLiteral("[%1, %2]").arg(a).arg(b)));
        }
    }

    void aFineOverviewIsExactMinMaxPerBucket()
    {
        const qint64 id = newRecording(100, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 30);
        QString error;
        const double t0 = written.t.front(), t1 = written.t.back() + 0.01;
        const auto o = RecordingReader(m_c->db()).overview(id, t0, t1, 50, &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->level, -1); // 0.6 s buckets: from the samples
        const double w = (t1 - t0) / 50;
        qint64 total = 0;
        for (int b = 0; b < 50; ++b) {
            const SampleBlock s = slice(written, t0 + b * w, t0 + (b + 1) * w - 1e-12);
            total += o->count[b];
            QCOMPARE(o->count[b], qint64(s.size()));
            QCOMPARE(o->minAt(2, b), *std::min_element(s.acc[2].begin(), s.acc[2].end()));
            QCOMPARE(o->maxAt(4, b), *std::max_element(s.gyro[1].begin(), s.gyro[1].end()));
        }
        QCOMPARE(total, qint64(written.size()));
    }

    void aCoarseOverviewComesFromThePyramidWithinAnEighthOfABucket()
    {
        // 40 min at 10 Hz: 2400 chunks, so 12 buckets of 200 s use the 16-chunk level.
        const qint64 id = newRecording(10, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 10, 2400);
        const double t0 = written.t.front(), t1 = written.t.back();
        QString error;
        const auto o = RecordingReader(m_c->db()).overview(id, t0, t1, 12, &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->level, 1);
        const double w = (t1 - t0) / 12;
        qint64 total = 0;
        for (int b = 0; b < 12; ++b) {
            total += o->count[b];
            for (int c = 0; c < 6; ++c) {
                const auto &channel = c < 3 ? written.acc[c] : written.gyro[c - 3];
                auto extreme = [&](double a, double z) {
                    double lo = INFINITY, hi = -INFINITY;
                    for (std::size_t i = 0; i < written.size(); ++i)
                        if (written.t[i] >= a && written.t[i] <= z) {
                            lo = std::min(lo, channel[i]);
                            hi = std::max(hi, channel[i]);
                        }
                    return std::pair{lo, hi};
                };
                const auto wide = extreme(t0 + b * w - w / 8, t0 + (b + 1) * w + w / 8);
                const auto narrow = extreme(t0 + b * w + w / 8, t0 + (b + 1) * w - w / 8);
                QVERIFY(o->minAt(c, b) >= wide.first && o->minAt(c, b) <= narrow.first);
                QVERIFY(o->maxAt(c, b) <= wide.second && o->maxAt(c, b) >= narrow.second);
            }
        }
        QCOMPARE(total, qint64(written.size()));
        const double globalMin = *std::min_element(written.acc[0].begin(), written.acc[0].end());
        double overviewMin = INFINITY;
        for (int b = 0; b < 12; ++b)
            overviewMin = std::min(overviewMin, o->minAt(0, b));
        QCOMPARE(overviewMin, globalMin);
    }

    void readersSeeCommittedChunksWhileTheWriterWrites()
    {
        const qint64 id = newRecording(500, false);
        auto model = *sim::preset(QStringLiteral("paper"));
        model.sampleRate = 500;
        sim::VirtualImu imu(model, sim::Environment::torino(), 5);
        RecordingWriter w(m_path, id, {});
        QString error;
        QVERIFY2(w.start(&error), qPrintable(error));
        SampleBlock all = imu.generate(500 * 37 / 10);
        QVERIFY(w.append(all));
        QTRY_VERIFY(w.samplesCommitted() >= 1500); // three full chunks; the rest waits for more
        // A reader on this thread's own connection, while the writer thread still holds the recording.
        const auto live = RecordingReader(m_c->db()).readAll(id, &error);
        QVERIFY2(live, qPrintable(error));
        QVERIFY(live->size() >= 1500);
        QVERIFY(sameBits(*live, slice(all, all.t.front(), live->t.back())));
        const auto o = RecordingReader(m_c->db()).overview(id, 0, 4, 4, &error);
        QVERIFY(o);
        QCOMPARE(o->count[0] + o->count[1] + o->count[2] + o->count[3], qint64(live->size()));
        QCOMPARE(RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id)->status, RecordingStatus::Recording);
        // Someone opening the database meanwhile must not take the live recording for a crashed one.
        OpenReport report;
        auto other = Connection::open(m_path, {}, &error, &report);
        QVERIFY(other);
        QVERIFY(report.recovered.empty());
        QVERIFY(w.finish(&error));
        QCOMPARE(RecordingReader(m_c->db()).readAll(id, &error)->size(), all.size());
    }

    void missingSamplesAndGapsAreCountedFromTheDeviceCounter()
    {
        const qint64 id = newRecording(100, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 60, 0.01);
        qint64 missing = 0, gaps = 0;
        for (std::size_t i = 1; i < written.size(); ++i)
            if (written.counter[i] != written.counter[i - 1] + 1) {
                missing += static_cast<qint64>(written.counter[i] - written.counter[i - 1] - 1);
                ++gaps;
            }
        QVERIFY(missing > 0);
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->counters.missingSamples, missing);
        QCOMPARE(r->counters.gaps, gaps);
        QCOMPARE(r->counters.frames, quint64(written.size()));
    }

    void aSecondWriterForTheSameRecordingIsRefused()
    {
        const qint64 id = newRecording(100, false);
        RecordingWriter first(m_path, id, {});
        RecordingWriter second(m_path, id, {});
        QString error;
        QVERIFY(first.start(&error));
        QVERIFY(!second.start(&error));
        QVERIFY2(error.contains(QLatin1String("already being written")), qPrintable(error));
        QVERIFY(first.finish(&error));
        RecordingWriter third(m_path, id, {});
        QVERIFY(!third.start(&error)); // closed recordings take no more samples
        QVERIFY2(error.contains(QLatin1String("complete")), qPrintable(error));
    }

    void aRecordingLeftOpenWithoutAWriterIsRecoveredAsInterrupted()
    {
        const qint64 id = newRecording(100, false);
        // Chunks committed by a writer that then vanished: write some, and put the status back.
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 5);
        Statement reopen(m_c->db(), QStringLiteral("UPDATE recordings SET status = 'recording', content_hash = NULL WHERE id = ?"));
        QVERIFY(reopen.exec({id}));
        m_c.reset();
        QString error;
        OpenReport report;
        m_c = Connection::open(m_path, {}, &error, &report);
        QVERIFY2(m_c, qPrintable(error));
        QCOMPARE(report.recovered, std::vector<qint64>{id});
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->status, RecordingStatus::Interrupted);
        QCOMPARE(r->sampleCount, qint64(written.size()));
        QVERIFY(!r->contentHash.isEmpty());
        QVERIFY(!r->error.isEmpty());
        QVERIFY(RecordingReader(m_c->db()).verify(id, &error));
        QVERIFY(sameBits(*RecordingReader(m_c->db()).readAll(id, &error), written));
    }

    void aNewRecordingIsNotTakenForACrashedOneBeforeItsWriterStarts()
    {
        // Between creating the row and starting its writer (a serial device first measures its rate),
        // another recorder opening the lab must not recover the recording as a dead writer's.
        const qint64 id = newRecording(100, false);
        QString error;
        OpenReport report;
        auto other = Connection::open(m_path, {}, &error, &report);
        QVERIFY2(other, qPrintable(error));
        QVERIFY(report.recovered.empty());
        QCOMPARE(RecordingRepository(other->db(), QStringLiteral("t")).byId(id)->status, RecordingStatus::Recording);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 2);
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->status, RecordingStatus::Complete);
        QCOMPARE(r->sampleCount, qint64(written.size()));

        // One closed without ever getting a writer lets go of its lock.
        const qint64 abandoned = newRecording(100, false);
        QVERIFY(QFile::exists(recordingLockPath(m_path, abandoned)));
        QVERIFY(RecordingRepository(m_c->db(), QStringLiteral("t"))
                    .seal(abandoned, RecordingStatus::Interrupted, QStringLiteral("no device"), QStringLiteral("interrupt"), &error));
        QVERIFY(!QFile::exists(recordingLockPath(m_path, abandoned)));
    }

    void anotherWritersLockHeldPastTheBusyTimeoutIsWaitedFor()
    {
        const qint64 id = newRecording(100, false);
        auto model = *sim::preset(QStringLiteral("paper"));
        model.sampleRate = 100;
        sim::VirtualImu imu(model, sim::Environment::torino(), 6);
        WriterOptions o;
        o.durable = false;
        RecordingWriter w(m_path, id, o);
        QString error;
        QVERIFY2(w.start(&error), qPrintable(error));
        SampleBlock all = imu.generate(100);
        QVERIFY(w.append(all));
        QTRY_COMPARE(w.samplesCommitted(), qint64(100));
        {
            // Another writer (a long import, say) holds the write lock for several busy timeouts.
            Transaction other(m_c->db());
            QVERIFY(other.active());
            Unit importing;
            importing.serial = QStringLiteral("IMPORTED-1");
            QVERIFY(UnitRepository(m_c->db(), QStringLiteral("t")).add(importing, &error));
            const SampleBlock more = imu.generate(300);
            all.append(more);
            QVERIFY(w.append(more));
            QTest::qWait(3 * kBusyTimeoutMs); // past SQLite's own wait, which the writer repeats
            QCOMPARE(w.samplesCommitted(), qint64(100)); // nothing gets past the lock ...
            QVERIFY2(!w.failed(), qPrintable(w.errorString())); // ... and the writer keeps waiting
        }
        QVERIFY2(w.finish(&error), qPrintable(error));
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->status, RecordingStatus::Complete);
        QCOMPARE(r->sampleCount, qint64(400));
        QVERIFY(sameBits(*RecordingReader(m_c->db()).readAll(id, &error), all));
    }

    void aLockHeldPastThePatienceStopsTheRecordingAndKeepsWhatWasCommitted()
    {
        const qint64 id = newRecording(100, false);
        auto model = *sim::preset(QStringLiteral("paper"));
        model.sampleRate = 100;
        sim::VirtualImu imu(model, sim::Environment::torino(), 7);
        WriterOptions o;
        o.durable = false;
        o.lockPatienceSeconds = 0; // give up after one busy timeout
        RecordingWriter w(m_path, id, o);
        QString error;
        QVERIFY2(w.start(&error), qPrintable(error));
        const SampleBlock committed = imu.generate(200);
        QVERIFY(w.append(committed));
        QTRY_COMPARE(w.samplesCommitted(), qint64(200));
        {
            Transaction other(m_c->db());
            QVERIFY(other.active());
            Unit importing;
            importing.serial = QStringLiteral("IMPORTED-1");
            QVERIFY(UnitRepository(m_c->db(), QStringLiteral("t")).add(importing, &error));
            QVERIFY(w.append(imu.generate(100)));
            QTRY_VERIFY_WITH_TIMEOUT(w.failed(), 5 * kBusyTimeoutMs);
        }
        QVERIFY(!w.finish(&error));
        QVERIFY2(error.contains(QLatin1String("stayed locked by another writer")), qPrintable(error));
        QVERIFY2(error.contains(QLatin1String("200 samples already stored are kept")), qPrintable(error));
        // Closed once the lock was free, with what it had.
        const auto r = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id);
        QCOMPARE(r->status, RecordingStatus::Interrupted);
        QCOMPARE(r->sampleCount, qint64(200));
        QVERIFY(RecordingReader(m_c->db()).verify(id, &error));
        QVERIFY(sameBits(*RecordingReader(m_c->db()).readAll(id, &error), committed));
    }

    void aCommandReadsAClosedRecordingByDatabaseAndId()
    {
        const qint64 id = newRecording(100, false);
        const SampleBlock written = record(id, QStringLiteral("paper"), 100, 4);
        QString error;
        double rate = 0;
        const auto back = readRecording(m_path, id, &error, &rate);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(sameBits(*back, written));
        QCOMPARE(rate, 100.0);
        // Opening the file would recover a recording no writer holds, so this one gets a live writer.
        const qint64 open = newRecording(100, false);
        RecordingWriter live(m_path, open, {});
        QVERIFY(live.start(&error));
        QVERIFY(!readRecording(m_path, open, &error));
        QVERIFY2(error.contains(QLatin1String("still being written")), qPrintable(error));
        QVERIFY(live.finish(&error));
        QVERIFY(!readRecording(m_path, 999, &error));
        QVERIFY2(error.contains(QLatin1String("no recording with id 999")), qPrintable(error));
    }

    void aProducerFasterThanTheDiskWaitsInsteadOfQueueingTheRecording()
    {
        const qint64 id = newRecording(2000, false);
        WriterOptions o;
        o.durable = false;
        o.maxQueuedSeconds = 1;
        RecordingWriter w(m_path, id, o);
        QString error;
        QVERIFY(w.start(&error));
        auto model = *sim::preset(QStringLiteral("paper"));
        model.sampleRate = 2000;
        sim::VirtualImu imu(model, sim::Environment::torino(), 8);
        const SampleBlock block = imu.generate(40);
        // Queued (≤ 1 s + a block), taken by the writer (the same again), pending (< a chunk).
        const qint64 bound = 2 * (2000 + 40) + 2000;
        qint64 worst = 0;
        for (int i = 0; i < 3000; ++i) { // 60 s of data, handed over as fast as the loop goes
            QVERIFY(w.append(block));
            worst = std::max(worst, w.samplesAppended() - w.samplesCommitted());
        }
        QVERIFY2(worst <= bound, qPrintable(QStringLiteral("%1 samples were waiting").arg(worst)));
        QVERIFY(w.finish(&error));
        QCOMPARE(RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id)->sampleCount, qint64(3000 * 40));
    }

    void aBlockWithoutAStoredChannelStopsTheWriterWithAReason()
    {
        const qint64 id = newRecording(100, true); // stores temperature
        auto model = *sim::preset(QStringLiteral("paper")); // has none
        model.temperature.enabled = false;
        sim::VirtualImu imu(model, sim::Environment::torino(), 1);
        RecordingWriter w(m_path, id, {});
        QString error;
        QVERIFY(w.start(&error));
        w.append(imu.generate(10));
        QVERIFY(!w.finish(&error));
        QVERIFY2(error.contains(QLatin1String("temp")), qPrintable(error));
        QCOMPARE(RecordingRepository(m_c->db(), QStringLiteral("t")).byId(id)->status, RecordingStatus::Interrupted);
    }

    void storesOnlyTheRecordingsChannels()
    {
        // An accelerometer-only unit: its recording keeps t, acc_x … acc_z and the counter, and a
        // decoder's NaN-filled rate channels are not stored.
        Recording r;
        r.unitId = m_unit;
        r.sampleRate = 100;
        r.channels = Recording::channelsFor(kAccChannels);
        QString error;
        QVERIFY(RecordingRepository(m_c->db(), QStringLiteral("t")).create(r, &error));
        auto model = *sim::preset(QStringLiteral("consumer")); // six channels and temperature
        sim::VirtualImu imu(model, sim::Environment::torino(), 1);
        const SampleBlock block = imu.generate(250);
        RecordingWriter w(m_path, r.id, {});
        QVERIFY(w.start(&error));
        QVERIFY(w.append(block));
        QVERIFY2(w.finish(&error), qPrintable(error));
        const auto stored = RecordingRepository(m_c->db(), QStringLiteral("t")).byId(r.id);
        QCOMPARE(stored->channelList(), QStringLiteral("acc_x, acc_y, acc_z"));
        QVERIFY(!stored->hasTemperature);
        Statement sizes(m_c->db(), QStringLiteral("SELECT sum(length(data)), sum(n) FROM chunks WHERE recording_id = ?"));
        QVERIFY(sizes.exec({r.id}) && sizes.next());
        QCOMPARE(sizes.value(0).toLongLong(), sizes.value(1).toLongLong() * 8 * 5); // t, 3 values, counter
        const auto back = RecordingReader(m_c->db()).readAll(r.id, &error);
        QVERIFY(back);
        QCOMPARE(back->size(), std::size_t(250));
        QVERIFY(back->acc[0] == block.acc[0] && back->acc[2] == block.acc[2] && back->t == block.t);
        QVERIFY(back->gyro[0].empty() && back->temp.empty());
        const auto o = RecordingReader(m_c->db()).overview(r.id, block.t.front(), block.t.back(), 10, &error);
        QVERIFY(o && o->present == kAccChannels);
        QVERIFY(std::isfinite(o->minAt(2, 0)) && std::isnan(o->minAt(3, 0)));
        // A recording needs a motion channel.
        Recording none;
        none.unitId = m_unit;
        none.sampleRate = 100;
        none.channels = Recording::channelsFor(kTemperatureChannel);
        QVERIFY(!RecordingRepository(m_c->db(), QStringLiteral("t")).create(none, &error));
    }

    void readsOnlyTheChannelsAskedFor()
    {
        const qint64 id = newRecording(100, false);
        auto model = *sim::preset(QStringLiteral("paper"));
        sim::VirtualImu imu(model, sim::Environment::torino(), 3);
        const SampleBlock block = imu.generate(1234);
        RecordingWriter w(m_path, id, {});
        QString error;
        QVERIFY(w.start(&error));
        QVERIFY(w.append(block));
        QVERIFY(w.finish(&error));
        const auto two = RecordingReader(m_c->db()).readAll(id, &error, valueChannelBit(1) | valueChannelBit(5));
        QVERIFY(two);
        QVERIFY(two->acc[1] == block.acc[1] && two->gyro[2] == block.gyro[2]);
        QVERIFY(two->t.empty() && two->counter.empty() && two->acc[0].empty() && two->gyro[0].empty());
        QVERIFY(two->acc[1].capacity() >= block.size() + 1); // room for the phase, no copy to make it
        // A span: the same samples as the whole read, cut by time.
        const auto all = RecordingReader(m_c->db()).readAll(id, &error);
        const double t0 = block.t[100], t1 = block.t[1100];
        const auto span = RecordingReader(m_c->db()).read(id, t0, t1, &error, kTimeChannel | valueChannelBit(0));
        QVERIFY(span && span->size() == 1001 && span->t.front() == t0 && span->t.back() == t1);
        QVERIFY(std::equal(span->acc[0].begin(), span->acc[0].end(), all->acc[0].begin() + 100));
    }
};

QTEST_GUILESS_MAIN(TestRecordingWriter)
#include "tst_recordingwriter.moc"
