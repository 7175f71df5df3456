#pragma once
// Parsing the text of a JSON scene file into a document. A syntax error or a
// number no double can hold (1e400) is a SceneError naming the file, the line
// and column, and for a number the key path it sits at (camera.position[0]).

#include <nlohmann/json.hpp>
#include <string>

namespace candela {

nlohmann::json parse_json_document(const std::string& text, const std::string& file);

}  // namespace candela
