#pragma once

#include <QObject>
#include <QString>

namespace imulab::ui {

/// The units numbers are shown in, chosen once for the application (Settings, or the live view's
/// boxes) and remembered (QSettings "display/…"): acceleration in m/s², g or mg, angular rate in °/s
/// or rad/s. Inside, everything stays SI; only what is drawn and written on screen is converted.
class DisplayUnits : public QObject
{
    Q_OBJECT
public:
    enum class Accel { MetresPerSecond2, G, MilliG };
    enum class Rate { DegreesPerSecond, RadiansPerSecond };

    static DisplayUnits &instance();
    [[nodiscard]] Accel accel() const { return m_accel; }
    [[nodiscard]] Rate rate() const { return m_rate; }
    void set(Accel a, Rate r);

    /// Display value = SI value × scale.
    [[nodiscard]] double accelScale() const;
    [[nodiscard]] double rateScale() const;
    [[nodiscard]] QString accelName() const;
    [[nodiscard]] QString rateName() const;

Q_SIGNALS:
    void changed();

private:
    DisplayUnits();
    Accel m_accel = Accel::MetresPerSecond2;
    Rate m_rate = Rate::DegreesPerSecond;
};

} // namespace imulab::ui
