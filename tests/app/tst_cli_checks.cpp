// Runs the real imulab-cli on the checks that must agree between commands and the figures they must
// not make up (issue 13, "Evidence you can trust"): one test, or a few, per numbered item.
#include "TestSupport.h"
#include "sim/PoseSequence.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/SessionRepository.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"

#include <QDateTime>
#include <QDir>
#include <QProcess>
#include <QStandardPaths>
#include <QFile>
#include <QFileDevice>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>

#include <cmath>
#include <unistd.h>

using namespace imulab;

using Run = test::CliRun;

namespace {

Run cli(const QStringList &args) { return test::runCli(args); }

QByteArray contents(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The numbers of one CSV row, by header name.
QMap<QString, double> row(const QByteArray &csv, int index)
{
    const QList<QByteArray> lines = csv.split('\n');
    const QList<QByteArray> head = lines.value(0).trimmed().split(',');
    const QList<QByteArray> f = lines.value(index + 1).trimmed().split(',');
    QMap<QString, double> out;
    for (int i = 0; i < head.size() && i < f.size(); ++i)
        out.insert(QString::fromLatin1(head[i]), f[i].toDouble());
    return out;
}

QJsonObject json(const Run &r) { return QJsonDocument::fromJson(r.out.toUtf8()).object(); }

/// The virtual paper unit through `dwells` (20 s each after 40 s on the first), 3 s turns, as simulate's CSV.
void writePoses(const QString &path, const std::vector<sim::Pose> &poses)
{
    sim::PoseSequence seq;
    seq.transition = 3;
    for (const auto &p : poses)
        seq.dwells.push_back({p, seq.dwells.empty() ? 40.0 : 20.0});
    sim::VirtualImu imu(*sim::preset(QStringLiteral("paper")), sim::Environment::torino(), 4);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QTextStream out(&f);
    out << "t,acc_x,acc_y,acc_z\n";
    sim::runSequence(imu, seq, 100, [&](const SampleBlock &b) {
        for (std::size_t i = 0; i < b.size(); ++i)
            out << QString::asprintf("%.2f,%.7f,%.7f,%.7f\n", b.t[i], b.acc[0][i], b.acc[1][i], b.acc[2][i]);
        return true;
    });
}

} // namespace

class TestCliChecks : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString write(const QString &name, const QByteArray &text) { return test::writeFile(m_dir, name, text); }
    QString path(const QString &name) const { return m_dir.filePath(name); }

    /// A 100 Hz static table with `cell` as acc_y of data row `at` (0-based).
    QByteArray tableWith(const QByteArray &cell, int at, char sep = ',') const
    {
        QByteArray text = QByteArray("t") + sep + "acc_x" + sep + "acc_y" + sep + "acc_z\n";
        for (int i = 0; i < 200; ++i) {
            const QByteArray y = i == at ? cell : QByteArray::number(0.001 * (i % 7), 'f', 4);
            text += QByteArray::number(0.01 * i, 'f', 2) + sep + QByteArray::number(0.002 * (i % 5), 'f', 4) + sep + y + sep +
                    QByteArray::number(9.8 + 0.001 * (i % 3), 'f', 4) + '\n';
        }
        return text;
    }

private Q_SLOTS:
    // 12. A cell that is not a number is the same error in the first data row as in row 52, for every
    //     command that reads a table; a decimal comma says so.
    void aNonNumericCellIsOneErrorWhereverItSits_data()
    {
        QTest::addColumn<QByteArray>("cell");
        QTest::addColumn<int>("at");
        QTest::addColumn<char>("sep");
        QTest::addColumn<QString>("message");
        QTest::newRow("abc in row 1") << QByteArray("abc") << 0 << ',' << "row 1, column 'acc_y': 'abc' is not a number";
        QTest::newRow("abc in row 52") << QByteArray("abc") << 51 << ',' << "row 52, column 'acc_y': 'abc' is not a number";
        QTest::newRow("decimal comma in row 1") << QByteArray("-0,0501") << 0 << ';' << "the decimal separator is a point ('-0.0501')";
        QTest::newRow("decimal comma in row 52") << QByteArray("-0,0501") << 51 << ';' << "the decimal separator is a point ('-0.0501')";
    }
    void aNonNumericCellIsOneErrorWhereverItSits()
    {
        QFETCH(QByteArray, cell);
        QFETCH(int, at);
        QFETCH(char, sep);
        QFETCH(QString, message);
        const QString file = write(QStringLiteral("cell-%1-%2.csv").arg(at).arg(int(sep)), tableWith(cell, at, sep));
        const QString line = QStringLiteral("%1:%2: ").arg(file).arg(at + 2); // the header is line 1
        const QString db = path(QStringLiteral("cells.sqlite"));
        for (const QStringList &args : {QStringList{"allan", file}, QStringList{"calibrate", file, "--method", "norm"},
                                        QStringList{"import", "--db", db, "--unit", "U-12", file}}) {
            const Run r = cli(args);
            QVERIFY2(r.code == 1, qPrintable(args.first() + QLatin1String(": ") + r.err));
            QCOMPARE(r.errLines(), 1);
            QVERIFY2(r.err.contains(line + (message.startsWith(QLatin1String("row")) ? message : QString())), qPrintable(r.err));
            QVERIFY2(r.err.contains(message), qPrintable(r.err));
        }
    }

