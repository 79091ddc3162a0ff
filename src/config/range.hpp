#pragma once
// The range of a bounded field (config/fields.hpp lists fields with theirs), light enough for any header.
#include <string>

namespace plga {

/// The values a field allows: [lo, hi] or, open below, (lo, hi]; `unit` and then `note` follow the range in
/// messages ("must be in 0..256 (0: one per core)").
struct Range {
  double lo = 0, hi = 0;
  const char* unit = "";
  bool open_below = false;
  const char* note = "";
  bool contains(double x) const { return (open_below ? x > lo : x >= lo) && x <= hi; }
  /// "[0, 0.1] m", "(0, 3600] s", or "1..10000" for an integer field.
  std::string text(bool integer) const;
};

/// An angle kept in radians and written in degrees: v("yaw_deg", Degrees{s.yaw}, ...).
struct Degrees {
  double& radians;
};

/// A number as messages show it: whole numbers in full (1000000), others as %g.
std::string number_text(double x);
/// "must be in RANGE, got TEXT": the one message for a value out of range.
std::string out_of_range(const Range& range, bool integer, const std::string& got);
/// A number given as text (a flag's value), whole and in range; a UserError "WHAT must be in ..., got 'TEXT'".
double parse_number(const std::string& text, const Range& range, bool integer, const std::string& what);

}  // namespace plga
