#pragma once

#include "analysis/vibration/Profile.h"

#include <vector>

namespace imulab::vibration {

// Exact integrals of a breakpoint table. Between two breakpoints the ASD is a power law,
// P(f) = P1·(f/f1)^n with n = ln(P2/P1)/ln(f2/f1) (the slope in dB/oct is 10·log10(2)·n), so
// P(f)·f^k is a power law too and every integral below is closed form, logarithmic where n + k = −1.

/// The exponent n of the segment (f1, p1) → (f2, p2).
double slopeExponent(double f1, double p1, double f2, double p2);
/// Its slope in dB/octave, 10·log10(p2/p1)/log2(f2/f1).
double slopeDbPerOctave(double f1, double p1, double f2, double p2);

/// ∫ from f1 to f2 of p1·(f/f1)^n df = p1·f1·[(f2/f1)^(n+1) − 1]/(n + 1), and p1·f1·ln(f2/f1) at
/// n = −1. Written as p1·f1·L·expm1(x)/x with L = ln(f2/f1), x = (n + 1)·L, which is exact at x = 0
/// and keeps full precision next to it (n = −0.9966 for a nominal −3 dB/oct), where the textbook
/// form cancels.
double powerLawIntegral(double f1, double p1, double f2, double n);

/// The table's ASD at f (g²/Hz), interpolated log-log; 0 outside [first, last] breakpoint.
double asdAt(const std::vector<Breakpoint> &table, double f);

/// ∫ over [lo, hi] ∩ table range of P(f)·f^k df, exact per segment (k = 0: g², k = −2, −4 for
/// velocity and displacement before the (2π)^k and g² factors).
double weightedIntegral(const std::vector<Breakpoint> &table, double lo, double hi, double k);

} // namespace imulab::vibration
