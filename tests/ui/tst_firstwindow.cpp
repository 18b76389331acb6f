// The first window on a known screen: with no saved layout it takes most of the screen, centred, and
// the Units tab's recordings table shows the demo session's recordings, not a row and a half.
// The offscreen platform is given a 1920×1080 screen (its configfile option) before the application starts.
#include "MainWindow.h"
#include "procedure/DemoBuilder.h"
#include "units/UnitsBrowser.h"

#include <QApplication>
#include <QFile>
#include <QScreen>
#include <QSettings>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

class TestFirstWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QCOMPARE(QGuiApplication::primaryScreen()->geometry(), QRect(0, 0, 1920, 1080)); }

    void theFirstWindowFillsMostOfTheScreenAndShowsTheRecordings()
    {
        QSettings().clear(); // a first start: no saved geometry
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        procedure::DemoContents small;
        small.dwellSeconds = 1;
        small.transitionSeconds = 1;
        small.staticSeconds = 2;
        QString error;
        QVERIFY2(procedure::buildDemo(path, small, {}, &error), qPrintable(error));

        ui::MainWindow w;
        QVERIFY(w.openDatabase(path));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QRect available = w.screen()->availableGeometry();
        QVERIFY2(available.contains(w.geometry()), qPrintable(QStringLiteral("%1×%2").arg(w.width()).arg(w.height())));
        QVERIFY(w.width() >= 0.8 * available.width());
        QVERIFY(w.height() >= 0.8 * available.height());
        QVERIFY(std::abs(w.geometry().center().x() - available.center().x()) <= 1);

        w.findChild<QTabWidget *>(QStringLiteral("mainTabs"))->setCurrentWidget(w.unitsBrowser());
        auto *recordings = w.unitsBrowser()->findChild<QTableView *>(QStringLiteral("recordingsView"));
        QVERIFY(recordings && recordings->isVisible());
        QCOMPARE(recordings->model()->rowCount(), 4); // the demo session's
        const double rows = double(recordings->viewport()->height()) / recordings->rowHeight(0);
        QVERIFY2(rows >= 4, qPrintable(QStringLiteral("%1 rows in view").arg(rows)));
    }

    void aSavedGeometryStillWins()
    {
        {
            ui::MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.setGeometry(100, 80, 1300, 800);
            w.close(); // saves the layout
        }
        ui::MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QCOMPARE(again.size(), QSize(1300, 800));
    }
};

int main(int argc, char **argv)
{
    // A desktop of known size for the offscreen platform, before QApplication reads the platform.
    QTemporaryDir dir;
    const QString config = dir.filePath(QStringLiteral("screens.json"));
    QFile f(config);
    if (!f.open(QIODevice::WriteOnly)
        || f.write(R"({"screens": [{"name": "desktop", "x": 0, "y": 0, "width": 1920, "height": 1080}]})") < 0)
        return 1;
    f.close();
    qputenv("QT_QPA_PLATFORM", "offscreen:configfile=" + QFile::encodeName(config));
    QApplication app(argc, argv);
    TestFirstWindow tc;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&tc, argc, argv);
}

#include "tst_firstwindow.moc"
