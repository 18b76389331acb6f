#include "units/Unit.h"

#include "units/Units.h"

#include <array>

namespace imulab::units {

namespace {

struct Spelling
{
    Quantity quantity;
    const char *text; ///< lower case, no spaces, "^2" for a square, "deg" for °
    double factor;
};

// µ is normalised to "u" before the lookup.
constexpr std::array kSpellings{
    Spelling{Quantity::Time, "s", 1.0},
    Spelling{Quantity::Time, "ms", 1e-3},
    Spelling{Quantity::Time, "us", 1e-6},
    Spelling{Quantity::Acceleration, "m/s^2", 1.0},
    Spelling{Quantity::Acceleration, "m/s2", 1.0},
    Spelling{Quantity::Acceleration, "ms^-2", 1.0},
    Spelling{Quantity::Acceleration, "ms2", 1.0},
    Spelling{Quantity::Acceleration, "mps2", 1.0},
    Spelling{Quantity::Acceleration, "g", kG},
    Spelling{Quantity::Acceleration, "mg", kMilliG},
    Spelling{Quantity::Acceleration, "ug", kMicroG},
    Spelling{Quantity::AngularRate, "rad/s", 1.0},
    Spelling{Quantity::AngularRate, "rads", 1.0},
    Spelling{Quantity::AngularRate, "deg/s", kDegreePerSecond},
    Spelling{Quantity::AngularRate, "dps", kDegreePerSecond},
    Spelling{Quantity::AngularRate, "degs", kDegreePerSecond},
    Spelling{Quantity::AngularRate, "deg/h", kDegreePerHour},
    Spelling{Quantity::Temperature, "degc", 1.0},
    Spelling{Quantity::Temperature, "c", 1.0},
};

QString normalised(QString s)
{
    s = s.toLower();
    s.remove(QLatin1Char(' '));
    s.replace(QChar(0x00B2), QLatin1String("^2")); // ²
    s.replace(QChar(0x00B0), QLatin1String("deg")); // °
    s.replace(QChar(0x00B5), QLatin1Char('u'));     // µ (micro sign)
    s.replace(QChar(0x03BC), QLatin1Char('u'));     // μ (Greek mu)
    return s;
}

} // namespace

std::optional<double> parseUnit(Quantity quantity, const QString &spelling)
{
    const QString s = normalised(spelling);
    for (const auto &u : kSpellings)
        if (u.quantity == quantity && s == QLatin1String(u.text))
            return u.factor;
    return std::nullopt;
}

std::optional<std::pair<QString, QString>> splitUnitSuffix(const QString &name)
{
    const auto cut = name.lastIndexOf(QLatin1Char('_'));
    if (cut <= 0)
        return std::nullopt;
    const QString unit = name.mid(cut + 1);
    for (Quantity q : {Quantity::Time, Quantity::Acceleration, Quantity::AngularRate, Quantity::Temperature})
        if (parseUnit(q, unit))
            return std::pair{name.left(cut), unit};
    return std::nullopt;
}

} // namespace imulab::units
