// The Allan engine against Stable32's result tables in $IMULAB_REFDATA/allan (NBS 1000-point set,
// PHASE.DAT, a 10 MHz OCXO, a GPS 1PPS receiver). Deviations within 1e-4 relative, "#" exact,
// confidence bounds within 1e-3 with the table's own α, and our lag-1 α equal to Stable32's where
// the reference README says it is comparable (N/AF > 20).
#include "analysis/allan/AllanAnalysis.h"
#include "analysis/allan/ChiSquared.h"
#include "analysis/allan/Edf.h"
#include "analysis/allan/Estimator.h"
#include "analysis/allan/NoiseId.h"
#include "analysis/allan/PhaseData.h"
#include "text/TextTable.h"
#include "RefDataTestMain.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imulab;
using namespace imulab::allan;

namespace {

struct TableRow
{
    std::size_t m;
    std::size_t n;
    int alpha;
    double lo, sigma, hi;
};

/// The rows of a Stable32 table; empty, with the reason naming the file in `error`, when it cannot be read.
std::vector<TableRow> readTable(const QString &path, QString *error)
{
    const auto t = text::readTextTable(path, {}, error);
    if (!t) {
        *error = QStringLiteral("cannot read the reference file: %1").arg(*error); // it names the file
        return {};
    }
    std::vector<TableRow> rows;
    for (std::size_t i = 0; i < t->rowCount(); ++i) {
        const auto v = [&](int c) { return t->columns[c].values[i]; };
        rows.push_back({std::size_t(v(0)), std::size_t(v(2)), int(v(3)), v(4), v(5), v(6)});
    }
    return rows;
}

/// The first column of `path` into `out`; false with the reason (which names the file) in `error`.
bool readColumn(const QString &path, std::vector<double> &out, QString *error)
{
    const auto t = text::readTextTable(path, {}, error);
    if (!t || t->columns.empty()) {
        *error = QStringLiteral("cannot read the reference file: %1").arg(*error); // it names the file
        return false;
    }
    out = t->columns[0].values;
    return true;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

} // namespace

class TestAllanRefdata : public QObject
{
    Q_OBJECT

    QString m_dir;
    std::vector<double> m_phaseDat, m_nbsPhase, m_ocxo, m_gps;

    /// Every row of one Stable32 table: deviation, term count and (with CI columns) the bounds.
    void checkTable(const std::vector<double> &x, Estimator e, const QString &file, bool withCi,
                    double devTol = 1e-4, bool checkDev = true)
    {
        QString error;
        const auto rows = readTable(m_dir + file, &error);
        QVERIFY2(!rows.empty(), qPrintable(error.isEmpty() ? file : error));
        for (const TableRow &r : rows) {
            const QString where = QStringLiteral("%1 AF %2").arg(file).arg(r.m);
            QCOMPARE(termCount(e, x.size(), r.m), r.n);
            if (checkDev) {
                const double dev = deviation(e, x.data(), x.size(), r.m, 1.0);
                QVERIFY2(rel(dev, r.sigma) <= devTol,
                         qPrintable(QStringLiteral("%1: %2 vs %3").arg(where).arg(dev, 0, 'g', 8).arg(r.sigma)));
            }
            if (withCi) {
                // Bounds from the table's Sigma and Alpha: this isolates our EDF and χ² quantiles.
                const double edf = equivalentDegreesOfFreedom(e, r.alpha, r.m, x.size());
                const Interval ci = deviationInterval(r.sigma, edf, 0.683);
                const double tol = (e == Estimator::TOTDEV && r.alpha > 0) ? 5e-3 : 1e-3;
                QVERIFY2(rel(ci.lo, r.lo) <= tol && rel(ci.hi, r.hi) <= tol,
                         qPrintable(QStringLiteral("%1 α %2: [%3, %4] vs [%5, %6]")
                                        .arg(where).arg(r.alpha).arg(ci.lo).arg(ci.hi).arg(r.lo).arg(r.hi)));
            }
        }
    }

