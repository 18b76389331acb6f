// Settings in one place: the display units change every view at once and are remembered, the theme
// applies, the language is kept for the next start, the database shown is the one open.
#include "DisplayUnits.h"
#include "MainWindow.h"
#include "SettingsDialog.h"
#include "Theme.h"
#include "lab/LabDatabase.h"
#include "live/LiveView.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

using namespace imulab;

class TestSettingsDialog : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void choicesApplyAtOnceAndAreRemembered()
    {
        QTemporaryDir dir;
        ui::MainWindow w;
        QVERIFY(w.openDatabase(dir.filePath(QStringLiteral("lab.sqlite"))));
        w.show();
        auto *action = w.findChild<QAction *>(QStringLiteral("actionSettings"));
        QVERIFY(action);
        action->trigger();
        action->trigger();
        const auto dialogs = w.findChildren<ui::SettingsDialog *>();
        QCOMPARE(dialogs.size(), 1); // one dialog, however often it is asked for
        ui::SettingsDialog *d = dialogs.first();
        QCOMPARE(d->findChild<QLabel *>(QStringLiteral("settingsDatabasePath"))->text(), w.database()->path());

        // Units: the live view follows, and the choice is where the next start reads it.
        auto *live = w.findChild<ui::LiveView *>();
        QVERIFY(live);
        d->findChild<QComboBox *>(QStringLiteral("settingsAccelUnit"))->setCurrentIndex(1);
        d->findChild<QComboBox *>(QStringLiteral("settingsRateUnit"))->setCurrentIndex(1);
        QCOMPARE(ui::DisplayUnits::instance().accel(), ui::DisplayUnits::Accel::G);
        QVERIFY(live->accelPlot()->yAxis->label().contains(QStringLiteral("[g]")));
        QCOMPARE(QSettings().value(QStringLiteral("display/accelUnit")).toInt(), 1);
        QCOMPARE(QSettings().value(QStringLiteral("display/rateUnit")).toInt(), 1);
        // ... and the other way round: the live view's box moves the dialog's.
        ui::DisplayUnits::instance().set(ui::DisplayUnits::Accel::MilliG, ui::DisplayUnits::Rate::DegreesPerSecond);
        QCOMPARE(d->findChild<QComboBox *>(QStringLiteral("settingsAccelUnit"))->currentIndex(), 2);

        d->findChild<QComboBox *>(QStringLiteral("settingsTheme"))->setCurrentIndex(1);
        QCOMPARE(ui::Theme::instance().kind(), ui::Theme::Kind::Dark);
        d->findChild<QComboBox *>(QStringLiteral("settingsTheme"))->setCurrentIndex(0);
        QCOMPARE(ui::Theme::instance().kind(), ui::Theme::Kind::Light);

        auto *language = d->findChild<QComboBox *>(QStringLiteral("settingsLanguage"));
        language->setCurrentIndex(language->findData(QStringLiteral("en")));
        QCOMPARE(ui::SettingsDialog::language(), QStringLiteral("en"));
        ui::DisplayUnits::instance().set(ui::DisplayUnits::Accel::MetresPerSecond2, ui::DisplayUnits::Rate::DegreesPerSecond);
    }
};

QTEST_MAIN(TestSettingsDialog)
#include "tst_settingsdialog.moc"
