#include "lights/photometric_text.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lights/photometric_file_error.h"

namespace candela {
namespace {

// Ctrl-Z (0x1A) is the DOS end-of-file mark old photometric files still carry.
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\x1a'; }

}  // namespace

std::vector<TextLine> split_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<TextLine> lines;
  std::size_t start = 0;
  int number = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c != '\n' && c != '\r') continue;
    lines.push_back({number++, text.substr(start, i - start)});
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  if (start < text.size()) lines.push_back({number, text.substr(start)});
  return lines;
}

std::string_view trim_blanks(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

void append_tokens(const TextLine& line, bool commas_separate, std::vector<TextToken>& out) {
  const std::string_view t = line.text;
  std::size_t i = 0;
  const auto separator = [&](char c) { return is_blank(c) || (commas_separate && c == ','); };
  while (i < t.size()) {
    while (i < t.size() && separator(t[i])) ++i;
    const std::size_t start = i;
    while (i < t.size() && !separator(t[i])) ++i;
    if (i > start) out.push_back({t.substr(start, i - start), line.number});
  }
}

std::optional<double> parse_decimal(std::string_view token, bool decimal_comma) {
  std::string buffer;
  if (decimal_comma && token.find(',') != std::string_view::npos) {
    if (token.find('.') != std::string_view::npos || token.find(',') != token.rfind(',')) return std::nullopt;
    buffer.assign(token);
    buffer[buffer.find(',')] = '.';
    token = buffer;
  }
  if (token.starts_with('+')) {
    token.remove_prefix(1);
    if (token.starts_with('-') || token.starts_with('+')) return std::nullopt;
  }
  if (token.empty()) return std::nullopt;
  // from_chars would accept "inf" and "nan": require a digit or '.' first (after a sign).
  const std::size_t first = token.starts_with('-') ? 1 : 0;
  if (first >= token.size() || !((token[first] >= '0' && token[first] <= '9') || token[first] == '.'))
    return std::nullopt;
  double value = 0.0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string read_photometric_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PhotometricFileError(path.string(), 0, "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw PhotometricFileError(path.string(), 0, "error while reading the file");
  return s.str();
}

}  // namespace candela
