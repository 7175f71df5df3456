#include "scenes/json_document.h"

#include <cstddef>
#include <string>
#include <vector>

#include "scenes/scene_error.h"

namespace candela {
namespace {

// "line:column" of byte offset `byte` (1-based) in text.
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

// A SAX handler that builds nothing: it follows the key path of the value
// being read, so that the first error can be placed at a key. It runs only
// after a plain parse has failed, to describe the failure.
class KeyPathTracker : public nlohmann::json::json_sax_t {
 public:
  std::size_t error_byte = 0;
  std::string error_path, error_token, error_message;
  int error_id = 0;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    frames_.push_back({false, 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, 0, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::json::exception& ex) override {
    error_byte = position;
    error_token = last_token;
    error_id = ex.id;
    const std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 13: syntax error ...": keep what follows the
    // position, which the caller states as file:line:column.
    const auto colon = what.find(": ");
    error_message = colon == std::string::npos ? what : what.substr(colon + 2);
    error_path = pending_path();
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t count;  // arrays: elements started so far
    std::string key;    // objects: the key being read
  };
  std::vector<Frame> frames_;

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    return true;
  }
  // The path of the value about to be read: an array's next element, an object's current key.
  std::string pending_path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      if (f.array)
        p += "[" + std::to_string(innermost ? f.count : f.count - 1) + "]";
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
};

}  // namespace

nlohmann::json parse_json_document(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    // Parse again, following key paths, to say where.
  }
  KeyPathTracker tracker;
  if (nlohmann::json::sax_parse(text, &tracker) || tracker.error_id == 0)
    throw SceneError(file + ": cannot parse the JSON text");
  if (tracker.error_id == 406) {  // out_of_range.406: a number overflowing a double; placed at its first character
    const std::size_t start = tracker.error_byte + 1 > tracker.error_token.size()
                                  ? tracker.error_byte + 1 - tracker.error_token.size()
                                  : tracker.error_byte;
    throw SceneError(file + ":" + line_column(text, start) + ": " + (tracker.error_path.empty() ? "(top level)" : tracker.error_path) +
                     ": expected a number a double can hold (magnitude below 1.8e308), got " + tracker.error_token);
  }
  throw SceneError(file + ":" + line_column(text, tracker.error_byte) + ": JSON syntax error: " + tracker.error_message);
}

}  // namespace candela
