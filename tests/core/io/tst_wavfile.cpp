// A DAQ's WAV file read as fractions of full scale: 8-bit unsigned, 16-, 24- and 32-bit PCM, float
// of 32 and 64 bits, WAVE_FORMAT_EXTENSIBLE, a chunk before the format and odd-sized padding; the
// float encoder reads back; a truncated file, a wrong format and what is not WAV are named errors.
#include "io/WavFile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace imulab::io;

namespace {

void put32(QByteArray &b, quint32 v)
{
    for (int k = 0; k < 4; ++k)
        b.append(char((v >> (8 * k)) & 0xff));
}
void put16(QByteArray &b, quint16 v)
{
    b.append(char(v & 0xff));
    b.append(char(v >> 8));
}

/// A WAV file of `channels` holding `data` (as extensible, or with a chunk before the format).
QByteArray wav(int format, int channels, int bits, const QByteArray &data, bool extensible = false, bool junkFirst = false)
{
    QByteArray fmt;
    put16(fmt, quint16(extensible ? 0xFFFE : format));
    put16(fmt, quint16(channels));
    put32(fmt, 2000);
    put32(fmt, quint32(2000 * channels * bits / 8));
    put16(fmt, quint16(channels * bits / 8));
    put16(fmt, quint16(bits));
    if (extensible) {
        put16(fmt, 22);
        put16(fmt, quint16(bits));
        put32(fmt, 0);
        put16(fmt, quint16(format));
        fmt.append(QByteArray(14, '\0'));
    }
    QByteArray body = "WAVE";
    if (junkFirst) {
        body += "LIST";
        put32(body, 3);
        body += QByteArray("abc\0", 4); // odd size: one pad byte
    }
    body += "fmt ";
    put32(body, quint32(fmt.size()));
    body += fmt;
    body += "data";
    put32(body, quint32(data.size()));
    body += data;
    QByteArray out = "RIFF";
    put32(out, quint32(body.size()));
    return out + body;
}

} // namespace

class TestWavFile : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString file(const QString &name, const QByteArray &bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private Q_SLOTS:
    void integerPcmIsAFractionOfFullScale()
    {
        QString error;
        QByteArray d16;
        for (qint16 v : {qint16(0), qint16(16384), qint16(-32768), qint16(32767)})
            put16(d16, quint16(v));
        auto r = readWav(file("16.wav", wav(1, 2, 16, d16)), &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->sampleRate, 2000.0);
        QCOMPARE(int(r->channels.size()), 2);
        QCOMPARE(r->frames(), std::size_t(2));
        QCOMPARE(r->channels[0][0], 0.0);
        QCOMPARE(r->channels[1][0], 0.5);
        QCOMPARE(r->channels[0][1], -1.0);
        QCOMPARE(r->channels[1][1], 32767.0 / 32768);

        const QByteArray d24("\x00\x00\x40\xff\xff\xff\x00\x00\x80", 9); // 0.5, −1/2^23, −1
        r = readWav(file("24.wav", wav(1, 1, 24, d24, true, true)), &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->channels[0][0], 0.5);
        QCOMPARE(r->channels[0][1], -1.0 / 8388608);
        QCOMPARE(r->channels[0][2], -1.0);

        r = readWav(file("8.wav", wav(1, 1, 8, QByteArray("\x80\xc0\x00", 3))), &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->channels[0][0], 0.0);
        QCOMPARE(r->channels[0][1], 0.5);
        QCOMPARE(r->channels[0][2], -1.0);

        QByteArray d32;
        put32(d32, 0xC0000000u); // −2^30
        r = readWav(file("32.wav", wav(1, 1, 32, d32)), &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->channels[0][0], -0.5);
    }

    void floatSamplesReadAsStored()
    {
        QByteArray d64;
        const double v = -0.123456789012345;
        quint64 u;
        std::memcpy(&u, &v, 8);
        put32(d64, quint32(u & 0xffffffffu));
        put32(d64, quint32(u >> 32));
        QString error;
        const auto r = readWav(file("f64.wav", wav(3, 1, 64, d64)), &error);
        QVERIFY2(r, qPrintable(error));
        QVERIFY(r->floatingPoint);
        QCOMPARE(r->channels[0][0], v);

        // The encoder's file reads back within float precision.
        WavRecord w{1000, 32, true, {{0.25, -0.75, 1e-3}, {0.1, 0.2, 0.3}}};
        const auto back = readWav(file("enc.wav", encodeWavFloat(w)), &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->sampleRate, 1000.0);
        QCOMPARE(int(back->channels.size()), 2);
        for (std::size_t c = 0; c < 2; ++c)
            for (std::size_t i = 0; i < 3; ++i)
                QCOMPARE(back->channels[c][i], double(float(w.channels[c][i])));
    }

    void brokenFilesAreNamedErrors()
    {
        QString error;
        QByteArray d16(400, '\x01');
        QByteArray cut = wav(1, 1, 16, d16);
        cut.chop(100); // the DAQ stopped before it closed the file
        QVERIFY(!readWav(file("cut.wav", cut), &error));
        QVERIFY2(error.contains(QLatin1String("truncated")) && error.contains(QLatin1String("400")), qPrintable(error));
        QVERIFY(!readWav(file("alaw.wav", wav(6, 1, 8, d16)), &error));
        QVERIFY2(error.contains(QLatin1String("format 6")), qPrintable(error));
        QVERIFY(!readWav(file("text.wav", "t,ref_mv\n0,1\n"), &error));
        QVERIFY2(error.contains(QLatin1String("not a WAV")), qPrintable(error));
        QVERIFY(!readWav(m_dir.filePath("absent.wav"), &error));
        QVERIFY2(error.contains(QLatin1String("absent.wav")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestWavFile)
#include "tst_wavfile.moc"
