// How the reference-data suites find $IMULAB_REFDATA: a relative path is taken from the project root
// whatever folder the suite runs in, a folder that is not there is one clear failure, and a missing
// reference file fails the suite naming the file. No suite aborts (an exit by a signal is a crash).
// Runs the real suites; needs the refdata folder itself, so it is a REFDATA test (skipped without it).
#include "RefDataTestMain.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run
{
    bool crashed = true;
    int code = -1;
    QString output;
};

/// Runs `suite` (with `functions`: only those) in `workingDir` with IMULAB_REFDATA=`refdata`.
Run runSuite(const QString &suite, const QString &refdata, const QString &workingDir, const QStringList &functions = {})
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("IMULAB_REFDATA"), refdata);
    env.insert(QStringLiteral("QTEST_DISABLE_STACK_DUMP"), QStringLiteral("1"));
    p.setProcessEnvironment(env);
    p.setWorkingDirectory(workingDir);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(suite, functions);
    if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() != QProcess::NormalExit, p.exitCode(), QString::fromLocal8Bit(p.readAll())};
}

const QStringList kSuites{QStringLiteral(IMULAB_SUITE_MAVLINK), QStringLiteral(IMULAB_SUITE_VECTORNAV),
                          QStringLiteral(IMULAB_SUITE_XSENS), QStringLiteral(IMULAB_SUITE_TEXTLINE),
                          QStringLiteral(IMULAB_SUITE_ALLAN), QStringLiteral(IMULAB_SUITE_CALIBRATION)};

/// One quick function of each suite that reads its files (CTest runs the suites whole anyway).
QStringList quickFunctions(const QString &suite)
{
    if (suite == QLatin1String(IMULAB_SUITE_ALLAN))
        return {QStringLiteral("dataFilesHaveThePublishedSizes")};
    if (suite == QLatin1String(IMULAB_SUITE_CALIBRATION))
        return {QStringLiteral("annotatedSessionReproducesImucalBiasAndKR")};
    if (suite == QLatin1String(IMULAB_SUITE_TEXTLINE))
        return {QStringLiteral("imuCaptureLinesDecodeInGAndDegreesPerSecond")};
    return {QStringLiteral("everyVectorIsAcceptedOrRejectedAsDocumented")};
}

} // namespace

class TestRefDataLookup : public QObject
{
    Q_OBJECT
    QString m_root; // the refdata folder, absolute

private Q_SLOTS:
    void initTestCase()
    {
        // Computed here, not by RefDataTestMain.h, so this test also judges a main() that did not resolve it.
        m_root = QDir::cleanPath(QDir(QStringLiteral(IMULAB_SOURCE_DIR)).absoluteFilePath(qEnvironmentVariable("IMULAB_REFDATA")));
        QVERIFY2(QFileInfo(m_root).isDir(), qPrintable(m_root));
    }

    void aRelativePathIsTakenFromTheProjectRoot()
    {
        // As a developer types it at the top of the clone (CI: ../shared/refdata), run from elsewhere.
        const QString relative = QDir(QStringLiteral(IMULAB_SOURCE_DIR)).relativeFilePath(m_root);
        QVERIFY(QDir::isRelativePath(relative));
        QTemporaryDir elsewhere;
        for (const QString &suite : kSuites) {
            const Run r = runSuite(suite, relative, elsewhere.path(), quickFunctions(suite));
            QVERIFY2(!r.crashed && r.code == 0, qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
        }
    }

    void aFolderThatIsNotThereIsOneClearFailure()
    {
        QTemporaryDir dir;
        const QString bogus = dir.filePath(QStringLiteral("no-such-refdata"));
        for (const QString &suite : kSuites) {
            const Run r = runSuite(suite, bogus, dir.path());
            QVERIFY2(!r.crashed, qPrintable(suite + QStringLiteral(" crashed:\n") + r.output.right(3000)));
            QVERIFY2(r.code != 0 && r.code != 77, qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
            QVERIFY2(r.output.contains(bogus), qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
        }
    }

    void aMissingReferenceFileFailsNamingItAndNeverAborts()
    {
        // The folder is there, its files are not.
        QTemporaryDir empty;
        for (const QString &suite : kSuites) {
            const Run r = runSuite(suite, empty.path(), empty.path());
            QVERIFY2(!r.crashed, qPrintable(suite + QStringLiteral(" crashed:\n") + r.output.right(3000)));
            QVERIFY2(r.code != 0 && r.code != 77, qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
            QVERIFY2(!r.output.contains(QStringLiteral("QFATAL")), qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
            QVERIFY2(r.output.contains(empty.path()), qPrintable(suite + QLatin1Char('\n') + r.output.right(3000)));
        }
    }
};

IMULAB_REFDATA_TEST_MAIN(TestRefDataLookup)
#include "tst_refdatalookup.moc"
