// A damaged lab file is never read as if good (issue 13): a flipped byte inside a stored chunk, or
// four pages overwritten in the middle of the file, make every read path — export, allan,
// calibrate, session export, db check, and the reader itself — refuse with the recording and the
// span, never a shorter or altered result with exit 0.
#include "TestSupport.h"
#include "core/store/SessionTestSupport.h"

#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/Sql.h"

#include <QTest>

using namespace imulab;
using namespace imulab::test;

class TestCorruption : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_lab;

    QString path(const QString &name) const { return m_dir.filePath(name); }

    /// The lab file's bytes and where chunk 100's samples sit in them (-1: not found exactly once).
    std::pair<QByteArray, qsizetype> labAndChunk100()
    {
        QByteArray blob;
        {
            QString error;
            store::OpenOptions o;
            o.create = false;
            auto c = store::Connection::open(m_lab, o, &error);
            store::Statement q(c->db(), QStringLiteral("SELECT data FROM chunks WHERE recording_id = 1 AND seq = 100"));
            if (!q.exec() || !q.next())
                return {};
            blob = q.value(0).toByteArray();
        }
        QFile f(m_lab);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        const QByteArray bytes = f.readAll();
        const QByteArray middle = blob.mid(blob.size() / 2, 64);
        const qsizetype at = bytes.indexOf(middle);
        return {bytes, at >= 0 && bytes.indexOf(middle, at + 1) < 0 ? at : -1};
    }
    /// A copy of the lab in which chunk 100's samples of channel `channel` (a value channel index)
    /// have one byte flipped; with `withoutColumnDigests`, every chunk first loses its per-column
    /// digests, as a chunk written before schema version 3 has none.
    QString columnFlippedCopy(const QString &name, int channel, bool withoutColumnDigests = false)
    {
        const QString copy = path(name);
        QFile::remove(copy);
        if (!QFile::copy(m_lab, copy))
            return {};
        QByteArray blob;
        qint64 n = 0;
        {
            QString error;
            store::OpenOptions o;
            o.create = false;
            auto c = store::Connection::open(copy, o, &error);
            if (!c)
                return {};
            store::Statement q(c->db(), QStringLiteral("SELECT data, n FROM chunks WHERE recording_id = 1 AND seq = 100"));
            if (!q.exec() || !q.next())
                return {};
            blob = q.value(0).toByteArray();
            n = q.value(1).toLongLong();
            if (withoutColumnDigests) {
                for (const char *sql : {"DROP TRIGGER chunks_immutable", "UPDATE chunks SET column_sha256 = NULL"}) {
                    store::Statement raw(c->db(), QLatin1String(sql));
                    if (!raw.exec())
                        return {};
                }
            }
        }
        // The layout: t, then the value channels (the six of a motion recording here), then the counters.
        const qsizetype column = 8 * n, start = column * (1 + channel);
        QFile f(copy);
        if (!f.open(QIODevice::ReadWrite))
            return {};
        QByteArray bytes = f.readAll();
        const QByteArray window = blob.mid(start, 64);
        const qsizetype at = bytes.indexOf(window);
        if (at < 0 || bytes.indexOf(window, at + 1) >= 0)
            return {};
        bytes[at + 3] = char(bytes[at + 3] ^ 0x10);
        f.seek(0);
        f.write(bytes);
        return copy;
    }

    /// A copy of the lab with one byte flipped in the middle of chunk 100's samples.
    QString flippedCopy()
    {
        auto [bytes, at] = labAndChunk100();
        if (at < 0)
            return {};
        bytes[at + 3] = char(bytes[at + 3] ^ 0x10);
        return writeFile(m_dir, QStringLiteral("flipped.sqlite"), bytes);
    }
    /// A copy with the four 64 KiB pages from the one holding chunk 100 overwritten, as a failing
    /// disk or a stray write does in the middle of a recording.
    QString overwrittenCopy()
    {
        auto [bytes, at] = labAndChunk100();
        const qsizetype page = 65536, first = at / page;
        if (at < 0 || (first + 4) * page > bytes.size())
            return {};
        std::fill(bytes.begin() + first * page, bytes.begin() + (first + 4) * page, char(0x5a));
        return writeFile(m_dir, QStringLiteral("overwritten.sqlite"), bytes);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_lab = path(QStringLiteral("lab.sqlite"));
        // Six positions of 36 s at 100 Hz with 2 s transitions: 22,600 samples in 226 chunks.
        const auto r = runCli({"simulate", "--preset", "paper", "--sequence", "+x:36s,-x:36s,+y:36s,-y:36s,+z:36s,-z:36s",
                               "--transition", "2s", "--unit", "C-1", "--db", m_lab});
        QCOMPARE(r.code, 0);
        QString error;
        QVERIFY2(putRecordingsInNewSession(m_lab, QStringLiteral("C-1"), &error), qPrintable(error));
        QCOMPARE(runCli({"export", "--recording", "1", "--db", m_lab, "-o", path(QStringLiteral("good.csv"))}).code, 0);
    }

    void everyReadPathRefusesADamagedFile_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::addColumn<QStringList>("args");
        const QList<QStringList> reads{
            {"export", "--recording", "1", "-o", "OUT"},
            {"allan", "--recording", "1", "-o", "OUT"},
            {"calibrate", "--recording", "1", "-o", "OUT"},
            {"export", "--session", "1", "-o", "OUT"},
            {"db", "check"},
        };
        for (const char *damage : {"flipped", "overwritten"})
            for (const auto &r : reads)
                QTest::addRow("%s: %s", damage, qPrintable(r.join(QLatin1Char(' ')))) << QString::fromLatin1(damage) << r;
    }
    void everyReadPathRefusesADamagedFile()
    {
        QFETCH(QString, damage);
        QFETCH(QStringList, args);
        const QString copy = damage == QLatin1String("flipped") ? flippedCopy() : overwrittenCopy();
        QVERIFY2(!copy.isEmpty(), "could not damage the copy");
        const QString out = path(QStringLiteral("out.") + damage);
        QFile::remove(out);
        args.replaceInStrings(QStringLiteral("OUT"), out);
        args << QStringLiteral("--db") << copy;
        const auto r = runCli(args);
        QVERIFY2(r.code == 1, qPrintable(QStringLiteral("exit %1: %2").arg(r.code).arg(r.err)));
        QVERIFY2(!QFileInfo::exists(out), "a result was written from damaged data");
        if (damage == QLatin1String("flipped") && args.first() != QLatin1String("db")) {
            // Named: which recording, which span.
            QVERIFY2(r.err.contains(QLatin1String("recording 1")) && r.err.contains(QLatin1String("100.000 s to 100.990 s")),
                     qPrintable(r.err));
        }
    }

    void theReaderRefusesEveryKindOfDamage()
    {
        for (const QString &copy : {flippedCopy(), overwrittenCopy()}) {
            QString error;
            store::OpenOptions o;
            o.create = o.migrate = o.recover = false;
            auto c = store::Connection::open(copy, o, &error);
            if (!c)
                continue; // refused at the door: as good as refusing the read
            const store::RecordingReader reader(c->db());
            QVERIFY(!reader.readAll(1, &error));
            QVERIFY2(error.contains(QLatin1String("recording 1")), qPrintable(error));
            error.clear();
            QVERIFY(!reader.forEachChunk(1, [](const SampleBlock &) { return true; }, &error));
            QVERIFY(!error.isEmpty());
            // A span that does not touch the damage still reads.
            error.clear();
            if (copy.endsWith(QLatin1String("flipped.sqlite"))) {
                const auto head = reader.read(1, 0, 50, &error);
                QVERIFY2(head, qPrintable(error));
                QCOMPARE(head->size(), std::size_t(5001));
            }
        }
    }

    void aDamagedChannelFailsEveryReadThatTakesIt()
    {
        // gyro_x of chunk 100 damaged: a read of the accelerometers takes none of its bytes and
        // reads exactly what was written; a read of gyro_x, the check and the CLI refuse.
        const QString copy = columnFlippedCopy(QStringLiteral("gyro.sqlite"), 3);
        QVERIFY2(!copy.isEmpty(), "could not damage the copy");
        QString error;
        store::OpenOptions o;
        o.create = o.migrate = o.recover = false;
        auto good = store::Connection::open(m_lab, o, &error);
        auto c = store::Connection::open(copy, o, &error);
        QVERIFY2(c && good, qPrintable(error));
        const store::RecordingReader reader(c->db());
        const auto acc = reader.readAll(1, &error, kAccChannels);
        QVERIFY2(acc, qPrintable(error));
        QCOMPARE(acc->acc, store::RecordingReader(good->db()).readAll(1, &error, kAccChannels)->acc);
        QVERIFY(!reader.readAll(1, &error, valueChannelBit(3)));
        QVERIFY2(error.contains(QLatin1String("100.000 s to 100.990 s")) && error.contains(QLatin1String("SHA-256")),
                 qPrintable(error));
        QVERIFY(!reader.read(1, 100.5, 101.5, &error, valueChannelBit(3))); // a range that cuts the chunk
        QVERIFY(!reader.verify(1, &error));
        QCOMPARE(runCli({"db", "check", "--db", copy}).code, 1);
        const auto r = runCli({"allan", "--recording", "1", "--columns", "gyro_x", "-o", path(QStringLiteral("gyro.csv")), "--db", copy});
        QCOMPARE(r.code, 1);
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("gyro.csv"))));
    }

    void aChunkWithoutColumnDigestsIsCheckedWhole()
    {
        // As a chunk written before schema version 3: a read of any channel checks the whole chunk,
        // so damage in the gyroscopes fails a read of the accelerometers too; undamaged, it reads as
        // the original does.
        const QString copy = columnFlippedCopy(QStringLiteral("old-gyro.sqlite"), 3, true);
        QVERIFY2(!copy.isEmpty(), "could not damage the copy");
        QString error;
        store::OpenOptions o;
        o.create = o.migrate = o.recover = false;
        auto c = store::Connection::open(copy, o, &error);
        QVERIFY2(c, qPrintable(error));
        QVERIFY(!store::RecordingReader(c->db()).readAll(1, &error, kAccChannels));
        QVERIFY2(error.contains(QLatin1String("100.000 s to 100.990 s")), qPrintable(error));

        const QString undamaged = path(QStringLiteral("old.sqlite"));
        QFile::remove(undamaged);
        QVERIFY(QFile::copy(m_lab, undamaged));
        {
            auto w = store::Connection::open(undamaged, {}, &error);
            QVERIFY2(w, qPrintable(error));
            for (const char *sql : {"DROP TRIGGER chunks_immutable", "UPDATE chunks SET column_sha256 = NULL"})
                QVERIFY(store::Statement(w->db(), QLatin1String(sql)).exec());
        }
        auto old = store::Connection::open(undamaged, o, &error);
        auto good = store::Connection::open(m_lab, o, &error);
        QVERIFY2(old && good, qPrintable(error));
        const auto a = store::RecordingReader(old->db()).readAll(1, &error);
        QVERIFY2(a, qPrintable(error));
        const auto b = store::RecordingReader(good->db()).readAll(1, &error);
        QCOMPARE(a->t, b->t);
        QCOMPARE(a->acc, b->acc);
        QCOMPARE(a->gyro, b->gyro);
        QCOMPARE(a->counter, b->counter);
    }

    void damagedColumnDigestsFailTheRead()
    {
        const QString copy = path(QStringLiteral("digests.sqlite"));
        QFile::remove(copy);
        QVERIFY(QFile::copy(m_lab, copy));
        QString error;
        {
            auto w = store::Connection::open(copy, {}, &error);
            QVERIFY2(w, qPrintable(error));
            for (const char *sql : {"DROP TRIGGER chunks_immutable",
                                    "UPDATE chunks SET column_sha256 = zeroblob(length(column_sha256)) WHERE seq = 100"})
                QVERIFY(store::Statement(w->db(), QLatin1String(sql)).exec());
        }
        store::OpenOptions o;
        o.create = o.migrate = o.recover = false;
        auto c = store::Connection::open(copy, o, &error);
        QVERIFY2(c, qPrintable(error));
        const store::RecordingReader reader(c->db());
        QVERIFY(!reader.readAll(1, &error, kAccChannels));
        QVERIFY2(error.contains(QLatin1String("chunk 100")), qPrintable(error));
        QVERIFY(!reader.verify(1, &error));
        QVERIFY2(error.contains(QLatin1String("column digests")), qPrintable(error));
    }

    void aMissingChunkIsNamedWithItsSpan()
    {
        const QString copy = path(QStringLiteral("missing.sqlite"));
        QFile::remove(copy);
        QVERIFY(QFile::copy(m_lab, copy));
        QString error;
        store::OpenOptions o;
        o.create = false;
        auto c = store::Connection::open(copy, o, &error);
        QVERIFY2(c, qPrintable(error));
        store::Statement drop(c->db(), QStringLiteral("DELETE FROM chunks WHERE recording_id = 1 AND seq IN (50, 51)"));
        QVERIFY2(drop.exec(), qPrintable(drop.error()));
        const store::RecordingReader reader(c->db());
        QVERIFY(!reader.readAll(1, &error));
        QVERIFY2(error.contains(QLatin1String("49.990 s to 52.000 s")) && error.contains(QLatin1String("missing")),
                 qPrintable(error));
        error.clear();
        QVERIFY(!reader.read(1, 45, 60, &error));
        QVERIFY2(error.contains(QLatin1String("missing")), qPrintable(error));
        // The last chunk gone: the end is missing, not silently short.
        store::Statement tail(c->db(), QStringLiteral("DELETE FROM chunks WHERE recording_id = 1 AND seq = 225"));
        QVERIFY(tail.exec());
        error.clear();
        QVERIFY(!reader.read(1, 100, 1e9, &error));
        QVERIFY2(error.contains(QLatin1String("missing")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestCorruption)
#include "tst_corruption.moc"
