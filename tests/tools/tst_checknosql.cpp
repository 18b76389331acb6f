// tools/check-no-sql-outside-store on a planted tree: Qt SQL, a connection's db() handle and SQL
// statements in string literals are found with their file and line in core/ (outside core/store), ui/
// and app/; the store itself, the tests, comments and prose that merely names a pragma are not.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

void plant(const QDir &root, const QString &path, const QByteArray &text)
{
    QVERIFY(root.mkpath(QFileInfo(root.filePath(path)).path()));
    QFile f(root.filePath(path));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

struct Run
{
    int exitCode = -1;
    QStringList lines;
};

Run check(const QString &root)
{
    QProcess p;
    p.start(QStringLiteral("/usr/bin/python3"),
            {QStringLiteral(IMULAB_SOURCE_DIR "/tools/check-no-sql-outside-store"), root});
    Run r;
    if (!p.waitForFinished(60000))
        return r;
    r.exitCode = p.exitCode();
    r.lines = QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    return r;
}

/// The file:line of each finding.
QStringList places(const QStringList &lines)
{
    QStringList out;
    for (const auto &l : lines)
        out << l.section(QLatin1Char(':'), 0, 1);
    return out;
}

} // namespace

class TestCheckNoSql : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void findsQtSqlHandlesAndStatementsOutsideTheStoreOnly()
    {
        QTemporaryDir dir;
        const QDir root(dir.path());
        plant(root, QStringLiteral("ui/a.cpp"), "#include <QSqlQuery>\nint x;\n");
        plant(root, QStringLiteral("ui/b.cpp"), "auto q = QStringLiteral(\"SELECT id FROM units\");\n");
        plant(root, QStringLiteral("app/c.cpp"), "int y;\nconst char *s = R\"(\n  CREATE TABLE x(\n id INT))\";\n");
        plant(root, QStringLiteral("app/d.cpp"),
              "auto h = tr(\"check    PRAGMA integrity_check and foreign_key_check\");\n"
              "// QStringLiteral(\"SELECT * FROM x\") in a comment\n"
              "auto t = tr(\"Select the port, then update the list\");\n"
              "auto r = store::UnitRepository(c->db(), {});\n");
        plant(root, QStringLiteral("core/io/e.cpp"), "char c = '\"'; int n = 1'000;\nQString s = \"DELETE FROM x\";\n"
                                                     "QString u = u\"UPDATE recordings SET x = 1\";\n");
        plant(root, QStringLiteral("core/store/f.cpp"), "QSqlDatabase db; auto s = \"SELECT 1 FROM x\"; c.db();\n");
        plant(root, QStringLiteral("core/store/sqlite/g.cpp"), "auto p = \"PRAGMA journal_mode = WAL\";\n");
        plant(root, QStringLiteral("tests/h.cpp"), "QSqlQuery q; auto s = \"INSERT INTO x VALUES(1)\";\n");
        plant(root, QStringLiteral("ui/notes.txt"), "SELECT * FROM units\n");

        const Run r = check(dir.path());
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(places(r.lines), (QStringList{QStringLiteral("core/io/e.cpp:2"), QStringLiteral("core/io/e.cpp:3"),
                                               QStringLiteral("ui/a.cpp:1"), QStringLiteral("ui/b.cpp:1"),
                                               QStringLiteral("app/c.cpp:2"), QStringLiteral("app/d.cpp:4")}));
        QVERIFY2(r.lines[2].contains(QLatin1String("QSqlQuery")), qPrintable(r.lines[2]));
        QVERIFY2(r.lines[3].contains(QLatin1String("SELECT id FROM units")), qPrintable(r.lines[3]));
    }

    void aCleanTreePasses()
    {
        QTemporaryDir dir;
        const QDir root(dir.path());
        plant(root, QStringLiteral("ui/a.cpp"), "auto u = store::UnitRepository(*connection, {}).all();\n");
        plant(root, QStringLiteral("core/store/b.cpp"), "QSqlQuery q; auto s = \"SELECT 1\";\n");
        const Run r = check(dir.path());
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.lines.size(), 1); // the summary
    }
};

QTEST_APPLESS_MAIN(TestCheckNoSql)
#include "tst_checknosql.moc"
