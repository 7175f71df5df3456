#include "lights/photometric_file_error.h"

#include <utility>

namespace candela {
namespace {

std::string located(const std::string& file_name, int line, const std::string& message) {
  std::string s = file_name;
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + message;
}

}  // namespace

PhotometricFileError::PhotometricFileError(std::string file_name, int line, std::string message)
    : std::invalid_argument(located(file_name, line, message)),
      file_name_(std::move(file_name)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace candela
