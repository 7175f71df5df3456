#pragma once
// The error of a rendered image against a deep reference render (an EXR from
// `candela render`, with its Y and stderr.Y channels), for `candela converge`.
//
// The reference is itself noisy: with Yref_p = Ytrue_p + e_p, e_p of variance
// s_p^2 (its stderr.Y squared) and independent of the image being judged,
// E[(Y_p - Yref_p)^2] = E[(Y_p - Ytrue_p)^2] + s_p^2. The reference's own
// contribution is therefore subtracted per pixel:
//   mse     = mean_p [(Y_p - Yref_p)^2 - s_p^2]           (cd/m2)^2
//   rel_mse = sum_p [(Y_p - Yref_p)^2 - s_p^2] / sum_p Yref_p^2
// rel_mse is the mean squared error relative to the mean square of the
// reference, so sqrt(rel_mse) is a relative RMS error (0.01: 1 %). Both are
// unbiased estimates and may come out negative once the image's error is
// below the reference's noise (they are reported as they are, not clamped).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "imaging/xyz_image.h"

namespace candela {

struct ReferenceImage {
  std::string file;
  int width = 0, height = 0;
  std::vector<double> y, y_variance;  // per pixel, row-major, top row first: Y (cd/m2) and stderr.Y^2
};

// Reads the Y and stderr.Y channels. Throws std::invalid_argument naming the file when it cannot be
// read, lacks either channel, or holds a non-finite or negative value.
ReferenceImage load_reference_image(const std::filesystem::path& path);

struct ReferenceImageError {
  double mse = 0.0;                 // noise-corrected, (cd/m2)^2
  double rel_mse = 0.0;             // noise-corrected, dimensionless
  double rel_mse_std_error = 0.0;   // of rel_mse, treating the pixels' terms as independent
  double reference_share = 0.0;     // mean s_p^2 / mean (Y_p - Yref_p)^2: the part of the raw MSE taken out
};

// Throws std::invalid_argument naming the reference's file when the sizes differ.
ReferenceImageError reference_image_error(const XyzImage& image, const ReferenceImage& reference);

}  // namespace candela
