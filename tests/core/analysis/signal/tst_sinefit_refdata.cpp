// The sine fits against $IMULAB_REFDATA/protocols/sinefit_vectors.csv: three published signals
// (A 1.5 Hz with 1 % second harmonic, B 8.013 Hz fitted from 8 Hz, C 6 Hz with noise), each with its
// expected 3- and 4-parameter fits, THD (H = 5), SINAD and ENOB (FSR 4 g), within the reference's
// tolerances: frequency 1e-9 relative, amplitude and phase 1e-8 (phase also 1e-10 absolute).
#include "analysis/signal/SineFit.h"
#include "RefDataTestMain.h"

#include <QFile>
#include <QMap>
#include <QRegularExpression>
#include <QTest>

#include <cmath>

using namespace imulab::signaltest;

namespace {

struct Case
{
    std::vector<double> t, y;
    QMap<QString, QString> fit3, fit4; ///< expected key → value
    double f3 = 0, f4start = 0;
};

bool close(double got, double want, double rel, double abs = 0)
{
    return std::abs(got - want) <= std::max(rel * std::abs(want), abs);
}

} // namespace

class TestSineFitRefData : public QObject
{
    Q_OBJECT
    QMap<QString, Case> m_cases;

private Q_SLOTS:
    void initTestCase()
    {
        const QString path = imulab::test::refDataRoot() + QStringLiteral("/protocols/sinefit_vectors.csv");
        IMULAB_REQUIRE_REFDATA_FILE(path);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        const QRegularExpression pair(QStringLiteral("([A-Za-z_]+(?:\\([^)]*\\))?)=(\\S+)"));
        const QRegularExpression head(QStringLiteral("^#EXPECT case=(\\w) (fit3\\(f=|fit4\\(f0=)([0-9.]+)\\):(.*)$"));
        while (!f.atEnd()) {
            const QString line = QString::fromUtf8(f.readLine()).trimmed();
            if (const auto m = head.match(line); m.hasMatch()) {
                Case &c = m_cases[m.captured(1)];
                auto &want = m.captured(2).startsWith(QLatin1String("fit3")) ? c.fit3 : c.fit4;
                (m.captured(2).startsWith(QLatin1String("fit3")) ? c.f3 : c.f4start) = m.captured(3).toDouble();
                for (auto it = pair.globalMatch(m.captured(4)); it.hasNext();) {
                    const auto kv = it.next();
                    want.insert(kv.captured(1), kv.captured(2));
                }
                continue;
            }
            if (line.startsWith(QLatin1Char('#')) || line.startsWith(QLatin1String("case")) || line.isEmpty())
                continue;
            const QStringList fields = line.split(QLatin1Char(','));
            QCOMPARE(fields.size(), 4);
            m_cases[fields[0]].t.push_back(fields[2].toDouble());
            m_cases[fields[0]].y.push_back(fields[3].toDouble());
        }
        QCOMPARE(m_cases.size(), 3);
        for (const auto &c : m_cases) {
            QCOMPARE(c.t.size(), std::size_t(400));
            QVERIFY(!c.fit3.isEmpty() && !c.fit4.isEmpty());
        }
    }

    void fits_data()
    {
        QTest::addColumn<QString>("name");
        for (const char *n : {"A", "B", "C"})
            QTest::newRow(n) << QString::fromLatin1(n);
    }
    void fits()
    {
        QFETCH(QString, name);
        const Case &c = m_cases[name];
        QString error;
        const auto f3 = fit3(c.t, c.y, c.f3, &error);
        QVERIFY2(f3, qPrintable(error));
        QVERIFY2(close(f3->amplitude, c.fit3.value("R").toDouble(), 1e-8), qPrintable(QString::number(f3->amplitude, 'g', 15)));
        QVERIFY2(close(f3->phaseRad, c.fit3.value("theta").toDouble(), 1e-8, 1e-10), qPrintable(QString::number(f3->phaseRad, 'g', 15)));
        QVERIFY2(close(f3->offset, c.fit3.value("C").toDouble(), 1e-8, 1e-12), qPrintable(QString::number(f3->offset, 'g', 15)));
        QVERIFY2(close(f3->residualRms, c.fit3.value("rms_res").toDouble(), 1e-8), qPrintable(QString::number(f3->residualRms, 'g', 15)));
        const auto h = harmonics(c.t, c.y, c.f3, 5, &error);
        QVERIFY2(h, qPrintable(error));
        QVERIFY2(close(h->thd, c.fit3.value("THD(H=5)").toDouble(), 1e-8), qPrintable(QString::number(h->thd, 'g', 15)));

        const auto f4 = fit4(c.t, c.y, c.f4start, &error);
        QVERIFY2(f4, qPrintable(error));
        QVERIFY2(close(f4->frequencyHz, c.fit4.value("f").toDouble(), 1e-9), qPrintable(QString::number(f4->frequencyHz, 'g', 15)));
        QVERIFY2(close(f4->amplitude, c.fit4.value("R").toDouble(), 1e-8), qPrintable(QString::number(f4->amplitude, 'g', 15)));
        QVERIFY2(close(f4->phaseRad, c.fit4.value("theta").toDouble(), 1e-8, 1e-10), qPrintable(QString::number(f4->phaseRad, 'g', 15)));
        QVERIFY2(close(f4->offset, c.fit4.value("C").toDouble(), 1e-8, 1e-12), qPrintable(QString::number(f4->offset, 'g', 15)));
        QVERIFY2(close(f4->residualRms, c.fit4.value("rms_res").toDouble(), 1e-8, 1e-12), qPrintable(QString::number(f4->residualRms, 'g', 15)));
        QVERIFY(f4->iterations >= 1);
        // SINAD and ENOB as published (7 decimals); "inf" and "n/a" for a residual at rounding level.
        const QString sinad = c.fit4.value("SINAD_dB"), bits = c.fit4.value("ENOB(FSR=4 g)");
        if (sinad == QLatin1String("inf")) {
            QVERIFY(f4->residualRms < 1e-12);
        } else {
            QVERIFY2(close(sinadDb(f4->amplitude, f4->residualRms), sinad.toDouble(), 0, 2e-7), qPrintable(sinad));
            const auto e = enob(4.0, f4->residualRms);
            QVERIFY(e);
            QVERIFY2(close(*e, c.fit4.value("ENOB(FSR=4 g)").toDouble(), 0, 2e-7) || bits.isEmpty(), qPrintable(bits));
        }
    }

    void theFourParameterFitFindsCaseBFromTheDftAlone()
    {
        const Case &c = m_cases[QStringLiteral("B")];
        QString error;
        const auto f4 = fit4(c.t, c.y, std::nullopt, &error);
        QVERIFY2(f4, qPrintable(error));
        QVERIFY(close(f4->frequencyHz, c.fit4.value("f").toDouble(), 1e-9));
    }
};

IMULAB_REFDATA_TEST_MAIN(TestSineFitRefData)
#include "tst_sinefit_refdata.moc"
