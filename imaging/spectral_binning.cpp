#include "imaging/spectral_binning.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace candela {
namespace {

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw std::invalid_argument("invalid spectral binning \"" + std::string(text) + "\": " + why +
                              " (expected start:end:step in nm, e.g. 380:780:10)");
}

std::size_t checked_count(double start, double end, double step, std::string_view text) {
  if (!std::isfinite(start) || !std::isfinite(end) || !std::isfinite(step))
    fail(text, "values must be finite");
  if (start <= 0.0) fail(text, "start must be a positive wavelength");
  if (end <= start) fail(text, "end must be greater than start");
  if (step <= 0.0) fail(text, "step must be positive");
  const double bins = (end - start) / step;
  const double whole = std::round(bins);
  if (whole < 1.0 || std::abs(bins - whole) > 1e-9 * std::max(1.0, whole))
    fail(text, "end - start must be a whole number of steps");
  if (whole > static_cast<double>(SpectralBinning::kMaxBins))
    fail(text, "more than " + std::to_string(SpectralBinning::kMaxBins) + " bins");
  return static_cast<std::size_t>(whole);
}

}  // namespace

SpectralBinning::SpectralBinning(double start_nm, double end_nm, double step_nm)
    : start_(start_nm), end_(end_nm), step_(step_nm), count_(0) {
  const std::string text = shortest(start_nm) + ":" + shortest(end_nm) + ":" + shortest(step_nm);
  count_ = checked_count(start_nm, end_nm, step_nm, text);
}

SpectralBinning SpectralBinning::parse(std::string_view text) {
  double values[3];
  std::size_t begin = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t colon = text.find(':', begin);
    if ((i < 2) != (colon != std::string_view::npos))
      fail(text, "need exactly three fields separated by ':'");
    const std::string_view field =
        text.substr(begin, colon == std::string_view::npos ? std::string_view::npos : colon - begin);
    if (field.empty()) fail(text, "empty field");
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (*first == '+') ++first;  // from_chars takes no leading '+'
    const auto r = std::from_chars(first, last, values[i]);
    if (r.ec != std::errc() || r.ptr != last)
      fail(text, "\"" + std::string(field) + "\" is not a number");
    begin = colon + 1;
  }
  checked_count(values[0], values[1], values[2], text);
  return SpectralBinning(values[0], values[1], values[2]);
}

double SpectralBinning::lower_edge_nm(std::size_t i) const noexcept {
  return start_ + static_cast<double>(i) * step_;
}
double SpectralBinning::upper_edge_nm(std::size_t i) const noexcept {
  return i + 1 == count_ ? end_ : start_ + static_cast<double>(i + 1) * step_;
}
double SpectralBinning::centre_nm(std::size_t i) const noexcept {
  return start_ + (static_cast<double>(i) + 0.5) * step_;
}

std::vector<double> SpectralBinning::centres_nm() const {
  std::vector<double> c(count_);
  for (std::size_t i = 0; i < count_; ++i) c[i] = centre_nm(i);
  return c;
}

std::vector<double> SpectralBinning::edges_nm() const {
  std::vector<double> e(count_ + 1);
  for (std::size_t i = 0; i < count_; ++i) e[i] = lower_edge_nm(i);
  e[count_] = end_;
  return e;
}

std::optional<std::size_t> SpectralBinning::bin_of(double wavelength_nm) const noexcept {
  if (!(wavelength_nm >= start_ && wavelength_nm < end_)) return std::nullopt;
  const auto i = static_cast<std::size_t>((wavelength_nm - start_) / step_);
  return i < count_ ? i : count_ - 1;  // rounding just below end
}

std::string SpectralBinning::to_string() const {
  return shortest(start_) + ":" + shortest(end_) + ":" + shortest(step_);
}

}  // namespace candela
