#include "lights/eulumdat_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "lights/photometric_file_error.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

struct LdtSpec {
  int isym = 0;
  int mc = 4;
  int ng = 7;  // gamma 0..180 in steps of 180 / (ng - 1)
  int lamps = 1;
  double flux = 1000.0;
  double conversion = 1.0;
  std::function<double(double c, double g)> cd_per_klm = [](double, double) { return 100.0; };
};

std::vector<double> stored_c(const LdtSpec& s) {
  const double dc = 360.0 / s.mc;
  std::vector<double> c;
  int mc1 = 1, mc2 = s.mc;
  if (s.isym == 1) mc2 = 1;
  if (s.isym == 2) mc2 = s.mc / 2 + 1;
  if (s.isym == 3) mc1 = 3 * s.mc / 4 + 1, mc2 = mc1 + s.mc / 2;
  if (s.isym == 4) mc2 = s.mc / 4 + 1;
  for (int k = mc1; k <= mc2; ++k) c.push_back(((k - 1) % s.mc) * dc);
  return c;
}

// Line numbers: C-angle k at 42 + k, gamma k at 42 + Mc + k, intensity n at 42 + Mc + Ng + n.
std::string ldt_text(const LdtSpec& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  const double dc = 360.0 / s.mc, dg = 180.0 / (s.ng - 1);
  o << "Candela test data\n1\n" << s.isym << "\n" << s.mc << "\n" << dc << "\n" << s.ng << "\n" << dg << "\n";
  o << "R-1\nTest luminaire\nL-1\ntest.ldt\n2024 / tests\n";
  o << "600\n600\n80\n580\n580\n0\n0\n0\n0\n";  // 13-21
  o << "100\n85\n" << s.conversion << "\n0\n1\n";  // 22-26
  o << s.lamps << "\nLED 840\n" << s.flux << "\n4000 K\n80\n35.5\n";  // 26a-f
  for (int k = 0; k < 10; ++k) o << 0.5 + 0.05 * k << "\n";
  for (int k = 0; k < s.mc; ++k) o << k * dc << "\n";
  for (int k = 0; k < s.ng; ++k) o << k * dg << "\n";
  for (const double c : stored_c(s))
    for (int k = 0; k < s.ng; ++k) o << s.cd_per_klm(c, k * dg) << "\n";
  return o.str();
}

PhotometricFileError error_of(const std::string& text) {
  try {
    (void)parse_eulumdat(text, "bad.ldt");
  } catch (const PhotometricFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return PhotometricFileError("", 0, "");
}

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) out << (n == line ? with : l) << "\n";
  return out.str();
}

double f_plane(double c, double g) { return 100.0 + c + 0.1 * g; }

TEST(EulumdatFile, HeaderFieldsAndUnits) {
  LdtSpec s;
  s.isym = 1;
  s.mc = 1;
  s.flux = 2000.0;
  s.conversion = 1.5;
  s.cd_per_klm = [](double, double g) { return 300.0 - g; };
  const EulumdatFile f = parse_eulumdat(ldt_text(s), "rot.ldt");
  EXPECT_EQ(f.company, "Candela test data");
  EXPECT_EQ(f.luminaire_name, "Test luminaire");
  EXPECT_EQ(f.symmetry(), CPlaneSymmetry::rotational);
  EXPECT_DOUBLE_EQ(f.light_output_ratio, 85.0);
  ASSERT_EQ(f.lamp_sets.size(), 1u);
  EXPECT_EQ(f.lamp_sets[0].type, "LED 840");
  EXPECT_DOUBLE_EQ(f.lamp_sets[0].watts, 35.5);
  EXPECT_DOUBLE_EQ(f.direct_ratios[9], 0.95);
  ASSERT_TRUE(f.lamp_lumens().has_value());
  EXPECT_DOUBLE_EQ(*f.lamp_lumens(), 2000.0);
  // cd/klm x 2000 lm / 1000 x conversion factor 1.5 = x 3.
  const CandelaTable t = f.table();
  for (double c : {0.0, 77.0, 200.0}) {
    EXPECT_DOUBLE_EQ(t.intensity(c, 0.0), 900.0);
    EXPECT_NEAR(t.intensity(c, 45.0), 3.0 * 255.0, 1e-9);
  }
}

TEST(EulumdatFile, NoSymmetryWrapsFromTheLastPlaneTo360) {
  LdtSpec s;
  s.isym = 0;
  s.mc = 8;
  s.cd_per_klm = f_plane;
  const CandelaTable t = parse_eulumdat(ldt_text(s), "none.ldt").table();
  EXPECT_DOUBLE_EQ(t.intensity(315, 30), f_plane(315, 30));
  EXPECT_NEAR(t.intensity(337.5, 30), 0.5 * (f_plane(315, 30) + f_plane(0, 30)), 1e-9);
  EXPECT_NEAR(t.intensity(-22.5, 30), t.intensity(337.5, 30), 1e-9);
}

TEST(EulumdatFile, SymmetryC0C180) {
  LdtSpec s;
  s.isym = 2;
  s.mc = 8;
  s.cd_per_klm = f_plane;
  const EulumdatFile f = parse_eulumdat(ldt_text(s), "c0.ldt");
  EXPECT_EQ(f.symmetry(), CPlaneSymmetry::plane_c0_c180);
  EXPECT_EQ(f.intensities.size(), 5u * 7u);
  const CandelaTable t = f.table();
  EXPECT_DOUBLE_EQ(t.intensity(270, 60), f_plane(90, 60));
  EXPECT_DOUBLE_EQ(t.intensity(315, 60), f_plane(45, 60));
  EXPECT_DOUBLE_EQ(t.intensity(180, 60), f_plane(180, 60));
}

