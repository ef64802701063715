#pragma once
// The text of a double as printf's %.10g writes it (the CSV outputs' number format), at a
// fraction of std::to_chars's cost with a precision.

namespace ommgps::io {

// Writes v as std::to_chars(first, last, v, std::chars_format::general, 10) does, byte for
// byte, and returns the end; last - first >= 32.
char* writeDecimal10(char* first, char* last, double v);

}  // namespace ommgps::io