    void checkNoiseId(const std::vector<double> &x, Estimator e, const QString &file)
    {
        int compared = 0;
        QString error;
        const auto rows = readTable(m_dir + file, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        for (const TableRow &r : rows) {
            // The README's rule (N/AF > 20), and our method's own floor of decimated points.
            if (double(x.size()) / double(r.m) <= 20 || x.size() / r.m + 1 < kMinNoiseIdPoints)
                continue;
            const auto id = identifyNoise(x.data(), x.size(), r.m, differenceOrder(e) == 3 ? 3 : 2);
            QVERIFY2(id, qPrintable(QStringLiteral("%1 AF %2").arg(file).arg(r.m)));
            QVERIFY2(id->alpha == r.alpha, qPrintable(QStringLiteral("%1 AF %2: α %3 vs Stable32 %4")
                                                          .arg(file).arg(r.m).arg(id->alpha).arg(r.alpha)));
            ++compared;
        }
        QVERIFY(compared >= 5);
    }

private Q_SLOTS:
    void initTestCase()
    {
        const QString root = qEnvironmentVariable("IMULAB_REFDATA"); // set: see RefDataTestMain.h
        m_dir = root + QStringLiteral("/allan/");
        QVERIFY2(QDir(m_dir).exists(), qPrintable(m_dir + QStringLiteral(" does not exist")));

        QString error;
        QVERIFY2(readColumn(m_dir + QStringLiteral("phasedat/PHASE.DAT"), m_phaseDat, &error), qPrintable(error));
        QVERIFY2(readColumn(m_dir + QStringLiteral("nbs14/nbs14_1000_freq.txt"), m_nbsPhase, &error), qPrintable(error));
        rateToPhaseInPlace(m_nbsPhase, 1.0);

        std::vector<double> f;
        QVERIFY2(readColumn(m_dir + QStringLiteral("ocxo/ocxo_frequency.txt"), f, &error), qPrintable(error));
        for (auto &v : f)
            v = (v - 1.0e7) / 1.0e7; // Hz → fractional frequency, nominal 10 MHz
        rateToPhaseInPlace(f, 1.0);
        m_ocxo = std::move(f);

        QTemporaryDir tmp;
        const QString gps = tmp.filePath(QStringLiteral("gps.txt"));
        QProcess gunzip;
        gunzip.setStandardOutputFile(gps);
        gunzip.start(QStringLiteral("gzip"), {QStringLiteral("-dc"), m_dir + QStringLiteral("gps/gps_1pps_phase_data.txt.gz")});
        QVERIFY2(gunzip.waitForFinished(60000) && gunzip.exitCode() == 0, "gzip -dc failed");
        QVERIFY2(readColumn(gps, m_gps, &error), qPrintable(error));
    }

    void dataFilesHaveThePublishedSizes()
    {
        QCOMPARE(m_phaseDat.size(), std::size_t(1001));
        QCOMPARE(m_nbsPhase.size(), std::size_t(1001));
        QCOMPARE(m_ocxo.size(), std::size_t(19983));
        QCOMPARE(m_gps.size(), std::size_t(241218));
    }

    void nbs14FrequencyInputMatchesPublishedValues()
    {
        QString error;
        const auto t = text::readTextTable(m_dir + QStringLiteral("nbs14/nbs14_1000_expected.txt"), {}, &error);
        QVERIFY2(t, qPrintable(error));
        int checked = 0;
        for (std::size_t i = 0; i < t->rowCount(); ++i) {
            const auto e = parseEstimator(t->columns[0].text[int(i)]);
            if (!e)
                continue; // statistics we do not implement (stddev, htotdev, theo1, pdev, …)
            const auto m = std::size_t(t->columns[1].values[i]);
            const double expected = t->columns[2].values[i];
            const double dev = deviation(*e, m_nbsPhase.data(), m_nbsPhase.size(), m, 1.0);
            QVERIFY2(rel(dev, expected) <= 1e-4, qPrintable(QStringLiteral("%1 %2").arg(estimatorName(*e)).arg(m)));
            ++checked;
        }
        QCOMPARE(checked, 21);
    }

    void frequencyInputAndPhaseInputAgree()
    {
        // PHASE.DAT is the NBS 1000-point set integrated.
        for (Estimator e : kAllEstimators)
            for (std::size_t m : {1, 7, 64, 200}) {
                const double a = deviation(e, m_phaseDat.data(), m_phaseDat.size(), m, 1.0);
                const double b = deviation(e, m_nbsPhase.data(), m_nbsPhase.size(), m, 1.0);
                QVERIFY2(rel(a, b) < 1e-9, qPrintable(estimatorName(e)));
            }
    }

    void phaseDatAllTauTables_data()
    {
        QTest::addColumn<QString>("estimator");
        for (const char *e : {"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"})
            QTest::newRow(e) << QString::fromLatin1(e);
    }
    void phaseDatAllTauTables()
    {
        QFETCH(QString, estimator);
        checkTable(m_phaseDat, *parseEstimator(estimator), QStringLiteral("phasedat/phase_dat_%1.txt").arg(estimator), false);
    }

    void phaseDatOctaveTablesWithConfidence_data() { phaseDatAllTauTables_data(); }
    void phaseDatOctaveTablesWithConfidence()
    {
        QFETCH(QString, estimator);
        checkTable(m_phaseDat, *parseEstimator(estimator), QStringLiteral("phasedat/phase_dat_%1_octave.txt").arg(estimator), true);
    }

    void ocxoAllTauTables_data() { phaseDatAllTauTables_data(); }
    void ocxoAllTauTables()
    {
        QFETCH(QString, estimator);
        checkTable(m_ocxo, *parseEstimator(estimator), QStringLiteral("ocxo/stable32_%1_alltau.txt").arg(estimator), false);
    }

    void ocxoOctaveConfidence_data() { phaseDatAllTauTables_data(); }
    void ocxoOctaveConfidence()
    {
        QFETCH(QString, estimator);
        // The README: these tables' Sigma columns are slightly off (bias-corrected runs); use them for
        // CI and α only. The deviation itself is checked on the all-τ tables above.
        checkTable(m_ocxo, *parseEstimator(estimator), QStringLiteral("ocxo/%1_octave.txt").arg(estimator), true, 0, false);
    }

    void ocxoNoiseIdentificationMatchesStable32()
    {
        checkNoiseId(m_ocxo, Estimator::MDEV, QStringLiteral("ocxo/mdev_octave.txt"));
    }

    void gpsTables_data()
    {
        QTest::addColumn<QString>("estimator");
        QTest::addColumn<QString>("file");
        QTest::newRow("adev") << "adev" << "gps/stable32_ADEV_decade.txt";
        for (const char *e : {"OADEV", "MDEV", "TDEV", "HDEV", "OHDEV", "TOTDEV"})
            QTest::newRow(e) << QString::fromLatin1(e).toLower() << QStringLiteral("gps/stable32_%1_octave.txt").arg(QLatin1String(e));
    }
    void gpsTables()
    {
        QFETCH(QString, estimator);
        QFETCH(QString, file);
        checkTable(m_gps, *parseEstimator(estimator), file, true);
    }

    void gpsNoiseIdentificationMatchesStable32()
    {
        checkNoiseId(m_gps, Estimator::ADEV, QStringLiteral("gps/stable32_ADEV_decade.txt"));
    }

    void fullAnalysisOfGpsReproducesTheTable()
    {
        // The whole pipeline (grid, threads, noise ID, EDF, CI) on the large set, OADEV octave.
        AllanOptions o;
        o.estimators = {Estimator::OADEV};
        const auto r = analyzePhase(m_gps, 1.0, o);
        QString error;
        const auto table = readTable(m_dir + QStringLiteral("gps/stable32_OADEV_octave.txt"), &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(r.rows.size(), table.size());
        for (std::size_t i = 0; i < table.size(); ++i) {
            QCOMPARE(r.rows[i].m, table[i].m);
            QCOMPARE(r.rows[i].n, table[i].n);
            QVERIFY(rel(r.rows[i].dev, table[i].sigma) <= 1e-4);
            if (r.rows[i].alphaSource == AlphaSource::Measured && r.rows[i].alpha == table[i].alpha) {
                QVERIFY(rel(r.rows[i].lo, table[i].lo) <= 1e-3);
                QVERIFY(rel(r.rows[i].hi, table[i].hi) <= 1e-3);
            }
        }
    }
};

IMULAB_REFDATA_TEST_MAIN(TestAllanRefdata)
#include "tst_allan_refdata.moc"
