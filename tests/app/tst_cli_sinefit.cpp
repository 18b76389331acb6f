// imulab-cli sinefit, as the real binary: a 30 s, 100 Hz record of a 6.02 Hz sine with 1 %
// second harmonic and noise, fitted 3-, 4-parameter and in 2 s windows (JSON keys of the issue, the
// truth recovered, windows of whole cycles, the stability of a steady amplitude and of one that
// drifts); a DAQ's WAV reference; a sweep fitted with its law, and found in a longer record without a trigger; a stored recording; wrong command lines refused.
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>

using Run = imulab::test::CliRun;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

class TestCliSinefit : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const std::function<double(double)> &y, double seconds = 30, double rate = 100)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(path));
        f.write("t_s,acc_x,acc_y\n");
        for (int i = 0; i < int(seconds * rate); ++i) {
            const double t = 100.0 + i / rate;
            f.write(QByteArray::number(t, 'f', 4) + ",0.001," + QByteArray::number(y(t - 100.0), 'g', 12) + '\n');
        }
        return path;
    }
    static QJsonObject json(const Run &r) { return QJsonDocument::fromJson(r.out.toUtf8()).object(); }

private Q_SLOTS:
    void aSineIsFittedWithTheIssuesKeys()
    {
        std::mt19937_64 rng(7);
        std::normal_distribution<double> noise(0, 0.002);
        const QString path = write(QStringLiteral("sine.csv"), [&](double t) {
            return 0.3 * std::cos(2 * kPi * 6.02 * t + 0.5) + 0.003 * std::cos(2 * kPi * 12.04 * t) + 0.01 + noise(rng);
        });
        Run r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--freq", "6", "--model", "4", "--window", "2",
                                      "--full-scale", "4", "--format", "json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QJsonObject o = json(r);
        for (const char *key : {"model", "frequency", "amplitude", "phase", "offset", "residual_rms", "sinad_db", "enob", "thd",
                                "iterations", "windows", "stability", "thd_n", "nrmse", "peak_residual"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QCOMPARE(o.value(QStringLiteral("model")).toString(), QStringLiteral("4"));
        QVERIFY(std::abs(o.value(QStringLiteral("frequency")).toDouble() - 6.02) < 1e-4);
        QVERIFY(std::abs(o.value(QStringLiteral("amplitude")).toDouble() - 0.3) < 1e-3);
        QVERIFY(std::abs(o.value(QStringLiteral("phase")).toDouble() - 0.5) < 1e-2);
        QVERIFY(std::abs(o.value(QStringLiteral("offset")).toDouble() - 0.01) < 1e-3);
        QVERIFY(std::abs(o.value(QStringLiteral("thd")).toDouble() - 0.01) < 1e-3);
        QVERIFY(o.value(QStringLiteral("iterations")).toInt() >= 1);
        QVERIFY(o.value(QStringLiteral("enob")).toDouble() > 5);
        QVERIFY(std::abs(o.value(QStringLiteral("frequency_error_ppm")).toDouble() - (6.02 / 6 - 1) * 1e6) < 50);
        // Windows of whole cycles: 12 cycles of 6.02 Hz, back to back.
        const QJsonArray windows = o.value(QStringLiteral("windows")).toArray();
        QCOMPARE(windows.size(), int(30 / (12 / 6.02)));
        const double step = windows[1].toObject().value(QStringLiteral("t")).toDouble() - windows[0].toObject().value(QStringLiteral("t")).toDouble();
        QVERIFY(std::abs(step - 12 / 6.02) < 1e-3);
        QCOMPARE(windows[0].toObject().value(QStringLiteral("t")).toDouble(), 100.0);
        const QJsonObject steady = o.value(QStringLiteral("stability")).toObject();
        QVERIFY(std::abs(steady.value(QStringLiteral("mean")).toDouble() - 0.3) < 1e-3);
        QVERIFY(steady.value(QStringLiteral("cv")).toDouble() < 0.01);
        QVERIFY(std::abs(steady.value(QStringLiteral("drift_per_min")).toDouble()) < 0.5);
        // The 3-parameter fit at the commanded frequency sees the 0.3 % frequency error as phase drift.
        r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--freq", "6", "--window", "2"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        o = json(r);
        QCOMPARE(o.value(QStringLiteral("model")).toString(), QStringLiteral("3"));
        QVERIFY(std::abs(o.value(QStringLiteral("stability")).toObject().value(QStringLiteral("phase_drift_rad_per_min")).toDouble() -
                         2 * kPi * 0.02 * 60) < 0.05);
        // Without --freq: the 4-parameter fit from the DFT.
        r = imulab::test::runCli({"sinefit", path, "--column", "3"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(std::abs(json(r).value(QStringLiteral("frequency")).toDouble() - 6.02) < 1e-4);
        // CSV: the windows.
        r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--freq", "6.02", "--window", "2", "--overlap", "0.5",
                                  "--format", "csv"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.startsWith(QStringLiteral("t,frequency,amplitude,phase,offset,residual_rms\n")));
        QVERIFY(r.out.count(QLatin1Char('\n')) > 25);
    }

    void aDriftingAmplitudeIsItsDrift()
    {
        // −3 % per minute of 0.3 g over 30 s.
        const QString path = write(QStringLiteral("drift.csv"), [](double t) { return 0.3 * (1 - 0.03 * t / 60) * std::cos(2 * kPi * 8 * t); });
        const Run r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--freq", "8", "--window", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject st = json(r).value(QStringLiteral("stability")).toObject();
        QVERIFY2(std::abs(st.value(QStringLiteral("drift_per_min")).toDouble() + 3 * 0.3 / st.value(QStringLiteral("mean")).toDouble()) < 0.01,
                 qPrintable(r.out));
        QVERIFY(st.value(QStringLiteral("p2p")).toDouble() > 0.3 * 0.03 * 28.5 / 60); // 30 windows, centres 0.5 … 29.5 s
    }

    void aSweepIsFittedWithItsLaw()
    {
        // The paper's sweep: 5 → 10 Hz at 0.5 Hz/s, 0.3 g.
        const QString path = write(QStringLiteral("sweep.csv"), [](double t) { return 0.3 * std::cos(2 * kPi * (5 * t + 0.25 * t * t)); }, 10);
        const Run r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5",
                                            "--window", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QVERIFY(std::abs(o.value(QStringLiteral("amplitude")).toDouble() - 0.3) < 1e-9);
        const QJsonArray w = o.value(QStringLiteral("windows")).toArray();
        QVERIFY(w.size() >= 8);
        QVERIFY(w.last().toObject().value(QStringLiteral("frequency")).toDouble() > w.first().toObject().value(QStringLiteral("frequency")).toDouble() + 3);
        for (const auto &x : w)
            QVERIFY(std::abs(x.toObject().value(QStringLiteral("amplitude")).toDouble() - 0.3) < 1e-9);
    }

    void aSweepStartedByHandIsFoundInTheRecord()
    {
        // The shaker starts 4.2 s into a 20 s record and stops after its 10 s; nothing marks it.
        const QString path = write(QStringLiteral("late-sweep.csv"), [](double t) {
            const double tau = t - 4.2;
            return tau >= 0 && tau <= 10 ? 0.3 * std::cos(2 * kPi * (5 * tau + 0.25 * tau * tau)) : 0.0;
        }, 20);
        Run r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5",
                                      "--start", "auto", "--f1", "10", "--window", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QJsonObject o = json(r);
        QVERIFY2(std::abs(o.value(QStringLiteral("start")).toDouble() - 104.2) < 1e-4, qPrintable(r.out.left(400)));
        QCOMPARE(o.value(QStringLiteral("start_estimated")).toBool(), true);
        QVERIFY(std::abs(o.value(QStringLiteral("amplitude")).toDouble() - 0.3) < 1e-4);
        QVERIFY(o.value(QStringLiteral("samples")).toInt() <= 1001);
        for (const auto &x : o.value(QStringLiteral("windows")).toArray())
            QVERIFY(std::abs(x.toObject().value(QStringLiteral("amplitude")).toDouble() - 0.3) < 1e-3);
        // Taken from the first sample, as without --start, the same record reads nothing like 0.3.
        r = imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(std::abs(json(r).value(QStringLiteral("amplitude")).toDouble() - 0.3) > 0.1);
        QCOMPARE(json(r).value(QStringLiteral("start_estimated")).toBool(true), false);
        // auto needs the sweep's end; an end the law never reaches is refused.
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5", "--start", "auto"}).code, 2);
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5", "--start", "auto",
                                       "--f1", "4"}).code, 2);
    }

    void aStoredRecordingIsFitted()
    {
        const QString db = m_dir.filePath(QStringLiteral("lab.sqlite"));
        const Run sim = imulab::test::runCli({"simulate", "--unit", "SF-1", "--duration", "20s", "--rate", "100", "--db", db});
        QVERIFY2(sim.code == 0, qPrintable(sim.err));
        const Run r = imulab::test::runCli({"sinefit", "--db", db, "--recording", sim.lastLine(), "--column", "acc_z", "--freq", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // A static unit: the offset is gravity, the 1 Hz amplitude is noise-sized.
        QVERIFY(std::abs(std::abs(json(r).value(QStringLiteral("offset")).toDouble()) - 9.8) < 0.1);
        QVERIFY(json(r).value(QStringLiteral("amplitude")).toDouble() < 0.05);
        QCOMPARE(imulab::test::runCli({"sinefit", "--db", db, "--recording", sim.lastLine(), "--column", "speed", "--freq", "1"}).code, 2);
    }

    void theVirtualUnitOnAShakerReadsThroughItsBandwidth()
    {
        // simulate --excite: 0.3 g at 6 Hz along y on the paper's unit (5 Hz bandwidth).
        const QString sine = m_dir.filePath(QStringLiteral("excited.csv"));
        Run r = imulab::test::runCli({"simulate", "--duration", "30s", "--excite", "y:sine:0.3g:6Hz", "-o", sine});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = imulab::test::runCli({"sinefit", sine, "--column", "acc_y", "--freq", "6", "--window", "2"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const double gain = 1 / std::sqrt(1 + std::pow(6.0 / 5.0, 4));
        QVERIFY2(std::abs(json(r).value(QStringLiteral("amplitude")).toDouble() / (0.3 * 9.80665) - gain) < 5e-3, qPrintable(r.out));
        QVERIFY(json(r).value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv")).toDouble() < 0.01);
        // The other axes see no motion beyond the unit's cross-coupling.
        r = imulab::test::runCli({"sinefit", sine, "--column", "acc_x", "--freq", "6"});
        QVERIFY(json(r).value(QStringLiteral("amplitude")).toDouble() < 0.01 * 0.3 * 9.80665);
        // A sweep 5 → 10 → 5 Hz at 0.5 Hz/s: fitted with its law, the amplitude falls as the frequency rises.
        const QString sweep = m_dir.filePath(QStringLiteral("sweep-sim.csv"));
        r = imulab::test::runCli({"simulate", "--duration", "20s", "--excite", "y:chirp:0.3g:5Hz:10Hz:0.5", "-o", sweep});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = imulab::test::runCli({"sinefit", sweep, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5", "--window", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray w = json(r).value(QStringLiteral("windows")).toArray();
        QVERIFY(w.size() >= 8);
        QVERIFY(w[7].toObject().value(QStringLiteral("amplitude")).toDouble() < 0.7 * w[0].toObject().value(QStringLiteral("amplitude")).toDouble());
        // A damaged unit reads the same sine with a 2 % second harmonic.
        r = imulab::test::runCli({"simulate", "--duration", "30s", "--damaged", "--excite", "y:sine:0.3g:1.5Hz", "-o", sine});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = imulab::test::runCli({"sinefit", sine, "--column", "acc_y", "--freq", "1.5"});
        QVERIFY2(std::abs(json(r).value(QStringLiteral("thd")).toDouble() - 0.02) < 3e-3, qPrintable(r.out));
        for (const char *bad : {"w:sine:0.3g:6Hz", "y:sine:-1g:6Hz", "y:square:0.3g:6Hz", "y:chirp:0.3g:5Hz:5Hz:0.5", "y:chirp:0.3g:5Hz:10Hz",
                                "y:sine:0.3g"})
            QCOMPARE(imulab::test::runCli({"simulate", "--duration", "1s", "--excite", bad}).code, 2);
    }

    void theReferenceAccelerometerGivesTheUnitsGainAndLag()
    {
        // The virtual unit at 2 Hz with the reference beside it (1 kHz, 100 mV/g, its own file): the
        // IMU reads what its 5 Hz second-order Butterworth passes, late by that filter's phase.
        const QString run = m_dir.filePath(QStringLiteral("ref-run.csv")), ref = m_dir.filePath(QStringLiteral("ref.csv"));
        Run r = imulab::test::runCli({"simulate", "--duration", "30s", "--excite", "z:sine:0.3g:2Hz", "--reference", ref, "-o", run});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = imulab::test::runCli({"sinefit", run, "--column", "acc_z", "--freq", "2", "--model", "4", "--reference", ref,
                                  "--reference-sensitivity", "100"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = json(r).value(QStringLiteral("reference")).toObject();
        for (const char *key : {"amplitude_error", "phase_diff", "delay_s", "amplitude"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        const double x = 2.0 / 5.0, gain = 1 / std::sqrt(1 + std::pow(x, 4)), lag = std::atan2(std::sqrt(2.0) * x, 1 - x * x);
        QVERIFY2(std::abs(o.value(QStringLiteral("amplitude")).toDouble() - 0.3 * 9.80665) < 2e-3, qPrintable(r.out));
        // The unit's own scale factor on z (paper preset, Table 6: −0.05 %) is within the 0.2 %.
        QVERIFY2(std::abs(o.value(QStringLiteral("amplitude_error")).toDouble() - (gain - 1)) < 2e-3, qPrintable(r.out));
        QVERIFY2(std::abs(o.value(QStringLiteral("delay_s")).toDouble() - lag / (2 * kPi * 2)) < 2e-4, qPrintable(r.out));
        // A sweep: H1 over the band has the filter's gain, with a coherence near one.
        const QString sweep = m_dir.filePath(QStringLiteral("ref-sweep.csv")), sweepRef = m_dir.filePath(QStringLiteral("ref-sweep-ref.csv"));
        r = imulab::test::runCli({"simulate", "--duration", "10s", "--excite", "y:chirp:0.3g:5Hz:10Hz:0.5:up", "--reference", sweepRef,
                                  "-o", sweep});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = imulab::test::runCli({"sinefit", sweep, "--column", "acc_y", "--model", "chirp", "--f0", "5", "--rate", "0.5", "--reference",
                                  sweepRef + QStringLiteral(":ref_mv"), "--reference-sensitivity", "100"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray h = json(r).value(QStringLiteral("reference")).toObject().value(QStringLiteral("transfer")).toArray();
        QVERIFY(h.size() >= 5);
        for (const auto &v : h) {
            const QJsonObject p = v.toObject();
            const double f = p.value(QStringLiteral("f")).toDouble(), g = 1 / std::sqrt(1 + std::pow(f / 5.0, 4));
            if (f < 5.5 || f > 9.5) // a segment at the sweep's ends holds only part of its frequency
                continue;
            QVERIFY2(p.value(QStringLiteral("coherence")).toDouble() > 0.98, qPrintable(QString::number(f)));
            QVERIFY2(std::abs(p.value(QStringLiteral("gain")).toDouble() / g - 1) < 0.05,
                     qPrintable(QStringLiteral("%1 Hz: %2 vs %3").arg(f).arg(p.value(QStringLiteral("gain")).toDouble()).arg(g)));
        }
        // A reference column of the same file, and one that is not there.
        QCOMPARE(imulab::test::runCli({"sinefit", run, "--column", "acc_z", "--freq", "2", "--reference", "acc_z"}).code, 0);
        const Run none = imulab::test::runCli({"sinefit", run, "--column", "acc_z", "--freq", "2", "--reference", "nothing"});
        QCOMPARE(none.code, 1); // as for a --column the file lacks
        QVERIFY2(none.err.contains(QStringLiteral("no numeric reference column 'nothing'")), qPrintable(none.err));
        QCOMPARE(imulab::test::runCli({"simulate", "--duration", "1s", "--reference", ref}).code, 2); // nothing shakes it
    }

    void aDaqsWavFileIsAReference()
    {
        // The same virtual run with its reference as CSV and as the WAV a DAQ writes (float, ±10 V):
        // the same comparison; a WAV without its scales is refused rather than guessed.
        const QString run = m_dir.filePath(QStringLiteral("wav-run.csv")), csv = m_dir.filePath(QStringLiteral("wav-ref.csv")),
                      wav = m_dir.filePath(QStringLiteral("wav-ref.wav"));
        for (const QString &ref : {csv, wav}) {
            const Run r = imulab::test::runCli({"simulate", "--duration", "20s", "--seed", "5", "--excite", "x:sine:0.6g:8Hz", "--reference", ref,
                                                "-o", run});
            QVERIFY2(r.code == 0, qPrintable(r.err));
        }
        const QStringList fit{"sinefit", run, "--column", "acc_x", "--freq", "8", "--model", "4", "--reference-sensitivity", "100"};
        Run r = imulab::test::runCli(fit + QStringList{"--reference", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject fromCsv = json(r).value(QStringLiteral("reference")).toObject();
        r = imulab::test::runCli(fit + QStringList{"--reference", wav + ":1", "--reference-full-scale", "10"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject fromWav = json(r).value(QStringLiteral("reference")).toObject();
        QVERIFY2(fromWav.value(QStringLiteral("source")).toString().contains(QLatin1String("32-bit float")), qPrintable(r.out));
        for (const char *key : {"amplitude", "amplitude_error", "phase_diff", "delay_s"}) {
            const double a = fromCsv.value(QLatin1String(key)).toDouble(), b = fromWav.value(QLatin1String(key)).toDouble();
            QVERIFY2(std::abs(a - b) <= 1e-4 * std::max(1.0, std::abs(a)), qPrintable(QStringLiteral("%1: %2 vs %3").arg(key).arg(a).arg(b)));
        }
        QVERIFY(std::abs(fromWav.value(QStringLiteral("amplitude")).toDouble() - 0.6 * 9.80665) < 5e-3);
        // Started a second late on the unit's clock, the reference leads by that much less.
        r = imulab::test::runCli(fit + QStringList{"--reference", wav, "--reference-full-scale", "10", "--reference-start", "0.01"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(std::abs(json(r).value(QStringLiteral("reference")).toObject().value(QStringLiteral("delay_s")).toDouble() -
                          (fromCsv.value(QStringLiteral("delay_s")).toDouble() - 0.01)) < 1e-4,
                 qPrintable(r.out));
        QCOMPARE(imulab::test::runCli(fit + QStringList{"--reference", wav}).code, 2);
        r = imulab::test::runCli(fit + QStringList{"--reference", wav + ":2", "--reference-full-scale", "10"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(QLatin1String("channel '2'")), qPrintable(r.err));
    }

    void wrongCommandLinesAreRefused()
    {
        const QString path = write(QStringLiteral("short.csv"), [](double t) { return std::sin(t); }, 1);
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "3"}).code, 2);       // no --freq
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "5", "--freq", "1"}).code, 2);
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--freq", "1"}).code, 2);                               // no --column
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--model", "chirp", "--f0", "1"}).code, 2);
        QCOMPARE(imulab::test::runCli({"sinefit", path, "--column", "acc_y", "--freq", "1", "--format", "csv"}).code, 2);
        const Run missing = imulab::test::runCli({"sinefit", path, "--column", "gyro_q", "--freq", "1"});
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains(QStringLiteral("gyro_q")), qPrintable(missing.err));
    }
};

QTEST_GUILESS_MAIN(TestCliSinefit)
#include "tst_cli_sinefit.moc"
