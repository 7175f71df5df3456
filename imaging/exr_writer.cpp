#include "imaging/exr_writer.h"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "imaging/atomic_file.h"
#include "imaging/exr_spectral_layout.h"
#include "imaging/non_finite_values.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

constexpr int kStripRows = 64;  // scanlines converted and handed to OpenEXR at a time
constexpr const char* kXyzNames[3] = {"X", "Y", "Z"};
constexpr const char* kRgbNames[3] = {"R", "G", "B"};
// Names OpenEXR gives meaning to in multi-part and tiled files.
constexpr std::array<const char*, 5> kReservedNames = {"name", "type", "version", "chunkCount", "tiles"};

Imf::Header make_header(const XyzImage& image, const RenderMetadata& metadata,
                        const std::vector<std::string>& spectral_names, const std::vector<ExrExtraChannel>& extra) {
  // to_strings() validates the extra names against Candela's own.
  const std::map<std::string, std::string> strings = metadata.to_strings();

  Imf::Header header(image.width(), image.height());
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const char* n : kXyzNames) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
  for (const char* n : kRgbNames) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
  for (const std::string& n : spectral_names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
  if (image.has_y_standard_error()) {
    header.channels().insert(kYStandardErrorChannel, Imf::Channel(Imf::FLOAT));
    header.insert(kStandardErrorUnitsKey, Imf::StringAttribute(kStandardErrorUnits));
  }

  const std::size_t pixels = static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height());
  for (const ExrExtraChannel& c : extra) {
    const bool is_uint = !c.uint_values.empty();
    if (c.name.empty() || header.channels().findChannel(c.name))
      throw std::invalid_argument("write_exr: extra channel '" + c.name + "' is empty or clashes with a channel");
    if ((is_uint ? c.uint_values.size() : c.float_values.size()) != pixels)
      throw std::invalid_argument("write_exr: extra channel '" + c.name + "' does not have one value per pixel");
    header.channels().insert(c.name, Imf::Channel(is_uint ? Imf::UINT : Imf::FLOAT));
  }

  Imf::addChromaticities(header, Imf::Chromaticities());  // Rec.709 primaries, D65: the R, G, B channels
  Imf::addWhiteLuminance(header, 1.0f);                    // RGB (1, 1, 1) is 1 cd/m^2
  header.insert(kXyzUnitsKey, Imf::StringAttribute(kXyzUnits));
  header.insert(kRgbUnitsKey, Imf::StringAttribute(kRgbUnits));
  if (image.has_spectral()) {
    header.insert(kSpectralLayoutVersionAttribute, Imf::StringAttribute(kSpectralLayoutVersion));
    header.insert(kEmissiveUnitsAttribute, Imf::StringAttribute(kEmissiveUnits));
    header.insert(kSpectralUnitsKey, Imf::StringAttribute(kSpectralUnits));
    if (image.binning()) header.insert(kSpectralBinningKey, Imf::StringAttribute(image.binning()->to_string()));
  }
  if (metadata.samples_per_pixel) header.insert(kSamplesPerPixelKey, Imf::IntAttribute(*metadata.samples_per_pixel));
  if (metadata.render_time_seconds)
    header.insert(kRenderTimeSecondsKey, Imf::DoubleAttribute(*metadata.render_time_seconds));
  for (const auto& [key, value] : strings) {
    if (key == kSamplesPerPixelKey || key == kRenderTimeSecondsKey) continue;  // typed above
    const bool reserved = std::find(kReservedNames.begin(), kReservedNames.end(), key) != kReservedNames.end();
    if (reserved || header.find(key) != header.end())
      throw std::invalid_argument("write_exr: metadata attribute '" + key +
                                  "' clashes with an attribute the EXR writer sets");
    header.insert(key, Imf::StringAttribute(value));
  }
  return header;
}

