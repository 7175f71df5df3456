#pragma once
// The text layer shared by the photometric file parsers (IES LM-63,
// EULUMDAT): lines with their 1-based numbers (LF, CR LF and lone CR all end
// a line), tokens that remember the line they came from, and strict number
// parsing (the whole token must be a finite decimal number).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace candela {

struct TextLine {
  int number = 0;         // 1-based
  std::string_view text;  // without the line terminator
};

struct TextToken {
  std::string_view text;
  int line = 0;
};

// The lines of text (a final terminator does not start an empty line). A
// UTF-8 byte-order mark at the start is dropped.
std::vector<TextLine> split_lines(std::string_view text);

// text without leading and trailing blanks (space, tab, form feed, vertical
// tab, and the DOS end-of-file mark Ctrl-Z).
std::string_view trim_blanks(std::string_view text);

// Appends the tokens of line to out: separated by blanks (as above), and also by commas
// when commas_separate (LM-63 allows "a comma, a space, multiple spaces" as
// delimiters).
void append_tokens(const TextLine& line, bool commas_separate, std::vector<TextToken>& out);

// The value of a token that is entirely a finite decimal number ("12",
// "-1", "+0.5", ".5", "1.", "2.5E+03"); nullopt otherwise. With
// decimal_comma a single ',' (and no '.') is read as the decimal point.
std::optional<double> parse_decimal(std::string_view token, bool decimal_comma = false);

// The file's bytes; throws PhotometricFileError (line 0) when it cannot be read.
std::string read_photometric_text(const std::filesystem::path& path);

}  // namespace candela
