#include "MainWindow.h"
#include "ManualWindow.h"
#include "imulab/version.h"
#include "Theme.h"
#include "WelcomePage.h"
#include "calibration/SixPositionWizard.h"
#include "devices/BenchPage.h"
#include "devices/RecordPanel.h"
#include "devices/SerialPortsDialog.h"
#include "procedure/CampaignPage.h"
#include "units/UnitsBrowser.h"
#include "vibration/TrackerPage.h"
#include "procedure/SignalTestPage.h"

#include <QApplication>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QTextBrowser>
#include <QLineEdit>
#include <QMenuBar>
#include <QProcess>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QSettings>
#include <QTest>
#include <qcustomplot.h>


class TestMainWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void opensAndCloses()
    {
        imulab::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.windowTitle(), QStringLiteral("IMU Reliability Lab"));
        QStringList menus;
        for (QAction *a : w.menuBar()->actions())
            menus << a->text().remove(QLatin1Char('&'));
        QCOMPARE(menus, (QStringList{"File", "Device", "Calibration", "View", "Help"}));
        QVERIFY(w.statusBar()->isVisible());
        QVERIFY(w.close());
        QVERIFY(!w.isVisible());
    }

    void applicationStartsAndQuitsWithoutWarnings()
    {
        // The real executable, as a user starts it, with no XDG_RUNTIME_DIR (root shells, CI).
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.remove(QStringLiteral("XDG_RUNTIME_DIR"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(IMULAB_GUI_PATH), {QStringLiteral("--quit-after"), QStringLiteral("800")});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(err.isEmpty(), qPrintable(err));
    }

    void darkThemeCoversThePlots()
    {
        imulab::ui::MainWindow w;
        auto *dark = w.findChild<QAction *>(QStringLiteral("actionTheme_dark"));
        QVERIFY(dark);
        dark->trigger();
        QCOMPARE(imulab::ui::Theme::instance().kind(), imulab::ui::Theme::Kind::Dark);
        QVERIFY(qApp->palette().color(QPalette::Window).lightness() < 100);
        auto *plot = w.findChild<QCustomPlot *>();
        QVERIFY(plot);
        // What the plot really paints: its corner pixel is dark.
        QVERIFY(plot->toPixmap(120, 80).toImage().pixelColor(2, 2).lightness() < 100);
        QVERIFY(plot->xAxis->tickLabelColor().lightness() > 150);
        w.findChild<QAction *>(QStringLiteral("actionTheme_light"))->trigger();
        QVERIFY(plot->xAxis->tickLabelColor().lightness() < 100);
        QVERIFY(plot->toPixmap(120, 80).toImage().pixelColor(2, 2).lightness() > 200);
        QCOMPARE(QSettings().value(QStringLiteral("ui/theme")).toString(), QStringLiteral("light"));
    }

    void helpOpensTheManualWithItsPictures()
    {
        imulab::ui::MainWindow w;
        auto *action = w.findChild<QAction *>(QStringLiteral("actionManual"));
        QVERIFY(action);
        QCOMPARE(action->shortcut(), QKeySequence(QKeySequence::HelpContents));
        action->trigger();
        action->trigger(); // one window, not two
        QCOMPARE(w.findChildren<imulab::ui::ManualWindow *>().size(), 1);
        auto *browser = w.findChild<imulab::ui::ManualWindow *>()->browser();
        QVERIFY(browser->toPlainText().contains(QLatin1String("the technician's manual")));
        QVERIFY(browser->toPlainText().contains(QLatin1String("Run the six-position test")));
        // Every picture it names is there (a missing one would be an empty box).
        const QString markdown = [] {
            QFile f(QStringLiteral(":/manual/README.md"));
            return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
        }();
        const auto pictures = QRegularExpression(QStringLiteral("\\(\\.\\./screenshots/([a-z0-9-]+\\.png)\\)")).globalMatch(markdown);
        int n = 0;
        for (auto it = pictures; it.hasNext(); ++n) {
            const QString name = it.next().captured(1);
            QVERIFY2(!QImage(QStringLiteral(":/screenshots/") + name).isNull(), qPrintable(name));
        }
        QVERIFY(n >= 8);
    }

    void aboutNamesVersionAndLicence()
    {
        const QString text = imulab::ui::MainWindow::aboutText();
        QVERIFY(text.contains(QLatin1String(imulab::kVersion)));
        QVERIFY(text.contains(QLatin1String("General Public License")));
    }

    void welcomeListsTheVirtualPresetsWithUnits()
    {
        imulab::ui::WelcomePage page;
        QTableWidget *t = page.presetTable();
        QCOMPARE(t->rowCount(), 2);
        QCOMPARE(t->item(0, 0)->text(), QStringLiteral("paper"));
        QCOMPARE(t->item(0, 1)->text(), QStringLiteral("100 Hz"));
        QCOMPARE(t->item(0, 2)->text(), QStringLiteral("±2 g"));
        QVERIFY(t->item(1, 6)->text().endsWith(QStringLiteral("°/√h")));
    }

    void serialPortsDialogOpensOnceAndLists()
    {
        imulab::ui::MainWindow w;
        w.show();
        QAction *ports = w.findChild<QAction *>(QStringLiteral("actionSerialPorts"));
        QVERIFY(ports);
        ports->trigger();
        ports->trigger();
        const auto dialogs = w.findChildren<imulab::ui::SerialPortsDialog *>();
        QCOMPARE(dialogs.size(), 1);
        QVERIFY(dialogs.first()->isVisible());
        QVERIFY(!dialogs.first()->isModal());
        QVERIFY(dialogs.first()->portCount() >= 0);
    }

    void aBenchStepOfTheCampaignTabOpensTheRecorderBoundToIt()
    {
        imulab::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *campaign = w.findChild<imulab::ui::CampaignPage *>();
        QVERIFY(campaign);
        Q_EMIT campaign->benchToolRequested(0, QStringLiteral("HW-77"), 2, imulab::store::StepKind::StaticAllan);
        auto *tabs = w.findChild<QTabWidget *>();
        QCOMPARE(tabs->currentWidget(), static_cast<QWidget *>(w.findChild<imulab::ui::BenchPage *>()));
        QCOMPARE(w.findChild<imulab::ui::RecordPanel *>()->unitSerial(), QStringLiteral("HW-77"));
    }

    void theVibrationStepOfTheCampaignTabOpensOneTrackerWindow()
    {
        imulab::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *campaign = w.findChild<imulab::ui::CampaignPage *>();
        Q_EMIT campaign->benchToolRequested(7, QStringLiteral("HW-78"), 4, imulab::store::StepKind::Vibration);
        Q_EMIT campaign->benchToolRequested(7, QStringLiteral("HW-78"), 4, imulab::store::StepKind::Vibration);
        const auto trackers = w.findChildren<imulab::ui::TrackerPage *>();
        QCOMPARE(trackers.size(), 1);
        QVERIFY(trackers.first()->isVisible());
        QVERIFY(trackers.first()->isWindow());
        QVERIFY(trackers.first()->windowTitle().contains(QStringLiteral("campaign 7")));
    }

    void aSignalTestStepOpensOneSignalTestWindow()
    {
        imulab::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *campaign = w.findChild<imulab::ui::CampaignPage *>();
        Q_EMIT campaign->benchToolRequested(5, QStringLiteral("HW-79"), 3, imulab::store::StepKind::SignalTests);
        Q_EMIT campaign->benchToolRequested(5, QStringLiteral("HW-79"), 7, imulab::store::StepKind::SignalTestsAfter);
        const auto pages = w.findChildren<imulab::ui::SignalTestPage *>();
        QCOMPARE(pages.size(), 1);
        QVERIFY(pages.first()->isVisible());
        QVERIFY(pages.first()->isWindow());
        QVERIFY(pages.first()->windowTitle().contains(QStringLiteral("step 7")));
    }

    void windowLayoutSurvivesARestart()
    {
        int left = 0;
        {
            imulab::ui::MainWindow w;
            w.resize(1300, 800);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto *tabs = w.findChild<QTabWidget *>();
            QVERIFY(tabs);
            const int unitsTab = tabs->indexOf(w.findChild<imulab::ui::UnitsBrowser *>());
            QVERIFY(unitsTab > 0);
            tabs->setCurrentIndex(unitsTab);
            auto *split = w.findChild<QSplitter *>(QStringLiteral("unitsMain"));
            QVERIFY(split);
            split->setSizes({300, 900});
            left = split->sizes().first();
            QVERIFY2(w.minimumSizeHint().width() <= 1280, qPrintable(QString::number(w.minimumSizeHint().width()))); // a laptop screen
            QCOMPARE(w.size(), QSize(1300, 800));
            w.close(); // saves the layout
        }
        imulab::ui::MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QCOMPARE(again.size(), QSize(1300, 800));
        QCOMPARE(again.findChild<QTabWidget *>()->currentIndex(),
                 again.findChild<QTabWidget *>()->indexOf(again.findChild<imulab::ui::UnitsBrowser *>()));
        QCOMPARE(again.findChild<QSplitter *>(QStringLiteral("unitsMain"))->sizes().first(), left);
    }

    void calibrationMenuOpensOneNonModalWizard()
    {
        imulab::ui::MainWindow w;
        w.show();
        w.benchPage()->recordPanel()->setUnitSerial(QStringLiteral("BENCH-42")); // the unit on the bench
        QAction *six = w.findChild<QAction *>(QStringLiteral("actionSixPosition"));
        QVERIFY(six);
        six->trigger();
        six->trigger();
        const auto wizards = w.findChildren<imulab::ui::SixPositionWizard *>();
        QCOMPARE(wizards.size(), 1);
        QVERIFY(wizards.first()->isVisible());
        QVERIFY(!wizards.first()->isModal());
        QCOMPARE(wizards.first()->currentId(), int(imulab::ui::SixPositionWizard::SetupPage));
        QCOMPARE(wizards.first()->findChild<QLineEdit *>(QStringLiteral("unitSerial"))->text(), QStringLiteral("BENCH-42"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
