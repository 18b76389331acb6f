#include "DisplayUnits.h"

#include "units/Units.h"

#include <QSettings>

#include <algorithm>

namespace imulab::ui {

DisplayUnits &DisplayUnits::instance()
{
    static DisplayUnits units;
    return units;
}

DisplayUnits::DisplayUnits()
{
    // The live view kept these before they were the application's: its keys are the fallback.
    const QSettings s;
    const int a = s.value(QStringLiteral("display/accelUnit"), s.value(QStringLiteral("live/accelUnit"), 0)).toInt();
    const int r = s.value(QStringLiteral("display/rateUnit"), s.value(QStringLiteral("live/rateUnit"), 0)).toInt();
    m_accel = Accel(std::clamp(a, 0, 2));
    m_rate = Rate(std::clamp(r, 0, 1));
}

void DisplayUnits::set(Accel a, Rate r)
{
    if (a == m_accel && r == m_rate)
        return;
    m_accel = a;
    m_rate = r;
    QSettings s;
    s.setValue(QStringLiteral("display/accelUnit"), int(a));
    s.setValue(QStringLiteral("display/rateUnit"), int(r));
    Q_EMIT changed();
}

double DisplayUnits::accelScale() const
{
    return m_accel == Accel::G ? 1 / units::kG : m_accel == Accel::MilliG ? 1 / units::kMilliG : 1.0;
}

double DisplayUnits::rateScale() const { return m_rate == Rate::DegreesPerSecond ? 1 / units::kDegree : 1.0; }

QString DisplayUnits::accelName() const
{
    return m_accel == Accel::G ? tr("g") : m_accel == Accel::MilliG ? tr("mg") : tr("m/s²");
}

QString DisplayUnits::rateName() const { return m_rate == Rate::DegreesPerSecond ? tr("°/s") : tr("rad/s"); }

} // namespace imulab::ui
