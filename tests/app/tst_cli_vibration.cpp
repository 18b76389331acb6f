// imulab-cli vibration profile, as the real binary: the JSON keys (a contract), the paper preset's
// figures and warning, a custom --asd table, a control spectrum, the text output with units, and
// exit code 2 for a wrong command line.
#include "TestSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using Run = imulab::test::CliRun;
using imulab::test::runCli;

namespace {
QJsonObject jsonOf(const Run &r) { return QJsonDocument::fromJson(r.out.toUtf8()).object(); }
bool near(double a, double b, double rel) { return std::abs(a - b) <= rel * std::abs(b); }
} // namespace

class TestCliVibration : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void contractKeys()
    {
        const Run r = runCli({"vibration", "profile", "--preset", "paper-functional", "--format", "json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = jsonOf(r);
        for (const char *key : {"grms", "bands", "velocity_rms", "displacement_rms", "sweep_times", "warnings"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QVERIFY(o.value("grms").isDouble());
        QVERIFY(o.value("velocity_rms").isDouble());
        QVERIFY(o.value("displacement_rms").isDouble());
        const QJsonArray bands = o.value("bands").toArray();
        QCOMPARE(bands.size(), 3);
        for (const char *key : {"f_lo", "f_hi", "grms"})
            QVERIFY2(bands[1].toObject().value(QLatin1String(key)).isDouble(), key);
        QCOMPARE(bands[1].toObject().value("f_lo").toDouble(), 300.0);
        QCOMPARE(bands[1].toObject().value("f_hi").toDouble(), 400.0);
        QVERIFY(near(bands[1].toObject().value("grms").toDouble(), std::sqrt(17.2), 1e-12));
        const QJsonArray times = o.value("sweep_times").toArray();
        QCOMPARE(times.size(), 4);
        QVERIFY(near(times[0].toDouble(), 1985 / 3.684, 1e-12));
        QVERIFY(near(times[1].toDouble(), 15 / 0.067, 1e-12));
        QVERIFY(near(o.value("grms").toDouble(), std::sqrt(119.9), 1e-12));
        QVERIFY(near(o.value("grms_broadband").toDouble(), std::sqrt(79.4), 1e-12));
        QVERIFY(o.value("displacement_rms").toDouble() > 0.49e-3 && o.value("displacement_rms").toDouble() < 0.51e-3);
    }

    void paperPresetHasBothSectionsAndTheWarning()
    {
        const Run r = runCli({"vibration", "profile", "--preset", "paper", "--format", "json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = jsonOf(r);
        // At the top: the governing (endurance) section; every section under "profiles".
        QCOMPARE(o.value("profile").toString(), QStringLiteral("paper-endurance"));
        QVERIFY(near(o.value("grms").toDouble(), std::sqrt(148.1), 1e-12));
        QCOMPARE(o.value("profiles").toArray().size(), 2);
        QCOMPARE(o.value("profiles").toArray()[0].toObject().value("profile").toString(), QStringLiteral("paper-functional"));
        const QString warnings = o.value("warnings").toVariant().toStringList().join('\n');
        QVERIFY2(warnings.contains("paper-endurance: broadband 15 Hz–2000 Hz at 0.1 Hz/s"), qPrintable(warnings));
        QVERIFY2(warnings.contains("paper-functional: broadband"), qPrintable(warnings));
        // Stored as given.
        QCOMPARE(o.value("definition").toObject().value("broadband_sweep_rate_hz_per_s").toDouble(), 0.1);
        // Said on standard error too.
        QVERIFY2(r.err.contains("warning: paper-endurance: broadband"), qPrintable(r.err));
        // No profile option: the paper's.
        const Run d = runCli({"vibration", "profile", "--format", "json"});
        QCOMPARE(d.code, 0);
        QCOMPARE(jsonOf(d).value("profile").toString(), QStringLiteral("paper-endurance"));
    }

    void customAsdAndBands()
    {
        // −3 dB/oct exactly (n = −1) from 100 to 400 Hz: 4·ln 4 g².
        const Run r = runCli({"vibration", "profile", "--asd", "100:0.04,400:0.01", "--band", "100:200", "--format", "json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = jsonOf(r);
        QVERIFY(near(o.value("grms").toDouble(), std::sqrt(4 * std::log(4.0)), 1e-13));
        QCOMPARE(o.value("bands").toArray().size(), 1);
        QVERIFY(near(o.value("bands").toArray()[0].toObject().value("grms").toDouble(), std::sqrt(4 * std::log(2.0)), 1e-13));
        QCOMPARE(o.value("sweep_times").toArray().size(), 0);
        QCOMPARE(o.value("warnings").toArray().size(), 0);
    }

    void textCarriesUnits()
    {
        const Run r = runCli({"vibration", "profile", "--preset", "paper-endurance"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char *s :
             {"12.17 g rms", "8.911 g rms", "band 300 Hz–400 Hz", "5.158 g rms", "m/s rms", "mm rms", "3σ peak-to-peak",
              "19850 s one way", "alarm ±3 dB, abort ±6 dB; g-rms ±10 %", "warning: broadband"})
            QVERIFY2(r.out.contains(QString::fromUtf8(s)), qPrintable(QString::fromUtf8(s) + "\n" + r.out));
    }

    void controlSpectrum()
    {
        QByteArray csv = "# f, ASD\nf;asd\n";
        for (int f = 20; f <= 2000; f += 20)
            csv += QByteArray::number(f) + ';' + (f == 620 ? "0.004" : "0.04") + '\n';
        const QString path = imulab::test::writeFile(m_dir, "control.csv", csv);
        const Run r = runCli({"vibration", "profile", "--asd", "20:0.04,2000:0.04", "--control", path, "--format", "json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject c = jsonOf(r).value("control").toObject();
        QCOMPARE(c.value("lines").toInt(), 100);
        QCOMPARE(c.value("abort_lines").toInt(), 1);
        QCOMPARE(c.value("alarm_lines").toInt(), 0);
        QVERIFY(c.value("grms_within").toBool());
        const QJsonObject bad = c.value("out_of_tolerance").toArray().first().toObject();
        QCOMPARE(bad.value("f_hz").toDouble(), 620.0);
        QCOMPARE(bad.value("line").toInt(), 33); // comment, header, then 20 Hz on line 3
        QVERIFY(near(bad.value("deviation_db").toDouble(), -10.0, 1e-12));
        const Run text = runCli({"vibration", "profile", "--asd", "20:0.04,2000:0.04", "--control", path});
        QVERIFY2(text.out.contains("line 33: 620 Hz, 0.004 g²/Hz, -10.00 dB (beyond abort)"), qPrintable(text.out));
        // A bad row: the file is refused with its line, exit 1.
        const QString broken = imulab::test::writeFile(m_dir, "broken.csv", "f,asd\n20,0.04\n10,0.04\n");
        const Run b = runCli({"vibration", "profile", "--asd", "20:0.04,2000:0.04", "--control", broken});
        QCOMPARE(b.code, 1);
        QVERIFY2(b.err.contains(broken + ":3: 10 Hz does not follow 20 Hz"), qPrintable(b.err));
        // Two sections and one control: which one?
        QCOMPARE(runCli({"vibration", "profile", "--preset", "paper", "--control", path}).code, 2);
    }

    void usageErrors()
    {
        const struct
        {
            QStringList args;
            const char *message;
        } cases[] = {
            {{"vibration", "profile", "--asd", "20:0.04,2000"}, "--asd: item 2, '2000'"},
            {{"vibration", "profile", "--asd", "20:0.04,10:0.04"}, "--asd: breakpoint 2: 10 Hz does not follow 20 Hz"},
            {{"vibration", "profile", "--asd", "20:0.04,80:-1"}, "is not positive"},
            {{"vibration", "profile", "--preset", "milstd"}, "--preset: 'milstd' is not one of"},
            {{"vibration", "profile", "--preset", "paper", "--asd", "20:1,30:1"}, "give one of --preset, --asd and --profile"},
            {{"vibration", "profile", "--band", "400:300"}, "--band: '400:300'"},
            {{"vibration", "profile", "--format", "xml"}, "--format: 'xml'"},
            {{"vibration", "profile", "--duration", "soon"}, "--duration"},
            {{"vibration", "shake"}, "'shake' is not one of profile"},
            {{"vibration"}, "say what to do"},
        };
        for (const auto &c : cases) {
            const Run r = runCli(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + ": " + QString::number(r.code) + " " + r.err));
            QVERIFY2(r.err.contains(QString::fromUtf8(c.message)), qPrintable(c.args.join(' ') + ": " + r.err));
        }
    }

    void profileFromJsonFile()
    {
        const Run r = runCli({"vibration", "profile", "--preset", "paper-functional", "--format", "json"});
        const QJsonObject definition = jsonOf(r).value("definition").toObject();
        const QString path = imulab::test::writeFile(m_dir, "p.json", QJsonDocument(definition).toJson());
        const Run back = runCli({"vibration", "profile", "--profile", path, "--duration", "5h", "--format", "json"});
        QVERIFY2(back.code == 0, qPrintable(back.err));
        QCOMPARE(jsonOf(back).value("grms").toDouble(), jsonOf(r).value("grms").toDouble());
        QCOMPARE(jsonOf(back).value("section_duration_s").toDouble(), 18000.0);
        const QString bad = imulab::test::writeFile(m_dir, "bad.json", "{\"breakpoints\": [{\"f_hz\": 20}]}");
        const Run b = runCli({"vibration", "profile", "--profile", bad});
        QCOMPARE(b.code, 1);
        QVERIFY2(b.err.contains("'asd_g2_per_hz' is missing"), qPrintable(b.err));
    }
};

QTEST_GUILESS_MAIN(TestCliVibration)
#include "tst_cli_vibration.moc"
