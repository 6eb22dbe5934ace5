#pragma once

#include <optional>
#include <string>

namespace iac {

/// An interval a number read from input must lie in, each end open, closed or absent:
/// `Bounds::Above(0)` is x > 0, `Bounds::AtLeast(0).AndBelow(1)` is 0 <= x < 1, `Bounds()` is
/// any finite number. Text() states it the way error messages do: "> 0", ">= 0 and < 1".
class Bounds {
 public:
  /// No bound.
  Bounds() = default;

  /// x > value.
  static Bounds Above(double value) { return Bounds().WithLower(value, true); }
  /// x >= value.
  static Bounds AtLeast(double value) { return Bounds().WithLower(value, false); }
  /// x < value.
  static Bounds Below(double value) { return Bounds().WithUpper(value, true); }
  /// x <= value.
  static Bounds AtMost(double value) { return Bounds().WithUpper(value, false); }

  /// These bounds with an upper end added: `Bounds::Above(0).AndBelow(1)` is 0 < x < 1.
  Bounds AndBelow(double value) const { return Bounds(*this).WithUpper(value, true); }
  Bounds AndAtMost(double value) const { return Bounds(*this).WithUpper(value, false); }

  /// Whether x lies inside.
  bool Contains(double x) const;
  /// "> 0", ">= 0 and < 1", or "" without bounds; numbers as NumberText.
  std::string Text() const;

 private:
  struct End {
    double value;
    bool strict;
  };
  Bounds WithLower(double value, bool strict);
  Bounds WithUpper(double value, bool strict);

  std::optional<End> lower_;
  std::optional<End> upper_;
};

}  // namespace iac
