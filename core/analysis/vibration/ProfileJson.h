#pragma once

#include "analysis/vibration/Profile.h"

#include <QJsonObject>

#include <optional>

namespace imulab::vibration {

// A profile in a step's parameters. Keys snake_case, the unit in the key:
//   {"name", "description",
//    "breakpoints": [{"f_hz", "asd_g2_per_hz"}, …],
//    "broadband_sweep_rate_hz_per_s" (optional),
//    "narrow_bands": [{"f_lo_hz", "f_hi_hz", "asd_g2_per_hz", "sweep_rate_hz_per_s"}, …],
//    "sine_sweeps": [{"f1_hz", "f2_hz", "amplitude_g_peak", "mode": "linear"|"log",
//                     "rate_hz_per_s" (linear) | "rate_oct_per_min" (log)}, …],
//    "tolerances": {"alarm_db", "abort_db", "grms_fraction"},
//    "section_duration_s" (optional)}

QJsonObject toJson(const Profile &p);
/// Reads and validates; nullopt and every reason (one per line) for a missing or wrong key or an
/// invalid profile. Optional lists and tolerances may be left out (empty, defaults).
std::optional<Profile> profileFromJson(const QJsonObject &o, QString *error);

} // namespace imulab::vibration
