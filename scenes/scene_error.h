#pragma once
// The one exception scene loading throws: its message names the file, the key
// path (e.g. shapes[2].radius) or line, and what was expected.

#include <stdexcept>
#include <string>

namespace candela {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace candela
