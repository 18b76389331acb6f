// The GUI and imulab-cli compute the Allan deviation of a stored recording the same way: the same
// τ0 (the recording's nominal rate, not the time stamps' mean step, which a gap stretches), the
// same rows, intervals, fit and region, to the last bit, and the same gap warning. The GUI side is
// procedure::computeAllanCurves, the function the Allan view's job runs; the CLI side is the binary.
#include "TestSupport.h"

#include "procedure/AllanJob.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

class TstAllanAgreement : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;

    /// Imports a simulated 100 Hz static recording, without the rows of [gapFrom, gapTo) s.
    QString importRecording(const QString &serial, double gapFrom, double gapTo)
    {
        const QString csv = m_dir.filePath(serial + QStringLiteral(".csv"));
        const auto sim = test::runCli({QStringLiteral("simulate"), QStringLiteral("--duration"), QStringLiteral("20min"),
                                       QStringLiteral("--seed"), QStringLiteral("11"), QStringLiteral("-o"), csv});
        if (sim.code != 0)
            return {};
        QFile in(csv);
        in.open(QIODevice::ReadOnly);
        QByteArray kept;
        for (const QByteArray &line : in.readAll().split('\n')) {
            bool number = false;
            const double t = line.left(line.indexOf(',')).toDouble(&number);
            if (!number || t < gapFrom || t >= gapTo)
                kept += line + '\n';
        }
        const QString gapped = test::writeFile(m_dir, serial + QStringLiteral("-gapped.csv"), kept.trimmed() + '\n');
        const auto imp = test::runCli({QStringLiteral("import"), gapped, QStringLiteral("--db"), m_db, QStringLiteral("--unit"),
                                       serial, QStringLiteral("--rate"), QStringLiteral("100")});
        return imp.code == 0 ? imp.lastLine() : QString();
    }

    void compare(const QString &id, bool expectGap)
    {
        const QString out = m_dir.filePath(QStringLiteral("allan-%1.json").arg(id));
        const auto cli = test::runCli({QStringLiteral("allan"), QStringLiteral("--db"), m_db, QStringLiteral("--recording"), id,
                                       QStringLiteral("--columns"), QStringLiteral("acc_x,gyro_z"), QStringLiteral("--estimators"),
                                       QStringLiteral("oadev"), QStringLiteral("--taus"), QStringLiteral("20"), QStringLiteral("--ci"),
                                       QStringLiteral("--fit"), QStringLiteral("--format"), QStringLiteral("json"), QStringLiteral("-o"), out});
        QVERIFY2(cli.code == 0, qPrintable(cli.err));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();

        procedure::AllanJob::Request request;
        request.databasePath = m_db;
        request.recordingId = id.toLongLong();
        request.columns = {QStringLiteral("acc_x"), QStringLiteral("gyro_z")};
        QString error;
        const auto gui = procedure::computeAllanCurves(request, {}, &error);
        QVERIFY2(gui, qPrintable(error));

        QCOMPARE(json.value(QStringLiteral("tau0")).toDouble(), 0.01); // the nominal 100 Hz
        QCOMPARE(gui->tau0, 0.01);
        // One warning, worded once, in both.
        QCOMPARE(gui->warning.isEmpty(), !expectGap);
        if (expectGap) {
            QVERIFY2(gui->warning.contains(QLatin1String("1 gap(s)")), qPrintable(gui->warning));
            // The same words after the name of the source ("recording 2" / "recording 2 in FILE").
            const QString words = gui->warning.mid(gui->warning.indexOf(QLatin1String(": ")));
            QVERIFY2(cli.err.contains(words), qPrintable(cli.err + QStringLiteral(" | ") + gui->warning));
        } else {
            QVERIFY2(!cli.err.contains(QLatin1String("gap")), qPrintable(cli.err));
        }

        const QJsonArray columns = json.value(QStringLiteral("columns")).toArray();
        QCOMPARE(columns.size(), gui->curves.size());
        for (int k = 0; k < columns.size(); ++k) {
            const QJsonObject c = columns[k].toObject();
            const auto &curve = gui->curves[k];
            QCOMPARE(c.value(QStringLiteral("name")).toString(), curve.channel);
            const QJsonArray rows = c.value(QStringLiteral("rows")).toArray();
            QCOMPARE(std::size_t(rows.size()), curve.rows.size());
            for (int i = 0; i < rows.size(); ++i) {
                const QJsonObject r = rows[i].toObject();
                const auto &g = curve.rows[std::size_t(i)];
                QCOMPARE(r.value(QStringLiteral("tau")).toDouble(), g.tau);
                QCOMPARE(r.value(QStringLiteral("dev")).toDouble(), g.dev);
                QCOMPARE(r.value(QStringLiteral("edf")).toDouble(), g.edf);
                QCOMPARE(r.value(QStringLiteral("lo")).toDouble(), g.lo);
                QCOMPARE(r.value(QStringLiteral("hi")).toDouble(), g.hi);
            }
            QVERIFY(curve.fit && curve.region);
            const QJsonObject fit = c.value(QStringLiteral("fit")).toObject();
            for (const auto &[key, value] : {std::pair{"N", curve.fit->N.value}, std::pair{"B", curve.fit->B.value},
                                             std::pair{"K", curve.fit->K.value}})
                QCOMPARE(fit.value(QLatin1String(key)).toObject().value(QStringLiteral("value")).toDouble(), value);
            const QJsonObject region = c.value(QStringLiteral("bias_instability_region")).toObject();
            QCOMPARE(region.value(QStringLiteral("tau_lo")).toDouble(), curve.region->tauLo);
            QCOMPARE(region.value(QStringLiteral("tau_hi")).toDouble(), curve.region->tauHi);
        }
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("lab.sqlite"));
    }

    void evenRecording()
    {
        const QString id = importRecording(QStringLiteral("EVEN-1"), -1, -1);
        QVERIFY(!id.isEmpty());
        compare(id, false);
    }

    // 30 s missing out of 20 min: the mean time step is 2.5 % longer than the device's period, so
    // a τ0 from the time stamps would shift every τ (the GUI's old rule).
    void recordingWithAGap()
    {
        const QString id = importRecording(QStringLiteral("GAP-1"), 300, 330);
        QVERIFY(!id.isEmpty());
        compare(id, true);
    }
};

QTEST_GUILESS_MAIN(TstAllanAgreement)
#include "tst_allan_agreement.moc"
