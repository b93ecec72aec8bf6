// Fortran-style number formatting for the listing, as Appendix C prints numbers:
//   Ew.d     -0.18704E-01   (0.d mantissa)
//   1PEw.d   1.021E+00      (one digit before the point)
//   Fw.d     .10000 / 450.0000 (leading zero dropped when it does not fit, as CDC did)
//   Iw
// Right-justified in w columns; a value that does not fit prints as w asterisks.
// Output is deterministic: no locale, -0.0 prints as 0.0.
#pragma once
#include <complex>
#include <string>

namespace dynalist::report {

std::string fmt_e(double value, int w, int d);       // Ew.d
std::string fmt_1pe(double value, int w, int d);     // 1PEw.d
std::string fmt_f(double value, int w, int d);       // Fw.d
std::string fmt_i(long value, int w);                // Iw
// F with d decimals as CDC printed a fraction: no leading zero below 1 (".184", "-.184"),
// otherwise as narrow as it fits ("1.00000", "49.836"); unpadded.
std::string fmt_f_fraction(double value, int d);
std::string fmt_g(double value, int w, int d);       // Gw.d (F when 0.1 <= |x| < 10^d, else E)
// "(-0.18704E-01, -0.36709E+00)"
std::string fmt_complex(std::complex<double> value, int w, int d);
// Appendix C prints an exact zero as ".0", right-justified in the field, whatever the field's
// format; `printed` is the field as any other value prints. Every field with that rule uses this.
std::string zero_as_dot0(double value, std::size_t w, std::string printed);
// Left-pad / right-pad helpers.
std::string pad_left(const std::string& s, std::size_t w);
std::string pad_right(const std::string& s, std::size_t w);

}  // namespace dynalist::report
