#include "imaging/png_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "imaging/display_pipeline.h"
#include "imaging/ocio_config.h"
#include "imaging/png_reader.h"
#include "imaging/render_metadata.h"
#include "scratch_directory.h"

namespace candela {
namespace {

using test::ScratchDirectory;

Rgb8Image pattern(int w, int h) {
  Rgb8Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.set_pixel(x, y, {static_cast<std::uint8_t>(40 * x), static_cast<std::uint8_t>(80 * y),
                             static_cast<std::uint8_t>(255 - x - y)});
  return image;
}

TEST(imaging_Png, RoundTripsPixelsSizeAndText) {
  ScratchDirectory dir;
  const Rgb8Image image = pattern(5, 3);
  RenderMetadata meta;
  meta.samples_per_pixel = 64;
  meta.integrator = "path";
  meta.extra["candela.display"] = "sRGB";
  meta.extra["candela.note"] = "λ 555 nm";  // not Latin-1: iTXt
  write_png(dir / "p.png", image, meta.to_strings());
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"p.png"});

  const PngContents png = read_png(dir / "p.png");
  EXPECT_EQ(png.image.width(), 5);
  EXPECT_EQ(png.image.height(), 3);
  EXPECT_TRUE(std::equal(png.image.data().begin(), png.image.data().end(), image.data().begin()));
  EXPECT_EQ(png.text.at("candela.samplesPerPixel"), "64");
  EXPECT_EQ(png.text.at("candela.integrator"), "path");
  EXPECT_EQ(png.text.at("candela.display"), "sRGB");
  EXPECT_EQ(png.text.at("candela.note"), "λ 555 nm");
  EXPECT_EQ(png.text.at("software").rfind("Candela ", 0), 0u);
}

TEST(imaging_Png, DisplayPipelineOutputWritesAndReadsBack) {
  ScratchDirectory dir;
  XyzImage xyz(64, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x) xyz.set_xyz(x, y, {x * 10.0, x * 10.0 + y, 5.0 * y});
  const DisplayOutput out = DisplayPipeline(bundled_ocio_config_path(), "sRGB", "ACES 1.0 SDR").render(xyz);
  write_png(dir / "render.png", out.image);
  const PngContents png = read_png(dir / "render.png");
  EXPECT_EQ(png.image.width(), 64);
  EXPECT_EQ(png.image.height(), 40);
  EXPECT_TRUE(std::equal(png.image.data().begin(), png.image.data().end(), out.image.data().begin()));
}

TEST(imaging_Png, ThrowsAndLeavesNoFileWhenTheDirectoryIsUnwritable) {
  ScratchDirectory dir;
  std::ofstream(dir / "plain-file") << "x";
  for (const auto& path : {dir / "missing" / "p.png", dir / "plain-file" / "p.png"}) {
    try {
      write_png(path, pattern(2, 2));
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain-file"});
}

TEST(imaging_Png, RejectsBadKeywordsEmptyImagesAndUnreadableFiles) {
  ScratchDirectory dir;
  EXPECT_THROW(write_png(dir / "a.png", pattern(1, 1), {{"", "x"}}), std::invalid_argument);
  EXPECT_THROW(write_png(dir / "a.png", pattern(1, 1), {{std::string(80, 'k'), "x"}}), std::invalid_argument);
  EXPECT_THROW(write_png(dir / "a.png", Rgb8Image()), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
  std::ofstream(dir / "fake.png") << "not a png";
  EXPECT_THROW(read_png(dir / "fake.png"), std::runtime_error);
  EXPECT_THROW(read_png(dir / "none.png"), std::runtime_error);
}

}  // namespace
}  // namespace candela