    // 13. convert --protocol text reads simulate's and export's own CSV as what they are: SI, with the
    //     header mapped, not counted as an unknown message.
    void convertReadsSimulateAndExportHeadersInTheirUnits()
    {
        const QString sim = path(QStringLiteral("sim13.csv"));
        QCOMPARE(cli({"simulate", "--duration", "2s", "--seed", "3", "-o", sim}).code, 0);
        const QString db = path(QStringLiteral("conv.sqlite"));
        const Run imported = cli({"import", "--db", db, "--unit", "U-13", sim});
        QVERIFY2(imported.code == 0, qPrintable(imported.err));
        const QString exported = path(QStringLiteral("exp13.csv"));
        QCOMPARE(cli({"export", "--db", db, "--recording", imported.lastLine(), "-o", exported}).code, 0);
        QVERIFY(contents(exported).startsWith("t [s],acc_x [m/s^2]"));

        const auto original = row(contents(sim), 10);
        for (const QString &input : {sim, exported}) {
            const QString out = input + QStringLiteral(".converted.csv");
            const Run r = cli({"convert", "--protocol", "text", input, "-o", out});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QVERIFY2(r.err.contains(QLatin1String(" 0 unknown messages, 0 malformed")), qPrintable(r.err));
            const auto converted = row(contents(out), 10);
            for (const char *c : {"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"})
                QVERIFY2(std::abs(converted.value(QLatin1String(c)) - original.value(QLatin1String(c))) < 1e-6,
                         qPrintable(QStringLiteral("%1 %2: %3, simulate wrote %4").arg(input, QLatin1String(c))
                                        .arg(converted.value(QLatin1String(c))).arg(original.value(QLatin1String(c)))));
        }
        // A unit given on the command line still applies to a header without one.
        const Run g = cli({"convert", "--protocol", "text", "--acc-unit", "g", sim, "-o", path(QStringLiteral("g13.csv"))});
        QCOMPARE(g.code, 0);
        const double accZ = row(contents(path(QStringLiteral("g13.csv"))), 10).value(QStringLiteral("acc_z"));
        QVERIFY2(std::abs(accZ / original.value(QStringLiteral("acc_z")) - 9.80665) < 1e-6, qPrintable(QString::number(accZ)));
    }