// Converts and writes the scanlines in strips, so that the float copies made
// for sanitising never exceed kStripRows rows.
std::size_t write_pixels(Imf::OutputFile& file, const XyzImage& image,
                         const std::vector<std::string>& spectral_names, std::vector<ExrExtraChannel> extra) {
  const int w = image.width(), h = image.height();
  const std::size_t bins = image.bin_count();
  const std::size_t strip_pixels = static_cast<std::size_t>(w) * kStripRows;
  std::vector<float> xyz(3 * strip_pixels), rgb(3 * strip_pixels), spectral(bins * strip_pixels);
  std::vector<float> y_error(image.has_y_standard_error() ? strip_pixels : 0);
  const auto& m = linear_srgb().xyz_to_rgb_matrix().m;
  const std::size_t px_stride = 3 * sizeof(float);
  const std::size_t bin_stride = bins * sizeof(float);
  std::size_t replaced = 0;
  for (ExrExtraChannel& c : extra) replaced += replace_non_finite_with_zero(std::span<float>(c.float_values));

  for (int y0 = 0; y0 < h; y0 += kStripRows) {
    const int rows = std::min(kStripRows, h - y0);
    const std::size_t first = static_cast<std::size_t>(y0) * static_cast<std::size_t>(w);
    const std::size_t count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(w);

    const auto src_xyz = image.xyz_values().subspan(3 * first, 3 * count);
    std::copy(src_xyz.begin(), src_xyz.end(), xyz.begin());
    replaced += replace_non_finite_with_zero(std::span<float>(xyz).first(3 * count));
    for (std::size_t i = 0; i < count; ++i) {
      const double x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      for (int c = 0; c < 3; ++c)
        rgb[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(m[c][0] * x + m[c][1] * y + m[c][2] * z);
    }
    replaced += replace_non_finite_with_zero(std::span<float>(rgb).first(3 * count));
    if (bins > 0) {
      const auto src = image.spectral_values().subspan(bins * first, bins * count);
      std::copy(src.begin(), src.end(), spectral.begin());
      replaced += replace_non_finite_with_zero(std::span<float>(spectral).first(bins * count));
    }

    if (!y_error.empty()) {
      const auto src = image.y_standard_error_values().subspan(first, count);
      std::copy(src.begin(), src.end(), y_error.begin());
      replaced += replace_non_finite_with_zero(std::span<float>(y_error).first(count));
    }

    const IMATH_NAMESPACE::V2i origin(0, y0);
    Imf::FrameBuffer fb;
    for (std::size_t c = 0; c < 3; ++c) {
      fb.insert(kXyzNames[c], Imf::Slice::Make(Imf::FLOAT, xyz.data() + c, origin, w, rows, px_stride));
      fb.insert(kRgbNames[c], Imf::Slice::Make(Imf::FLOAT, rgb.data() + c, origin, w, rows, px_stride));
    }
    for (std::size_t b = 0; b < bins; ++b)
      fb.insert(spectral_names[b], Imf::Slice::Make(Imf::FLOAT, spectral.data() + b, origin, w, rows, bin_stride));
    if (!y_error.empty())
      fb.insert(kYStandardErrorChannel,
                Imf::Slice::Make(Imf::FLOAT, y_error.data(), origin, w, rows, sizeof(float)));
    for (ExrExtraChannel& c : extra) {
      // Slices address the whole image; OpenEXR reads only the rows of this strip.
      if (!c.uint_values.empty())
        fb.insert(c.name, Imf::Slice::Make(Imf::UINT, c.uint_values.data(), IMATH_NAMESPACE::V2i(0, 0), w, h,
                                           sizeof(std::uint32_t)));
      else
        fb.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.float_values.data(), IMATH_NAMESPACE::V2i(0, 0), w, h,
                                           sizeof(float)));
    }
    file.setFrameBuffer(fb);
    file.writePixels(rows);
  }
  return replaced;
}

}  // namespace

ExrWriteResult write_exr(const std::filesystem::path& path, const XyzImage& image, const RenderMetadata& metadata) {
  return write_exr(path, image, metadata, {});
}

ExrWriteResult write_exr(const std::filesystem::path& path, const XyzImage& image, const RenderMetadata& metadata,
                         const std::vector<ExrExtraChannel>& extra) {
  if (image.empty()) throw std::invalid_argument("write_exr: empty image for '" + path.string() + "'");
  std::vector<std::string> spectral_names;
  for (double nm : image.bin_centres_nm()) spectral_names.push_back(spectral_channel_name(nm));
  for (std::size_t i = 1; i < spectral_names.size(); ++i)
    if (spectral_names[i] == spectral_names[i - 1])
      throw std::invalid_argument("write_exr: bin centres " + spectral_names[i] +
                                  " coincide at the layout's 6-decimal precision");
  const Imf::Header header = make_header(image, metadata, spectral_names, extra);

  ExrWriteResult result;
  write_file_atomically(path, "EXR image", [&](const std::filesystem::path& temp) {
    {
      Imf::OutputFile file(temp.c_str(), header);
      result.non_finite_values = write_pixels(file, image, spectral_names, extra);
    }
    // OutputFile's destructor writes the line offset table and swallows
    // errors; reading the header back proves the file is whole.
    Imf::InputFile check(temp.c_str());
    if (!check.isComplete()) throw std::runtime_error("the written file is incomplete");
  });
  return result;
}

}  // namespace candela
