#include "TestSupport.h"
#include "text/TextTable.h"

#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

class TestTextTable : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString write(const QByteArray &text)
    {
        static int n = 0;
        return imulab::test::writeFile(m_dir, QStringLiteral("t%1.txt").arg(++n), text);
    }

private Q_SLOTS:
    void readsHeaderCommentsAndDelimiters_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::newRow("comma") << QByteArray("# a comment\nt,acc_x\n0,1.5\n0.01,-2e-3 # trailing\n");
        QTest::newRow("tab") << QByteArray("t\tacc_x\r\n0\t1.5\r\n0.01\t-2e-3\r\n");
        QTest::newRow("spaces") << QByteArray("  t   acc_x\n\n 0  1.5\n0.01   -2e-3\n");
        QTest::newRow("semicolon") << QByteArray("t;acc_x\n0;1.5\n0.01;-2e-3");
    }
    void readsHeaderCommentsAndDelimiters()
    {
        QFETCH(QByteArray, text);
        QString error;
        const auto t = imulab::text::readTextTable(write(text), {}, &error);
        QVERIFY2(t, qPrintable(error));
        QVERIFY(t->hasHeader);
        QCOMPARE(t->rowCount(), std::size_t(2));
        QCOMPARE(t->find(QStringLiteral("ACC_X")), 1);
        QCOMPARE(t->find(QStringLiteral("2")), 1);
        QCOMPARE(t->columns[1].values, (std::vector<double>{1.5, -2e-3}));
    }

    void withoutHeaderColumnsAreNumbered()
    {
        QString error;
        const auto t = imulab::text::readTextTable(write("1 2 3\n4 5 6\n"), {}, &error);
        QVERIFY(t);
        QVERIFY(!t->hasHeader);
        QCOMPARE(t->columns[2].name, QStringLiteral("3"));
        QCOMPARE(t->columns[2].values.back(), 6.0);
        QCOMPARE(t->lineOfRow, (std::vector<qint64>{1, 2}));
    }

    void keepsTextColumnsAndSelectedColumnsOnly()
    {
        QString error;
        imulab::text::TextTableOptions o;
        o.keep = {QStringLiteral("label"), QStringLiteral("acc_z")};
        const auto t = imulab::text::readTextTable(write("acc_x,acc_z,label\n1,2,+x\n3,4,-x\n"), o, &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->columns.size(), std::size_t(2));
        QVERIFY(!t->columns[0].numeric);
        QCOMPARE(t->columns[0].text, (QStringList{"+x", "-x"}));
        QCOMPARE(t->columns[1].values, (std::vector<double>{2, 4}));
        QCOMPARE(t->find(QStringLiteral("2")), 1); // file position 2 is acc_z
    }

    void rejectsBadInputWithFileAndLine_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("what");
        QTest::newRow("empty") << QByteArray("") << QString() << "no data";
        QTest::newRow("only header") << QByteArray("t,x\n# nothing\n") << QString() << "no data rows";
        QTest::newRow("nan") << QByteArray("t,x\n0,1\n1,nan\n") << ":3:" << "not a finite number";
        QTest::newRow("inf") << QByteArray("t,x\n0,inf\n") << ":2:" << "not a finite number";
        QTest::newRow("overflow") << QByteArray("t,x\n0,1e999\n") << ":2:" << "not a finite number";
        QTest::newRow("text in numbers") << QByteArray("t,x\n0,1\n1,abc\n") << ":3:" << "row 2, column 'x': 'abc' is not a number";
        QTest::newRow("text above numbers") << QByteArray("t,x\n0,abc\n1,2\n") << ":2:"
                                            << "row 1, column 'x': 'abc' is not a number (the column holds numbers from row 2)";
        QTest::newRow("decimal comma") << QByteArray("t;x\n0;-0,0501\n") << ":2:" << "the decimal separator is a point ('-0.0501')";
        QTest::newRow("decimal commas only") << QByteArray("0,5;-0,0501\n1,5;2,0\n") << ":1:" << "row 1, column '1': '0,5'";
        QTest::newRow("ragged") << QByteArray("t,x\n0,1\n1,2,3\n") << ":3:" << "3 fields, expected 2";
    }
    void rejectsBadInputWithFileAndLine()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, where);
        QFETCH(QString, what);
        QString error;
        const QString path = write(text);
        QVERIFY(!imulab::text::readTextTable(path, {}, &error));
        QVERIFY2(error.startsWith(path), qPrintable(error));
        QVERIFY2(error.contains(where) && error.contains(what), qPrintable(error));
    }

    void rejectsAnUnknownColumnAndAMissingFile()
    {
        QString error;
        imulab::text::TextTableOptions o;
        o.keep = {QStringLiteral("gyro_q")};
        QVERIFY(!imulab::text::readTextTable(write("a,b\n1,2\n"), o, &error));
        QVERIFY2(error.contains(QLatin1String("no column 'gyro_q'")), qPrintable(error));
        QVERIFY(!imulab::text::readTextTable(m_dir.filePath(QStringLiteral("missing.csv")), {}, &error));
        QVERIFY(error.contains(QLatin1String("missing.csv")));
    }
};

QTEST_GUILESS_MAIN(TestTextTable)
#include "tst_texttable.moc"