    // 14. The same kind of wrong input is the same answer everywhere: a broken time column is exit 1 for
    //     calibrate as for allan and import; a wrong option value is exit 2 with one line.
    void wrongTimeAndWrongOptionValuesAreTheSameEverywhere_data()
    {
        QTest::addColumn<QByteArray>("times");
        QTest::newRow("repeated t") << QByteArray("0.02");
        QTest::newRow("backward t") << QByteArray("0.005");
    }
    void wrongTimeAndWrongOptionValuesAreTheSameEverywhere()
    {
        QFETCH(QByteArray, times);
        QByteArray text = tableWith("0.001", 0);
        text.replace("\n0.03,", "\n" + times + ","); // row 4: t equal to, or before, row 3's 0.02
        const QString file = write(QStringLiteral("time-%1.csv").arg(QString::fromLatin1(times)), text);
        const QString db = path(QStringLiteral("time.sqlite"));
        for (const QStringList &args : {QStringList{"calibrate", file, "--method", "norm"}, QStringList{"allan", file},
                                        QStringList{"import", "--db", db, "--unit", "U-14", file}}) {
            const Run r = cli(args);
            QVERIFY2(r.code == 1, qPrintable(args.first() + QLatin1String(": ") + r.err));
            QCOMPARE(r.errLines(), 1);
            QVERIFY2(r.err.contains(file + QLatin1String(":5: time does not increase")), qPrintable(r.err));
        }
    }
    void optionValuesOutOfRangeAreCommandLineErrors_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("sessions --status") << QStringList{"sessions", "--status", "foo"} << "--status: 'foo'";
        QTest::newRow("recordings --status") << QStringList{"recordings", "--status", "foo"} << "--status: 'foo'";
        QTest::newRow("import --acc-unit") << QStringList{"import", "--unit", "U", "--acc-unit", "furlong", "TABLE"} << "--acc-unit: 'furlong'";
        QTest::newRow("import --gyro-unit") << QStringList{"import", "--unit", "U", "--gyro-unit", "rpm", "TABLE"} << "--gyro-unit: 'rpm'";
        QTest::newRow("allan --columns 99") << QStringList{"allan", "TABLE", "--columns", "99"} << "--columns:";
        QTest::newRow("allan --columns name") << QStringList{"allan", "TABLE", "--columns", "gyro_q"} << "no column 'gyro_q'";
        QTest::newRow("position and sequence") << QStringList{"simulate", "--position", "+x", "--sequence", "+x:1s,-x:1s"}
                                               << "--position or --sequence";
        QTest::newRow("allan --tau0 1e-200") << QStringList{"allan", "TABLE", "--tau0", "1e-200"} << "--tau0: '1e-200'";
        QTest::newRow("allan --rate 1e300") << QStringList{"allan", "TABLE", "--rate", "1e300"} << "--rate: '1e300'";
    }
    void optionValuesOutOfRangeAreCommandLineErrors()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString table = write(QStringLiteral("ok14.csv"), tableWith("0.001", 0));
        args.replaceInStrings(QStringLiteral("TABLE"), table);
        if (args.first() != QLatin1String("allan") && args.first() != QLatin1String("simulate"))
            args << QStringLiteral("--db") << path(QStringLiteral("options.sqlite")); // never the user's database
        const Run r = cli(args);
        QVERIFY2(r.code == 2, qPrintable(QString::number(r.code) + QLatin1Char(' ') + r.err + r.out));
        QCOMPARE(r.errLines(), 1);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!r.out.contains(QLatin1String("nan")));
    }

    // 15. Six axis-aligned faces do not constrain the norm fit's misalignment: it says so on stderr and
    //     in the JSON instead of printing an angle as if it were measured; poses in between do not warn.
    void normFitWarnsWhenSixFacesCannotConstrainIt()
    {
        const QString six = path(QStringLiteral("six15.csv"));
        QCOMPARE(cli({"simulate", "--sequence", "+z:40s,+x:20s,-x:20s,+y:20s,-y:20s,+z:20s,-z:20s,+x:20s,-x:20s,+y:20s,-y:20s,-z:20s",
                      "--transition", "3s", "--seed", "4", "-o", six}).code, 0);
        const Run r = cli({"calibrate", six, "--method", "norm"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        const QJsonArray warnings = o.value(QStringLiteral("warnings")).toArray();
        QCOMPARE(warnings.size(), 1);
        QVERIFY2(warnings[0].toString().contains(QLatin1String("only 6 of the 9 parameters")), qPrintable(warnings[0].toString()));
        QVERIFY2(r.err.contains(QLatin1String("warning: ") + warnings[0].toString()), qPrintable(r.err));
        QCOMPARE(o.value(QStringLiteral("pose_constraint")).toObject().value(QStringLiteral("rank")).toInt(), 6);

        // Six faces level and six tilted 30° East, 20° North: twelve attitudes, every parameter constrained.
        std::vector<sim::Pose> poses{sim::Pose{sim::Face::ZUp}};
        for (double tilt : {0.0, 1.0})
            for (sim::Face face : sim::kAllFaces)
                poses.push_back(sim::Pose{face, tilt * 30 * M_PI / 180, tilt * 20 * M_PI / 180, 0});
        const QString tumble = path(QStringLiteral("tumble15.csv"));
        writePoses(tumble, poses);
        const Run t = cli({"calibrate", tumble, "--method", "norm"});
        QVERIFY2(t.code == 0, qPrintable(t.err));
        const QJsonObject to = json(t);
        QCOMPARE(to.value(QStringLiteral("pose_constraint")).toObject().value(QStringLiteral("rank")).toInt(), 9);
        QVERIFY(!to.contains(QStringLiteral("warnings")));
        QVERIFY2(!t.err.contains(QLatin1String("warning")), qPrintable(t.err));
    }

    // 16. Messages that say what is true, times that match the data, no duplicate import, no binary noise.
    void migratingAnEmptyFileNamesNoMissingBackup()
    {
        const QString empty = write(QStringLiteral("empty.sqlite"), QByteArray());
        // Not a lab database, and migrating must not make it one (only recording and importing create one).
        const Run r = cli({"db", "migrate", "--db", empty});
        QVERIFY2(r.code == 1, qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("kept as")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("empty file")), qPrintable(r.err));
        QCOMPARE(QFileInfo(empty).size(), 0);
    }
    void tooFewSamplesCountsTheRowsGiven()
    {
        const Run two = cli({"allan", write(QStringLiteral("two.csv"), "t,x\n0,1\n1,2\n")});
        QCOMPARE(two.code, 1);
        QVERIFY2(two.err.contains(QLatin1String("2 samples are too few for oadev")), qPrintable(two.err));
        const Run one = cli({"allan", write(QStringLiteral("one.csv"), "x\n1\n"), "--rate", "1"});
        QCOMPARE(one.code, 1);
        QVERIFY2(one.err.contains(QLatin1String("1 sample is too few")), qPrintable(one.err));
        QVERIFY(!one.err.contains(QLatin1String("1 samples")));
    }
    void databaseOpenMessagesSayWhatIsWrongOnce()
    {
        const QString notDb = write(QStringLiteral("notes.sqlite"), QByteArray("these are my notes, not a database\n").repeated(200));
        for (const QStringList &args : {QStringList{"units", "--db", notDb}, QStringList{"allan", "--db", notDb, "--recording", "1"},
                                        QStringList{"calibrate", "--db", notDb, "--recording", "1"}}) {
            const Run r = cli(args);
            QCOMPARE(r.code, 1);
            QCOMPARE(r.errLines(), 1);
            QVERIFY2(r.err.count(notDb) == 1, qPrintable(r.err));
        }
    }
    void aReadOnlyFolderIsNotCalledAnUnreadableDatabase()
    {
        // A folder its user cannot write to. Root writes anywhere, so as root the CLI runs as nobody.
        QTemporaryDir base;
        QVERIFY(QFile::setPermissions(base.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner |
                                                       QFileDevice::ReadOther | QFileDevice::ExeOther));
        const QString folder = base.filePath(QStringLiteral("ro"));
        QVERIFY(QDir().mkpath(folder));
        const QString db = folder + QStringLiteral("/lab.sqlite");
        QCOMPARE(cli({"simulate", "--db", db, "--unit", "U-16", "--duration", "1s"}).code, 0);
        QVERIFY(!QFile::exists(db + QStringLiteral("-shm")));
        QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner | QFileDevice::ReadOther |
                                                  QFileDevice::ExeOther));
        QFile::setPermissions(db, QFileDevice::ReadOwner | QFileDevice::ReadOther);
        QString program = QStringLiteral(IMULAB_CLI_PATH);
        QStringList args{QStringLiteral("recordings"), QStringLiteral("--db"), db};
        if (::geteuid() == 0) {
            if (QStandardPaths::findExecutable(QStringLiteral("setpriv")).isEmpty())
                QSKIP("running as root without setpriv: no user for whom a folder is read-only");
            args = QStringList{QStringLiteral("--reuid=65534"), QStringLiteral("--regid=65534"), QStringLiteral("--clear-groups"),
                               program} + args;
            program = QStringLiteral("setpriv");
        }
        QProcess p;
        p.start(program, args);
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        QCOMPARE(p.exitCode(), 1);
        QCOMPARE(int(err.count(QLatin1Char('\n'))), 1);
        QVERIFY2(!err.contains(QLatin1String("not a readable SQLite database")), qPrintable(err));
        QVERIFY2(err.contains(QLatin1String("its folder ") + folder + QLatin1String(" is not writable")), qPrintable(err));
    }
    void simulatedRecordingsSpanTheirData()
    {
        const QString db = path(QStringLiteral("times.sqlite"));
        QCOMPARE(cli({"simulate", "--db", db, "--unit", "U-16", "--duration", "600s", "--rate", "50"}).code, 0);
        const QJsonArray list = QJsonDocument::fromJson(cli({"recordings", "--db", db, "--format", "json"}).out.toUtf8()).array();
        QCOMPARE(list.size(), 1);
        const QJsonObject rec = list[0].toObject();
        const QDateTime start = QDateTime::fromString(rec.value(QStringLiteral("start")).toString(), Qt::ISODateWithMs);
        const QDateTime end = QDateTime::fromString(rec.value(QStringLiteral("end")).toString(), Qt::ISODateWithMs);
        QVERIFY(start.isValid() && end.isValid());
        QVERIFY2(std::abs(start.msecsTo(end) / 1000.0 - 599.98) < 0.01, qPrintable(QString::number(start.msecsTo(end))));
        QVERIFY2(end <= QDateTime::currentDateTimeUtc(), qPrintable(end.toString(Qt::ISODateWithMs)));
    }
    void anInterruptedSimulationDoesNotEndInTheFuture()
    {
        const QString db = path(QStringLiteral("interrupted.sqlite"));
        QCOMPARE(cli({"simulate", "--db", db, "--unit", "U-16", "--duration", "60s"}).code, 0);
        {
            // A writer that died: the recording still open, as the store finds it after kill -9.
            QString error;
            auto c = store::Connection::open(db, {}, &error);
            QVERIFY2(c, qPrintable(error));
            store::Statement reopen(c->db(), QStringLiteral("UPDATE recordings SET status = 'recording', ended_at = NULL"));
            QVERIFY(reopen.exec());
        }
        const Run check = cli({"recordings", "--db", db, "--format", "json"});
        QVERIFY2(check.code == 0, qPrintable(check.err));
        const QJsonObject rec = QJsonDocument::fromJson(check.out.toUtf8()).array()[0].toObject();
        QCOMPARE(rec.value(QStringLiteral("status")).toString(), QStringLiteral("interrupted"));
        const QDateTime start = QDateTime::fromString(rec.value(QStringLiteral("start")).toString(), Qt::ISODateWithMs);
        const QDateTime end = QDateTime::fromString(rec.value(QStringLiteral("end")).toString(), Qt::ISODateWithMs);
        QVERIFY2(end <= QDateTime::currentDateTimeUtc(), qPrintable(end.toString(Qt::ISODateWithMs)));
        QVERIFY2(std::abs(start.msecsTo(end) / 1000.0 - 59.99) < 0.01, qPrintable(QString::number(start.msecsTo(end))));
    }
    void importingTheSameSessionTwiceIsRefused()
    {
        const QString lab = path(QStringLiteral("twice-a.sqlite")), other = path(QStringLiteral("twice-b.sqlite"));
        QCOMPARE(cli({"simulate", "--db", lab, "--unit", "S-16", "--duration", "2s"}).code, 0);
        {
            QString error;
            auto c = store::Connection::open(lab, {}, &error);
            QVERIFY2(c, qPrintable(error));
            store::Session s;
            s.unitId = store::UnitRepository(c->db(), QStringLiteral("t")).bySerial(QStringLiteral("S-16"))->id;
            QVERIFY(store::SessionRepository(c->db(), QStringLiteral("t")).add(s, &error));
            store::Statement attach(c->db(), QStringLiteral("UPDATE recordings SET session_id = ?"));
            QVERIFY(attach.exec({s.id}));
        }
        const QString carrier = path(QStringLiteral("twice.imulab"));
        QCOMPARE(cli({"export", "--db", lab, "--session", "1", "-o", carrier}).code, 0);
        const Run first = cli({"import", "--db", other, carrier});
        QVERIFY2(first.code == 0, qPrintable(first.err));
        const Run second = cli({"import", "--db", other, carrier});
        QCOMPARE(second.code, 1);
        QCOMPARE(second.errLines(), 1);
        QVERIFY2(second.err.contains(QLatin1String("already in this lab database")), qPrintable(second.err));
        QVERIFY2(second.err.contains(QLatin1String("recording ") + first.lastLine()), qPrintable(second.err));
        const QJsonArray sessions = QJsonDocument::fromJson(cli({"sessions", "--db", other, "--format", "json"}).out.toUtf8()).array();
        QCOMPARE(sessions.size(), 1);
    }
    void listingsPrintDurationsWithoutBinaryNoise()
    {
        const QString db = path(QStringLiteral("durations.sqlite"));
        QCOMPARE(cli({"simulate", "--db", db, "--unit", "U-16", "--duration", "2.97s"}).code, 0);
        const Run r = cli({"recordings", "--db", db});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QStringLiteral("\r\n"));
        const QStringList head = lines[0].split(QLatin1Char(','));
        const QStringList fields = lines[1].split(QLatin1Char(','));
        QCOMPARE(fields[head.indexOf(QStringLiteral("duration"))], QStringLiteral("2.97"));
    }

    // 17. lsq reports the gyroscope bias and g-sensitivity the docs promise, equal to six's on six faces.
    void leastSquaresReportsTheGyroFigures()
    {
        const QString six = path(QStringLiteral("six17.csv"));
        QCOMPARE(cli({"simulate", "--sequence", "+x:20s,-x:20s,+y:20s,-y:20s,+z:20s,-z:20s", "--transition", "5s", "--seed", "9",
                      "--set", "gyro.bias=0.001,-0.002,0.003", "-o", six}).code, 0);
        const Run s = cli({"calibrate", six, "--latitude", "45.06"});
        const Run l = cli({"calibrate", six, "--method", "lsq", "--latitude", "45.06"});
        QVERIFY2(s.code == 0 && l.code == 0, qPrintable(s.err + l.err));
        const QJsonObject so = json(s), lo = json(l);
        for (const char *key : {"gyro_bias", "gyro_g_sensitivity", "gyro_unit", "gyro_g_sensitivity_unit", "earth_rate_removed"})
            QVERIFY2(lo.contains(QLatin1String(key)), key);
        QCOMPARE(lo.value(QStringLiteral("gyro_unit")), so.value(QStringLiteral("gyro_unit")));
        const QJsonArray b = lo.value(QStringLiteral("gyro_bias")).toArray(), sb = so.value(QStringLiteral("gyro_bias")).toArray();
        for (int i = 0; i < 3; ++i) {
            // Six pools the samples, lsq weighs the poses alike (the -z pose is 5 % longer): equal to
            // well under the 0.2 mrad/s spread of the bias itself.
            QVERIFY2(std::abs(b[i].toDouble()) > 1e-3, qPrintable(QString::number(b[i].toDouble())));
            QVERIFY2(std::abs(b[i].toDouble() - sb[i].toDouble()) < 1e-5, qPrintable(QString::number(b[i].toDouble())));
        }
        const QJsonArray G = lo.value(QStringLiteral("gyro_g_sensitivity")).toArray();
        const QJsonArray sG = so.value(QStringLiteral("gyro_g_sensitivity")).toArray();
        QCOMPARE(G.size(), 3);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                QVERIFY2(std::abs(G[r].toArray()[c].toDouble() - sG[r].toArray()[c].toDouble()) < 1e-12,
                         qPrintable(QStringLiteral("G(%1,%2)").arg(r).arg(c)));
    }
};

QTEST_GUILESS_MAIN(TestCliChecks)
#include "tst_cli_checks.moc"
