#include "imaging/exposure.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace candela {

Exposure Exposure::manual(double ev) {
  if (!std::isfinite(ev)) throw std::invalid_argument("exposure: EV must be finite");
  Exposure e;
  e.automatic_ = false;
  e.ev_ = ev;
  return e;
}

Exposure Exposure::parse(std::string_view text) {
  if (text == "auto") return automatic();
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double ev = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), ev);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(ev))
    throw std::invalid_argument("invalid exposure \"" + std::string(text) +
                                "\": expected \"auto\" or a number of stops (EV), e.g. -1.5");
  return manual(ev);
}

double Exposure::scale_of_ev(double ev) { return std::exp2(ev) / kReferenceLuminance; }
double Exposure::ev_of_scale(double scale) { return std::log2(scale * kReferenceLuminance); }

double Exposure::scale_for(const XyzImage& image) const {
  if (!automatic_) return scale_of_ev(ev_);
  const double mean = log_average_luminance(image);
  return mean > 0.0 ? kMiddleGrey / mean : scale_of_ev(0.0);
}

std::string Exposure::to_string() const {
  if (automatic_) return "auto";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, ev_);
  return std::string(buf, r.ptr);
}

double log_average_luminance(const XyzImage& image) {
  const auto xyz = image.xyz_values();
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 1; i < xyz.size(); i += 3) {
    const double y = xyz[i];
    if (std::isfinite(y) && y > 0.0) {
      sum += std::log(y);
      ++n;
    }
  }
  return n > 0 ? std::exp(sum / static_cast<double>(n)) : 0.0;
}

}  // namespace candela
