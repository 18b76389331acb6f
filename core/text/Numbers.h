#pragma once

#include <QString>

#include <string>

namespace imulab::text {

/// The shortest text that reads back to exactly `v` (std::to_chars: C locale, no exponent where a
/// plain form is as short): "0.1", "1e-300", "5e-324", "-0". Non-finite values as to_chars writes
/// them, "nan", "-nan", "inf", "-inf"; a caller with another rule for them applies it first.
void appendShortest(std::string &out, double v);
QString shortest(double v);

} // namespace imulab::text
