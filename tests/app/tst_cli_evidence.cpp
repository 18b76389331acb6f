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

} // namespace

class TestCliEvidence : public QObject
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
};

QTEST_GUILESS_MAIN(TestCliEvidence)
#include "tst_cli_evidence.moc"
