// The vibration tracker on a paper campaign (18 h of shaker time) run on the virtual shaker at
// × 20000 with an interlock trip in x endurance, slowed to real time in y endurance: screenshot_tracker
// [OUTPUT_DIR] saves vibration-tracker.png (a run going) and vibration-tracker-complete.png.
#include "Shots.h"
#include "Translations.h"
#include "lab/LabDatabase.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignTemplate.h"
#include "store/Database.h"
#include "store/UnitRepository.h"
#include "vibration/TrackerPage.h"

#include <QApplication>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>

using namespace imulab;
namespace vib = imulab::procedure::vibration;

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    ui::installTranslations();
    const QString dir = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("screenshots");
    QDir().mkpath(dir);
    QTemporaryDir tmp;
    ui::LabDatabase db;
    QString error;
    if (!db.open(tmp.filePath(QStringLiteral("lab.sqlite"))) ||
        !store::UnitRepository(*db.connection(), QStringLiteral("tour")).findOrAdd(QStringLiteral("AIS-0042"), &error))
        qFatal("no lab database: %s", qPrintable(error));
    const auto id = procedure::Campaign::create(*db.connection(), QStringLiteral("AIS-0042"),
                                                *procedure::campaignTemplate(QStringLiteral("paper")), QStringLiteral("tour"), &error);
    auto c = procedure::Campaign::open(*db.connection(), id.value_or(0), QStringLiteral("tour"), &error);
    if (!c)
        qFatal("no campaign: %s", qPrintable(error));
    for (int n : {1, 2, 3})
        c->skip(n, QStringLiteral("screenshot tour: the static steps are elsewhere"), &error);

    ui::TrackerPage page(&db);
    page.setWindowTitle(QStringLiteral("Vibration tracker — campaign %1").arg(*id));
    page.resize(1400, 940);
    page.show();
    page.openSession(*id);
    vib::Injection trip;
    trip.section = 1;
    trip.atCreditedSeconds = 2 * 3600 + 1234;
    trip.reason = vib::Reason::Interlock;
    trip.downSeconds = 25 * 60;
    trip.text = QStringLiteral("amplifier interlock, reset");
    page.runVirtualShaker(20000, {trip});
    while (page.shakerRunning() && page.state().sections[4].creditedSeconds < 2.2 * 3600)
        shots::pause(20);
    page.setTimeFactor(1); // the run goes on at real time for the picture
    // A control spectrum of the endurance run: the background with ripple, one dip below abort.
    QFile control(tmp.filePath(QStringLiteral("control.csv")));
    if (control.open(QIODevice::WriteOnly)) {
        control.write("f_hz,asd_g2_per_hz\n");
        for (double f = 15; f <= 2000; f *= 1.03) {
            double level = 0.04 * std::pow(10.0, 0.1 * std::sin(f / 9.0));
            if ((f > 50 && f < 54) || (f > 330 && f < 345) || (f > 1500 && f < 1520))
                level = f < 60 ? 0.1 : 0.266;
            if (f > 700 && f < 740)
                level = 0.04 / 5.5;
            control.write(QByteArray::number(f, 'g', 6) + ',' + QByteArray::number(level, 'g', 6) + '\n');
        }
        control.close();
        page.showControlSpectrum(control.fileName());
    }
    page.note(QStringLiteral("accelerometer cable re-routed away from the fixture"));
    shots::shoot(&page, dir, QStringLiteral("vibration-tracker.png"));
    page.setTimeFactor(20000);
    while (page.shakerRunning())
        shots::pause(20);
    shots::shoot(&page, dir, QStringLiteral("vibration-tracker-complete.png"));
    return 0;
}
