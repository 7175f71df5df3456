// Malformed counts in IES and EULUMDAT files must give a PhotometricFileError,
// not an allocation decided by the count alone (found while preparing the
// fuzz targets in fuzz/).

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "lights/eulumdat_file.h"
#include "lights/ies_file.h"
#include "lights/photometric_file_error.h"

namespace candela {
namespace {

template <class Parse>
PhotometricFileError error_of(Parse parse) {
  try {
    parse();
  } catch (const PhotometricFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return PhotometricFileError("", 0, "");
}

// A header of 26 lines whose line 26 (the number of lamp sets) is `sets`,
// followed by the 6 lines of one lamp set and nothing else.
std::string ldt_with_lamp_sets(const std::string& sets) {
  std::ostringstream o;
  o << "Candela test data\n1\n1\n1\n0\n2\n90\nR-1\nname\nL-1\nx.ldt\ndate\n";
  o << "600\n600\n80\n580\n580\n0\n0\n0\n0\n100\n85\n1\n0\n" << sets << "\n";
  o << "1\nLED\n1000\n4000 K\n80\n10\n";
  return o.str();
}

TEST(PhotometricSizeLimits, EulumdatHugeLampSetCountIsAnErrorNotAnAllocation) {
  // 999999999 lamp sets of 6 strings and numbers each would be ~100 GB.
  const PhotometricFileError e = error_of([] { (void)parse_eulumdat(ldt_with_lamp_sets("999999999"), "huge.ldt"); });
  EXPECT_EQ(e.file_name(), "huge.ldt");
  EXPECT_EQ(e.line(), 26);
  EXPECT_EQ(e.message(), "the number of standard lamp sets is 999999999, but only 6 lines follow (each lamp set needs 6)");
}

TEST(PhotometricSizeLimits, EulumdatLampSetCountTheFileCanHoldGoesOnToTheNextError) {
  // One lamp set fits in the 6 lines: the parser reads it and stops at the
  // missing direct ratios, as before.
  const PhotometricFileError e = error_of([] { (void)parse_eulumdat(ldt_with_lamp_sets("1"), "short.ldt"); });
  EXPECT_NE(e.message().find("direct ratio 1 of 10"), std::string::npos) << e.what();
}

// An IES file with n vertical angles in 0..180 and n horizontal in 0..360,
// and a single candela value: the n x n table cannot be there.
std::string ies_with_angle_counts(int n) {
  std::ostringstream o;
  o.precision(17);
  o << "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 " << n << " " << n << " 1 2 0 0 0\n1 1 0\n";
  for (int i = 0; i < n; ++i) o << 180.0 * i / (n - 1) << (i + 1 < n ? " " : "\n");
  for (int i = 0; i < n; ++i) o << 360.0 * i / (n - 1) << (i + 1 < n ? " " : "\n");
  o << "7\n";
  return o.str();
}

TEST(PhotometricSizeLimits, IesHugeTableIsReportedWithoutReservingIt) {
  // 60000 x 60000 values would be 28.8 GB, more than a 24 GB machine has: the
  // parser used to reserve them before reading any (std::bad_alloc, or the
  // sanitizer's out-of-memory report). Now the missing second value is named.
  const int n = 60000;
  const std::string text = ies_with_angle_counts(n);
  const PhotometricFileError e = error_of([&] { (void)parse_ies(text, "huge.ies"); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(e.message().find("the file ends before candela value 2 of 3600000000"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace candela
