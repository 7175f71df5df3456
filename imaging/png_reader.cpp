#include "imaging/png_reader.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace candela {
namespace {

// As in png_writer.cpp: libpng longjmps on error, so the functions it can
// jump through hold only plain data.
struct ReadState {
  char message[256];
  png_structp png;
  png_infop info;
};

void on_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Reads the header and sets up 8-bit RGB output; false on failure.
bool read_header(std::FILE* file, ReadState* s, png_uint_32* width, png_uint_32* height) {
  if (setjmp(png_jmpbuf(s->png))) return false;
  png_init_io(s->png, file);
  png_read_info(s->png, s->info);
  png_set_expand(s->png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  png_set_strip_16(s->png);
  png_set_strip_alpha(s->png);
  png_set_gray_to_rgb(s->png);
  png_set_interlace_handling(s->png);
  png_read_update_info(s->png, s->info);
  *width = png_get_image_width(s->png, s->info);
  *height = png_get_image_height(s->png, s->info);
  if (png_get_rowbytes(s->png, s->info) != 3 * static_cast<std::size_t>(*width)) {
    std::snprintf(s->message, sizeof s->message, "unexpected row size after conversion to RGB");
    return false;
  }
  return true;
}

bool read_rows(ReadState* s, png_bytepp rows) {
  if (setjmp(png_jmpbuf(s->png))) return false;
  png_read_image(s->png, rows);
  png_read_end(s->png, s->info);
  return true;
}

}  // namespace

PngContents read_png(const std::filesystem::path& path) {
  const std::string failure = "cannot read PNG image '" + path.string() + "': ";
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw std::runtime_error(failure + std::strerror(errno));
  ReadState s{};
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, on_error, on_warning);
  s.info = s.png ? png_create_info_struct(s.png) : nullptr;
  if (s.info == nullptr) {
    png_destroy_read_struct(&s.png, nullptr, nullptr);
    std::fclose(file);
    throw std::runtime_error(failure + "libpng: out of memory");
  }
  PngContents out;
  png_uint_32 width = 0, height = 0;
  bool ok = read_header(file, &s, &width, &height);
  if (ok && (width == 0 || height == 0 || width > 1u << 24 || height > 1u << 24)) {
    std::snprintf(s.message, sizeof s.message, "unsupported size %ux%u", width, height);
    ok = false;
  }
  std::vector<png_bytep> rows;
  if (ok) {
    out.image = Rgb8Image(static_cast<int>(width), static_cast<int>(height));
    rows.resize(height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = out.image.data().data() + y * out.image.row_bytes();
    ok = read_rows(&s, rows.data());
  }
  if (ok) {
    png_textp text = nullptr;
    const int n = png_get_text(s.png, s.info, &text, nullptr);
    for (int i = 0; i < n; ++i) {
      const std::size_t length = text[i].compression > 0 ? text[i].itxt_length : text[i].text_length;
      out.text[text[i].key] = std::string(text[i].text, length);
    }
  }
  png_destroy_read_struct(&s.png, &s.info, nullptr);
  std::fclose(file);
  if (!ok) throw std::runtime_error(failure + s.message);
  return out;
}

}  // namespace candela
