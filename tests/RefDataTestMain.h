#pragma once
// main() for suites that compare with the external reference data in $IMULAB_REFDATA.
// Without it they do not pretend to pass: they print why on stderr and exit 77, which CTest
// (SKIP_RETURN_CODE 77, set by imulab_add_test(... REFDATA)) reports as "Skipped".
// A relative IMULAB_REFDATA is taken from the project root, as a developer types it there
// (CI: ../shared/refdata), whatever folder the test runs in; the absolute path replaces it in the
// environment, so every suite reads the same folder. A folder that is not there fails the suite
// with one line naming it; a file that is missing fails the suite in initTestCase, naming the file
// (IMULAB_REQUIRE_REFDATA_FILE), and never reaches a QFETCH on an empty data table, which aborts.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>

#include <cstdio>

namespace imulab::test {

/// $IMULAB_REFDATA as an absolute, clean path (relative: from the project root).
inline QString refDataRoot()
{
    return QDir::cleanPath(QDir(QStringLiteral(IMULAB_SOURCE_DIR)).absoluteFilePath(qEnvironmentVariable("IMULAB_REFDATA")));
}

/// Why the reference file `path` cannot be read, or empty when it can.
inline QString unreadableReferenceFile(const QString &path)
{
    QFile f(path);
    if (f.open(QIODevice::ReadOnly))
        return {};
    return QStringLiteral("cannot read the reference file %1: %2").arg(QDir::toNativeSeparators(path), f.errorString());
}

} // namespace imulab::test

/// In initTestCase: fails the suite, naming `path`, when that reference file cannot be read.
#define IMULAB_REQUIRE_REFDATA_FILE(path)                                                                     \
    do {                                                                                                      \
        const QString imulabWhy = imulab::test::unreadableReferenceFile(path);                               \
        QVERIFY2(imulabWhy.isEmpty(), qPrintable(imulabWhy));                                                 \
    } while (false)

#define IMULAB_REFDATA_TEST_MAIN(TestClass)                                                                  \
    int main(int argc, char **argv)                                                                           \
    {                                                                                                         \
        if (qEnvironmentVariableIsEmpty("IMULAB_REFDATA")) {                                                  \
            std::fprintf(stderr, "\n*** SKIPPED %s: IMULAB_REFDATA is not set, so the comparisons with "      \
                                 "external reference data did NOT run.\n*** Set it to the shared refdata "   \
                                 "folder (CI uses ../shared/refdata).\n\n",                                   \
                         #TestClass);                                                                         \
            return 77;                                                                                        \
        }                                                                                                     \
        const QString root = imulab::test::refDataRoot();                                                     \
        if (!QFileInfo(root).isDir()) {                                                                       \
            std::fprintf(stderr, "\n*** FAILED %s: IMULAB_REFDATA=%s names %s, which is not a folder "        \
                                 "(a relative path is taken from the project root %s).\n\n",                  \
                         #TestClass, qgetenv("IMULAB_REFDATA").constData(), qPrintable(root), IMULAB_SOURCE_DIR); \
            return 1;                                                                                         \
        }                                                                                                     \
        qputenv("IMULAB_REFDATA", QFile::encodeName(root));                                                   \
        QCoreApplication app(argc, argv);                                                                     \
        TestClass tc;                                                                                         \
        QTEST_SET_MAIN_SOURCE_PATH                                                                            \
        return QTest::qExec(&tc, argc, argv);                                                                 \
    }
