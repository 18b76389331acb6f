#pragma once

#include "analysis/vibration/Profile.h"

#include <QStringList>

#include <vector>

namespace imulab::vibration {

// The built-in profiles. The paper's (De Pasquale & Somà 2010, §3.2, Tables 2–3) exactly as
// published: broadband 15–2000 Hz at 0.040 g²/Hz, narrow bands 45–60 Hz (0.100, 0.067 Hz/s),
// 300–400 Hz and 1400–1600 Hz (0.172 functional / 0.266 endurance g²/Hz; 0.445 and 0.890 Hz/s), a
// broadband "sweep rate" of 3.684 Hz/s (functional) and 0.100 Hz/s (endurance), sections of 30 min
// and 5 h. The broadband rates are kept though they do not fit the durations (computeFigures warns).

/// "paper-functional", "paper-endurance", and "paper": both, functional first.
QStringList presetNames();
/// The profiles of a preset, in order; empty for an unknown name.
std::vector<Profile> preset(const QString &name);

Profile paperFunctional();
Profile paperEndurance();

} // namespace imulab::vibration
