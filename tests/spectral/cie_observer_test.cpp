#include "spectral/cie_observer.h"

#include <gtest/gtest.h>

#include "spectral/cie_data.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

TEST(CieObserver, PhotopicPeakAndIntegral) {
  EXPECT_DOUBLE_EQ(photopic_v()(555.0), 1.0);
  EXPECT_EQ(&photopic_v(), &cie_y_bar());
  // integral of V over the table: 106.857 nm (CIE, 1 nm tables), to 0.01 %.
  const double integral = integrate(photopic_v(), kCieMinNm, kCieMaxNm);
  EXPECT_NEAR(integral / 106.857, 1.0, 1e-4) << integral;
}

TEST(CieObserver, TablesHaveTheirPublishedExtent) {
  EXPECT_EQ(cie_data::cie1931_x().size, 95u);
  EXPECT_EQ(cie_data::cie1931_x().start_nm, 360.0);
  EXPECT_EQ(cie_data::cie1951_scotopic().size, 401u);
  EXPECT_EQ(cie_data::cie1951_scotopic().start_nm, 380.0);
  EXPECT_EQ(cie_y_bar()(359.0), 0.0);
  EXPECT_EQ(cie_y_bar()(831.0), 0.0);
}

TEST(CieObserver, ScotopicPeak) {
  EXPECT_DOUBLE_EQ(scotopic_v()(507.0), 1.0);
  EXPECT_DOUBLE_EQ(scotopic_v()(555.0), 0.402);
  // V' rises monotonically to its plateau at 506-508 nm and falls after: a check of the transcription.
  const auto t = cie_data::cie1951_scotopic().span();
  for (std::size_t i = 1; i <= 126; ++i) EXPECT_GE(t[i], t[i - 1]) << 380 + i << " nm";
  for (std::size_t i = 129; i < t.size(); ++i) EXPECT_LE(t[i], t[i - 1]) << 380 + i << " nm";
}

TEST(CieObserver, SampledMatchingFunctions) {
  const auto w = SampledWavelengths::sample_uniform(0.5);
  const auto bar = sample_xyz_bar(w);
  for (int i = 0; i < SampledWavelengths::kSize; ++i) {
    EXPECT_FLOAT_EQ(bar.x[i], static_cast<float>(cie_x_bar()(w[i])));
    EXPECT_FLOAT_EQ(bar.y[i], static_cast<float>(cie_y_bar()(w[i])));
    EXPECT_FLOAT_EQ(bar.z[i], static_cast<float>(cie_z_bar()(w[i])));
  }
}

}  // namespace
}  // namespace candela
