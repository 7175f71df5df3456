#include "lights/eulumdat_file.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lights/photometric_file_error.h"
#include "lights/photometric_text.h"

namespace candela {
namespace {

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string q = "'" + std::string(s.substr(0, kMax));
  if (s.size() > kMax) q += "...";
  return q + "'";
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Stored planes Mc1..Mc2 (1-based, inclusive) for Isym.
std::pair<int, int> stored_planes(int isym, int mc) {
  switch (isym) {
    case 1: return {1, 1};
    case 2: return {1, mc / 2 + 1};
    case 3: return {3 * mc / 4 + 1, 3 * mc / 4 + 1 + mc / 2};
    case 4: return {1, mc / 4 + 1};
    default: return {1, mc};
  }
}

class LineReader {
 public:
  LineReader(const std::vector<TextLine>& lines, const std::string& file_name)
      : lines_(lines), file_name_(file_name) {}

  // The next line's text (trimmed), described by what.
  std::string_view text(const std::string& what) {
    if (next_ >= lines_.size())
      throw PhotometricFileError(file_name_, lines_.empty() ? 1 : lines_.back().number,
                                 "the file ends before line " + std::to_string(next_ + 1) + " (" + what + ")");
    return trim_blanks(lines_[next_++].text);
  }
  double number(const std::string& what) {
    const std::string_view t = text(what);
    const auto v = parse_decimal(t, true);
    if (!v) throw PhotometricFileError(file_name_, line(), "expected a number for " + what + ", found " + quoted(t));
    return *v;
  }
  int integer(const std::string& what) {
    const double v = number(what);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      throw PhotometricFileError(file_name_, line(), "expected a whole number for " + what + ", found " + number_text(v));
    return static_cast<int>(v);
  }
  int line() const { return static_cast<int>(next_); }  // 1-based number of the line last read
  std::size_t next_index() const { return next_; }
  std::size_t remaining() const { return lines_.size() - next_; }

 private:
  const std::vector<TextLine>& lines_;
  const std::string& file_name_;
  std::size_t next_ = 0;
};

class TokenReader {
 public:
  TokenReader(std::vector<TextToken> tokens, const std::string& file_name, int eof_line)
      : tokens_(std::move(tokens)), file_name_(file_name), eof_line_(eof_line) {}

  template <class What>
  double number(const What& what) {
    if (pos_ >= tokens_.size())
      throw PhotometricFileError(file_name_, tokens_.empty() ? eof_line_ : tokens_.back().line,
                                 "the file ends before " + what());
    const TextToken& t = tokens_[pos_++];
    const auto v = parse_decimal(t.text, true);
    if (!v) throw PhotometricFileError(file_name_, t.line, "expected a number for " + what() + ", found " + quoted(t.text));
    return *v;
  }
  int line() const { return pos_ > 0 ? tokens_[pos_ - 1].line : eof_line_; }
  bool done() const { return pos_ >= tokens_.size(); }
  const TextToken& peek() const { return tokens_[pos_]; }
  std::size_t remaining() const { return tokens_.size() - pos_; }

