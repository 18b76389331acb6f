// DigestCheck: the SHA-256 checks of a read, on the reading thread or shared with a helper. Whatever
// the order the helper gets to them, the first damaged chunk by sequence is the one named, and
// nothing passes unchecked.
#include "store/DigestCheck.h"

#include "platform/Sha256.h"

#include <QTest>

using namespace imulab;
using store::DigestCheck;

namespace {

/// `count` chunks of distinct bytes and their digests, as a read would hand them over.
struct Chunks
{
    std::vector<QByteArray> data, digests;
    explicit Chunks(int count)
    {
        for (int i = 0; i < count; ++i) {
            QByteArray d(800, Qt::Uninitialized);
            for (int k = 0; k < d.size(); ++k)
                d[k] = char((i * 31 + k * 7) & 0xff);
            digests.push_back(platform::sha256(d));
            data.push_back(d);
        }
    }
    void feed(DigestCheck &check) const
    {
        for (std::size_t i = 0; i < data.size(); ++i)
            check.add(qint64(i), double(i), double(i) + 0.99, data[i], digests[i], data[i]);
    }
};

} // namespace

class TestDigestCheck : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void everyChunkIsCheckedAndTheFirstMismatchIsNamed_data()
    {
        QTest::addColumn<bool>("parallel");
        QTest::newRow("on the reading thread") << false;
        QTest::newRow("with a helper") << true;
    }
    void everyChunkIsCheckedAndTheFirstMismatchIsNamed()
    {
        QFETCH(bool, parallel);
        Chunks chunks(5000);
        {
            DigestCheck check(parallel);
            chunks.feed(check);
            QVERIFY(!check.finish());
            QVERIFY(!check.failed());
        }
        // Damage late and early: the early one is named, though the late one may be found first.
        chunks.data[4200][17] = char(chunks.data[4200][17] ^ 1);
        chunks.data[310][400] = char(chunks.data[310][400] ^ 0x80);
        DigestCheck check(parallel);
        chunks.feed(check);
        const auto bad = check.finish();
        QVERIFY(bad);
        QCOMPARE(bad->seq, qint64(310));
        QCOMPARE(bad->t0, 310.0);
        QCOMPARE(bad->t1, 310.99);
        QVERIFY(check.failed());
    }

    void theLastDamagedChunkIsFoundToo()
    {
        // The tail of a batch that never filled: finish() checks it.
        Chunks chunks(1000);
        chunks.data[999][0] = char(chunks.data[999][0] ^ 1);
        DigestCheck check(true);
        chunks.feed(check);
        const auto bad = check.finish();
        QVERIFY(bad);
        QCOMPARE(bad->seq, qint64(999));
    }

    void aPartOfAChunkIsCheckedAgainstItsOwnDigest()
    {
        const QByteArray data(1600, 'x');
        const QByteArray half = platform::sha256(data.constData() + 800, 800);
        DigestCheck check(false);
        check.add(1, 0, 1, QByteArrayView(data).sliced(800, 800), half);
        QVERIFY(!check.finish());
        check.add(2, 1, 2, QByteArrayView(data).sliced(0, 800), platform::sha256(data)); // the whole chunk's digest
        QVERIFY(check.finish());
    }

    void aDigestOfTheWrongSizeNeverPasses()
    {
        const QByteArray data(64, 'y');
        DigestCheck check(true);
        check.add(0, 0, 1, data, platform::sha256(data).left(31), data);
        check.checkNow(1, 1, 2, data, QByteArrayView());
        const auto bad = check.finish();
        QVERIFY(bad);
        QCOMPARE(bad->seq, qint64(0));
    }

    void checksAfterFinishAreDoneAtOnce()
    {
        // A read whose arrays must grow finishes the queued checks and goes on alone.
        Chunks chunks(300);
        DigestCheck check(true);
        chunks.feed(check);
        QVERIFY(!check.finish());
        QByteArray damaged = chunks.data[5];
        damaged[0] = char(damaged[0] ^ 1);
        check.add(300, 300, 301, damaged, chunks.digests[5], damaged);
        QVERIFY(check.failed()); // no helper any more: checked on the spot
        QCOMPARE(check.finish()->seq, qint64(300));
    }
};

QTEST_GUILESS_MAIN(TestDigestCheck)
#include "tst_digestcheck.moc"
