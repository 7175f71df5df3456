#include "app/numeric_option.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>

namespace candela {
namespace {

// The value as typed, shortened so that the message stays one short line.
std::string got(const std::string& text) {
  return " (got '" + (text.size() > 40 ? text.substr(0, 37) + "..." : text) + "')";
}

std::string g(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Parses the whole of text as a decimal integer; false for anything else (including overflow).
template <class T>
bool whole_number(const std::string& text, T& value) {
  if (text.empty() || text.find_first_not_of("+-0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  if constexpr (std::is_signed_v<T>) {
    const long long v = std::strtoll(text.c_str(), &end, 10);
    value = static_cast<T>(v);
  } else {
    if (text[0] == '-') return false;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    value = static_cast<T>(v);
  }
  return errno == 0 && end && *end == '\0';
}

template <class T>
CLI::Validator whole_number_in(T lo, T hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        T v{};
        if (!whole_number(text, v) || v < lo || v > hi) return "must be an integer in " + range + got(text);
        return {};
      },
      "in " + range, "integer in " + range);
}

}  // namespace

CLI::Validator integer_in(std::int64_t lo, std::int64_t hi) { return whole_number_in<std::int64_t>(lo, hi); }

CLI::Validator unsigned_in(std::uint64_t lo, std::uint64_t hi) { return whole_number_in<std::uint64_t>(lo, hi); }

CLI::Validator number_in(double lo, double hi, bool lo_exclusive) {
  const std::string range = (lo_exclusive ? "(" : "[") + g(lo) + ", " + g(hi) + "]";
  return CLI::Validator(
      [lo, hi, lo_exclusive, range](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end && *end == '\0' && errno == 0;
        if (!parsed || !std::isfinite(v) || v < lo || (lo_exclusive && v == lo) || v > hi)
          return "must be a number in " + range + got(text);
        return {};
      },
      "in " + range, "number in " + range);
}

}  // namespace candela