TEST(EulumdatFile, SymmetryC90C270StoresC270ThroughC90) {
  LdtSpec s;
  s.isym = 3;
  s.mc = 8;
  s.cd_per_klm = [](double c, double g) { return 100.0 + (c >= 270 ? c - 360 : c) + 0.1 * g; };  // -90..90
  const EulumdatFile f = parse_eulumdat(ldt_text(s), "c90.ldt");
  EXPECT_EQ(f.stored_c_angles(), (std::vector<double>{270, 315, 0, 45, 90}));
  const CandelaTable t = f.table();
  EXPECT_DOUBLE_EQ(t.intensity(315, 30), 100.0 - 45 + 3);
  EXPECT_DOUBLE_EQ(t.intensity(225, 30), 100.0 - 45 + 3);  // 180 - 315 = -135 = 225
  EXPECT_DOUBLE_EQ(t.intensity(180, 30), 100.0 + 3);       // mirror of C0
  EXPECT_DOUBLE_EQ(t.intensity(135, 30), 100.0 + 45 + 3);  // mirror of C45
}

TEST(EulumdatFile, SymmetryInBothPlanes) {
  LdtSpec s;
  s.isym = 4;
  s.mc = 8;
  s.cd_per_klm = f_plane;
  const CandelaTable t = parse_eulumdat(ldt_text(s), "q.ldt").table();
  for (double c : {45.0, 135.0, 225.0, 315.0}) EXPECT_DOUBLE_EQ(t.intensity(c, 90), f_plane(45, 90)) << c;
  EXPECT_DOUBLE_EQ(t.intensity(180, 90), f_plane(0, 90));
  EXPECT_DOUBLE_EQ(t.intensity(270, 90), f_plane(90, 90));
}

TEST(EulumdatFile, IsotropicAndCosineFlux) {
  LdtSpec s;
  s.isym = 4;
  s.mc = 24;
  s.ng = 37;  // 5 degree steps
  s.flux = 1500.0;
  s.cd_per_klm = [](double, double) { return 1000.0 / (4.0 * kPi); };  // 1 klm per klm: all the lamp flux
  EXPECT_NEAR(parse_eulumdat(ldt_text(s), "iso.ldt").luminaire_flux() / 1500.0, 1.0, 1e-6);
  s.cd_per_klm = [](double, double g) { return g <= 90.0 ? 1000.0 / kPi * std::cos(g * kPi / 180.0) : 0.0; };
  const double flux = parse_eulumdat(ldt_text(s), "cos.ldt").luminaire_flux();
  const double h = 5.0 * kPi / 180.0;
  EXPECT_NEAR(1.0 - flux / 1500.0, h * h / 12.0, 0.1 * h * h / 12.0);
}

TEST(EulumdatFile, AbsolutePhotometryAndDecimalComma) {
  LdtSpec s;
  s.isym = 1;
  s.mc = 1;
  s.lamps = -1;
  std::string text = ldt_text(s);
  text = replace_line(text, 24, "1,25");  // conversion factor, decimal comma
  const EulumdatFile f = parse_eulumdat(text, "abs.ldt");
  EXPECT_TRUE(f.absolute_photometry());
  EXPECT_FALSE(f.lamp_lumens().has_value());
  EXPECT_DOUBLE_EQ(f.conversion_factor, 1.25);
  EXPECT_DOUBLE_EQ(f.table().intensity(0, 0), 125.0);
}

TEST(EulumdatFile, ErrorsNameTheLine) {
  LdtSpec s;
  s.isym = 2;
  s.mc = 8;
  s.cd_per_klm = f_plane;
  const std::string good = ldt_text(s);
  PhotometricFileError e = error_of(replace_line(good, 3, "7"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("Isym"), std::string::npos) << e.what();
  e = error_of(replace_line(good, 4, "eight"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.message().find("Mc"), std::string::npos) << e.what();
  e = error_of(replace_line(good, 29, "-"));
  EXPECT_EQ(e.line(), 29);
  EXPECT_NE(e.message().find("luminous flux of lamp set 1"), std::string::npos) << e.what();
  // Isym 2 needs C-plane Mc/2 + 1 = 5 (line 42 + 5) at 180.
  e = error_of(replace_line(good, 47, "181"));
  EXPECT_EQ(e.line(), 47);
  EXPECT_NE(e.message().find("180"), std::string::npos) << e.what();
  // Gamma angles must increase: gamma 3 is line 42 + 8 + 3.
  e = error_of(replace_line(good, 53, "10"));
  EXPECT_EQ(e.line(), 53);
  // A non-numeric intensity: the 9th value (C 45, gamma 30) at line 42 + 8 + 7 + 9.
  e = error_of(replace_line(good, 66, "1O5"));
  EXPECT_EQ(e.line(), 66);
  EXPECT_NE(e.message().find("C 45, gamma 30"), std::string::npos) << e.what();
  // Truncated: the last intensity line missing; the error names the last line there is.
  const std::string truncated = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
  e = error_of(truncated);
  EXPECT_EQ(e.line(), 42 + 8 + 7 + 5 * 7 - 1);
  EXPECT_NE(e.message().find("luminous intensity 35 of 35"), std::string::npos) << e.what();
  // Truncated in the header.
  EXPECT_EQ(error_of("company\n1\n0\n").line(), 3);
}

}  // namespace
}  // namespace candela