 private:
  std::vector<TextToken> tokens_;
  std::size_t pos_ = 0;
  const std::string& file_name_;
  int eof_line_;
};

}  // namespace

std::optional<double> EulumdatFile::lamp_lumens() const {
  if (absolute_photometry()) return std::nullopt;
  return lamp_sets.front().total_flux;
}

double EulumdatFile::candela_scale() const { return lamp_sets.front().total_flux / 1000.0 * conversion_factor; }

CPlaneSymmetry EulumdatFile::symmetry() const {
  switch (symmetry_indicator) {
    case 1: return CPlaneSymmetry::rotational;
    case 2: return CPlaneSymmetry::plane_c0_c180;
    case 3: return CPlaneSymmetry::plane_c90_c270;
    case 4: return CPlaneSymmetry::quadrant;
    default: return CPlaneSymmetry::none;
  }
}

std::vector<double> EulumdatFile::stored_c_angles() const {
  const auto [mc1, mc2] = stored_planes(symmetry_indicator, c_plane_count);
  std::vector<double> c;
  for (int k = mc1; k <= mc2; ++k) c.push_back(c_angles[static_cast<std::size_t>((k - 1) % c_plane_count)]);
  return c;
}

CandelaTable EulumdatFile::table() const {
  std::vector<double> cd = intensities;
  const double k = candela_scale();
  for (double& v : cd) v *= k;
  return CandelaTable::from_planes(symmetry(), stored_c_angles(), gamma_angles, cd);
}

EulumdatFile parse_eulumdat(std::string_view text, std::string file_name) {
  EulumdatFile f;
  f.file_name = std::move(file_name);
  const std::string& name = f.file_name;
  const std::vector<TextLine> lines = split_lines(text);
  LineReader r(lines, name);
  const auto fail = [&](int line, const std::string& message) { throw PhotometricFileError(name, line, message); };

  f.company = std::string(r.text("company identification"));
  f.type_indicator = r.integer("the type indicator Ityp");
  if (f.type_indicator < 0 || f.type_indicator > 3)
    fail(r.line(), "the type indicator Ityp must be 0..3, found " + std::to_string(f.type_indicator));
  f.symmetry_indicator = r.integer("the symmetry indicator Isym");
  if (f.symmetry_indicator < 0 || f.symmetry_indicator > 4)
    fail(r.line(), "the symmetry indicator Isym must be 0..4, found " + std::to_string(f.symmetry_indicator));
  const int isym_line = r.line();
  f.c_plane_count = r.integer("the number of C-planes Mc");
  const int mc = f.c_plane_count;
  if (mc < 1) fail(r.line(), "the number of C-planes Mc must be at least 1, found " + std::to_string(mc));
  if ((f.symmetry_indicator == 2 && mc % 2 != 0) || ((f.symmetry_indicator == 3 || f.symmetry_indicator == 4) && mc % 4 != 0))
    fail(r.line(), "Isym " + std::to_string(f.symmetry_indicator) + " needs Mc divisible by " +
                       (f.symmetry_indicator == 2 ? "2" : "4") + ", found " + std::to_string(mc));
  if (f.symmetry_indicator != 1 && mc < 2)
    fail(r.line(), "Isym " + std::to_string(f.symmetry_indicator) + " needs at least 2 C-planes, found " + std::to_string(mc));
  f.c_plane_spacing = r.number("the C-plane spacing Dc");
  f.gamma_count = r.integer("the number of intensities per C-plane Ng");
  const int ng = f.gamma_count;
  if (ng < 2) fail(r.line(), "the number of intensities per C-plane Ng must be at least 2, found " + std::to_string(ng));
  f.gamma_spacing = r.number("the gamma spacing Dg");
  f.report_number = std::string(r.text("the measurement report number"));
  f.luminaire_name = std::string(r.text("the luminaire name"));
  f.luminaire_number = std::string(r.text("the luminaire number"));
  f.file_name_field = std::string(r.text("the file name"));
  f.date_user = std::string(r.text("the date / user"));
  f.luminaire_length = r.number("the luminaire length/diameter (mm)");
  f.luminaire_width = r.number("the luminaire width (mm)");
  f.luminaire_height = r.number("the luminaire height (mm)");
  f.luminous_length = r.number("the luminous area length/diameter (mm)");
  f.luminous_width = r.number("the luminous area width (mm)");
  f.luminous_height[0] = r.number("the luminous area height at C0 (mm)");
  f.luminous_height[1] = r.number("the luminous area height at C90 (mm)");
  f.luminous_height[2] = r.number("the luminous area height at C180 (mm)");
  f.luminous_height[3] = r.number("the luminous area height at C270 (mm)");
  f.downward_flux_fraction = r.number("the downward flux fraction DFF (%)");
  f.light_output_ratio = r.number("the light output ratio LORL (%)");
  f.conversion_factor = r.number("the conversion factor for luminous intensities");
  if (!(f.conversion_factor > 0.0))
    fail(r.line(), "the conversion factor for luminous intensities must be positive, found " + number_text(f.conversion_factor));
  f.tilt = r.number("the tilt during measurement");
  const int sets = r.integer("the number of standard lamp sets n");
  if (sets < 1) fail(r.line(), "the number of standard lamp sets must be at least 1, found " + std::to_string(sets));
  // Each lamp set takes 6 lines (26a-f) and 10 direct ratios follow: a count
  // the file cannot hold is rejected before anything is allocated for it.
  if (static_cast<std::size_t>(sets) > r.remaining() / 6)
    fail(r.line(), "the number of standard lamp sets is " + std::to_string(sets) + ", but only " +
                       std::to_string(r.remaining()) + " lines follow (each lamp set needs 6)");
  f.lamp_sets.resize(static_cast<std::size_t>(sets));
  const auto set_label = [&](const char* what, std::size_t k) {
    return std::string(what) + " of lamp set " + std::to_string(k + 1);
  };
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k) {
    f.lamp_sets[k].lamp_count = r.integer(set_label("the number of lamps", k));
    if (f.lamp_sets[k].lamp_count == 0) fail(r.line(), set_label("the number of lamps", k) + " must not be 0");
  }
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k) f.lamp_sets[k].type = std::string(r.text(set_label("the lamp type", k)));
  int flux_line = 0;
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k) {
    f.lamp_sets[k].total_flux = r.number(set_label("the total luminous flux", k));
    if (k == 0) flux_line = r.line();
  }
  if (!(f.lamp_sets[0].total_flux > 0.0))
    fail(flux_line, "the total luminous flux of lamp set 1 must be positive (it converts cd/klm to cd), found " +
                        number_text(f.lamp_sets[0].total_flux));
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k) f.lamp_sets[k].colour = std::string(r.text(set_label("the colour", k)));
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k)
    f.lamp_sets[k].colour_rendering = std::string(r.text(set_label("the colour rendering", k)));
  for (std::size_t k = 0; k < f.lamp_sets.size(); ++k) f.lamp_sets[k].watts = r.number(set_label("the wattage", k));
  for (std::size_t k = 0; k < f.direct_ratios.size(); ++k)
    f.direct_ratios[k] = r.number("direct ratio " + std::to_string(k + 1) + " of 10");

  // The angle and intensity blocks: numbers however they are spread over lines.
  std::vector<TextToken> tokens;
  for (std::size_t i = r.next_index(); i < lines.size(); ++i) append_tokens(lines[i], false, tokens);
  TokenReader t(std::move(tokens), name, r.line());
  std::vector<int> c_lines;
  for (int i = 0; i < mc; ++i) {
    const double c = t.number([&] { return "C-angle " + std::to_string(i + 1) + " of " + std::to_string(mc); });
    if (i == 0 && c != 0.0) fail(t.line(), "the first C-angle must be 0, found " + number_text(c));
    if (i > 0 && !(c > f.c_angles.back() && c < 360.0))
      fail(t.line(), "C-angles must increase within 0..360 degrees, found " + number_text(c) + " after " +
                         number_text(f.c_angles.back()));
    f.c_angles.push_back(c);
    c_lines.push_back(t.line());
  }
  const auto require_c = [&](int index, double expected) {  // 0-based plane index
    const double c = f.c_angles[static_cast<std::size_t>(index)];
    if (std::abs(c - expected) > 1e-6)
      fail(c_lines[static_cast<std::size_t>(index)],
           "Isym " + std::to_string(f.symmetry_indicator) + " needs C-plane " + std::to_string(index + 1) + " at " +
               number_text(expected) + " degrees, found " + number_text(c));
  };
  if (f.symmetry_indicator == 2) require_c(mc / 2, 180.0);
  if (f.symmetry_indicator == 3) {
    require_c(mc / 4, 90.0);
    require_c(3 * mc / 4, 270.0);
  }
  if (f.symmetry_indicator == 4) require_c(mc / 4, 90.0);
  for (int i = 0; i < ng; ++i) {
    const double g = t.number([&] { return "gamma angle " + std::to_string(i + 1) + " of " + std::to_string(ng); });
    if (!(g >= 0.0 && g <= 180.0)) fail(t.line(), "gamma angles must lie within 0..180 degrees, found " + number_text(g));
    if (i > 0 && !(g > f.gamma_angles.back()))
      fail(t.line(), "gamma angles must increase, found " + number_text(g) + " after " + number_text(f.gamma_angles.back()));
    f.gamma_angles.push_back(g);
  }
  const auto [mc1, mc2] = stored_planes(f.symmetry_indicator, mc);
  const int planes = mc2 - mc1 + 1;
  const std::size_t total = static_cast<std::size_t>(planes) * static_cast<std::size_t>(ng);
  // A count the file cannot back with values must not reserve gigabytes:
  // reserve only what the remaining numbers can fill (the loop below then
  // stops at the first missing value, naming it and its line).
  f.intensities.reserve(std::min(total, t.remaining()));
  for (int p = 0; p < planes; ++p) {
    const double c = f.c_angles[static_cast<std::size_t>((mc1 - 1 + p) % mc)];
    for (int g = 0; g < ng; ++g) {
      const double v = t.number([&] {
        return "luminous intensity " + std::to_string(f.intensities.size() + 1) + " of " + std::to_string(total) +
               " (C " + number_text(c) + ", gamma " + number_text(f.gamma_angles[static_cast<std::size_t>(g)]) +
               ", cd/klm)";
      });
      if (!(v >= 0.0)) fail(t.line(), "luminous intensities must not be negative, found " + number_text(v));
      f.intensities.push_back(v);
    }
  }
  if (!t.done())
    fail(t.peek().line, "unexpected " + quoted(t.peek().text) + " after the " + std::to_string(total) +
                            " luminous intensities (do Mc, Ng and Isym match the data?)");
  try {
    (void)f.table();
  } catch (const std::invalid_argument& e) {
    fail(isym_line, e.what());
  }
  return f;
}

EulumdatFile read_eulumdat_file(const std::filesystem::path& path) {
  return parse_eulumdat(read_photometric_text(path), path.string());
}

}  // namespace candela
