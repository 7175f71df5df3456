#pragma once
// The error a photometric data file (IES LM-63, EULUMDAT) is rejected with:
// the file's name, the 1-based line the problem was found on, and what was
// expected there. what() reads "name:line: message" ("name: message" when the
// error concerns the whole file, line 0, e.g. it cannot be opened).

#include <stdexcept>
#include <string>

namespace candela {

class PhotometricFileError : public std::invalid_argument {
 public:
  PhotometricFileError(std::string file_name, int line, std::string message);

  const std::string& file_name() const { return file_name_; }
  int line() const { return line_; }                     // 1-based; 0: the whole file
  const std::string& message() const { return message_; }  // without the "name:line: " prefix

 private:
  std::string file_name_;
  int line_;
  std::string message_;
};

}  // namespace candela
