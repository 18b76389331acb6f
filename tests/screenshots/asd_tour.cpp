// The ASD plot of the paper's endurance profile with a control spectrum over it (a few lines beyond
// alarm and abort): screenshot_asd [OUTPUT_DIR] saves asd-plot.png.
#include "Shots.h"
#include "Translations.h"
#include "analysis/vibration/Presets.h"
#include "vibration/AsdPlot.h"

#include <QApplication>

#include <cmath>

using namespace imulab;

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    ui::installTranslations();
    const QString dir = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("screenshots");
    QDir().mkpath(dir);
    const vibration::Profile p = vibration::paperEndurance();
    // A snapshot: the background with ripple, the swept bands at one place each, two lines out.
    vibration::ControlSpectrum c;
    for (double f = 15; f <= 2000; f *= 1.02) {
        double level = 0.04 * std::pow(10.0, 0.12 * std::sin(f / 7.0));
        if ((f > 50 && f < 53) || (f > 340 && f < 350) || (f > 1480 && f < 1500))
            level = f < 60 ? 0.1 : 0.266;
        c.lines.push_back({f, level});
    }
    c.lines[40].asd *= std::pow(10.0, 0.45);  // +4.5 dB: alarm
    c.lines[200].asd *= std::pow(10.0, -0.7); // −7 dB: abort
    ui::AsdPlot plot;
    plot.resize(960, 600);
    plot.setProfile(p);
    plot.setControl(c);
    plot.show();
    shots::shoot(&plot, dir, QStringLiteral("asd-plot.png"));
    return 0;
}
