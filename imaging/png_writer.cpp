#include "imaging/png_writer.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "imaging/atomic_file.h"

namespace candela {
namespace {

// libpng reports errors by longjmp. Everything with a destructor is built by
// the caller before write_rows() runs; write_rows() holds only plain data, so
// the jump skips no destructor.
struct ErrorState {
  char message[256];
};

void on_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Returns false with state->message set on failure.
bool write_rows(std::FILE* file, png_uint_32 width, png_uint_32 height, png_bytepp rows, png_textp text,
                int text_count, ErrorState* state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof state->message, "libpng: out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "libpng: out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool is_ascii(const std::string& s) {
  for (unsigned char c : s)
    if (c >= 0x80) return false;
  return true;
}

void check_keyword(const std::string& key) {
  bool ok = !key.empty() && key.size() <= 79 && key.front() != ' ' && key.back() != ' ' &&
            key.find("  ") == std::string::npos;
  for (unsigned char c : key) ok = ok && ((c >= 32 && c <= 126) || c >= 161);
  if (!ok) throw std::invalid_argument("write_png: \"" + key + "\" is not a valid PNG text keyword");
}

}  // namespace

void write_png(const std::filesystem::path& path, const Rgb8Image& image,
               const std::map<std::string, std::string>& text) {
  if (image.empty()) throw std::invalid_argument("write_png: empty image for '" + path.string() + "'");
  for (const auto& entry : text) check_keyword(entry.first);

  // libpng takes non-const pointers but does not write through them.
  std::vector<std::string> keys, values;
  for (const auto& [k, v] : text) {
    keys.push_back(k);
    values.push_back(v);
  }
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    std::memset(&chunks[i], 0, sizeof chunks[i]);
    const bool ascii = is_ascii(values[i]);
    chunks[i].compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    chunks[i].key = keys[i].data();
    chunks[i].text = values[i].data();
    if (ascii) chunks[i].text_length = values[i].size();
    else chunks[i].itxt_length = values[i].size();
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height()));
  auto* pixels = const_cast<png_bytep>(image.data().data());
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels + y * image.row_bytes();

  write_file_atomically(path, "PNG image", [&](const std::filesystem::path& temp) {
    std::FILE* file = std::fopen(temp.c_str(), "wb");
    if (file == nullptr) throw std::runtime_error("cannot open the temporary file: " + std::string(std::strerror(errno)));
    ErrorState state{};
    const bool written =
        write_rows(file, static_cast<png_uint_32>(image.width()), static_cast<png_uint_32>(image.height()),
                   rows.data(), chunks.data(), static_cast<int>(chunks.size()), &state);
    const bool flushed = std::fflush(file) == 0 && !std::ferror(file);
    const bool closed = std::fclose(file) == 0;
    if (!written) throw std::runtime_error(std::string("libpng: ") + state.message);
    if (!flushed || !closed) throw std::runtime_error("write error: " + std::string(std::strerror(errno)));
  });
}

}  // namespace candela
