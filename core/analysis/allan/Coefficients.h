#pragma once

#include "analysis/allan/NoiseFit.h"

#include <QString>

#include <vector>

namespace imulab::allan {

/// What a channel measures decides the units its coefficients are stated in.
enum class Quantity { Acceleration, AngularRate, Other };

/// acc_x, accel…, a_x → acceleration; gyro_x, gyr…, w_x, omega… → angular rate; else other.
Quantity quantityForColumn(const QString &column);
QString quantityName(Quantity q); ///< "acceleration", "angular rate", "rate"
QString signalUnit(Quantity q);   ///< "m/s^2", "rad/s", "1" (ASCII, for files)

/// The SI unit of each fitted coefficient ('Q', 'N', 'B', 'K', 'R', 't' for τ_B), ASCII.
QString coefficientUnit(char term, Quantity q);

/// A coefficient in the units of datasheets (VRW in m/s/√h, ARW in °/√h, bias instability in µg or
/// °/h, RRW in °/h/√h …), with the conventional name, so nobody mistakes one term for another.
struct DatasheetValue
{
    QString key;   ///< machine name, e.g. "VRW", "bias_instability_ug"
    QString name;  ///< e.g. "velocity random walk (white noise, N)"
    double value;
    double sigma;
    QString unit;  ///< ASCII, e.g. "m/s/sqrt(h)"
    bool upperLimit = false; ///< the term is not resolved: `sigma` is its 95 % upper bound
};
std::vector<DatasheetValue> datasheetValues(const NoiseFit &fit, Quantity q);

} // namespace imulab::allan
