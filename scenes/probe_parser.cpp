#include "scenes/probe_parser.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace candela {
namespace {

glm::vec3 unit(JsonObject& o, const std::string& key, glm::vec3 fallback, bool required) {
  const glm::vec3 v = required ? o.vec3(key) : o.vec3_or(key, fallback);
  const float len = glm::length(v);
  if (!(len > 0.0f) || !std::isfinite(len)) o.fail(key, "a non-zero direction");
  return v / len;
}

}  // namespace

ProbeDescription parse_probe(JsonObject o) {
  ProbeDescription p;
  p.key_path = o.path();
  p.name = o.string("name");
  if (p.name.empty()) o.fail("name", "a non-empty name");
  const std::string type = o.string("type");
  p.scotopic = o.boolean_or("scotopic", false);
  if (type == "illuminance") {
    p.kind = ProbeDescription::Kind::illuminance;
    p.position = o.vec3("position");
    p.normal = unit(o, "normal", {0, 1, 0}, true);
  } else if (type == "luminance") {
    p.kind = ProbeDescription::Kind::luminance;
    p.position = o.vec3("position");
    p.direction = unit(o, "direction", {0, 0, -1}, true);
    p.aperture_deg = static_cast<float>(o.number_or("aperture", 0.5, {0.0, 90.0, true}));
  } else if (type == "illuminance_grid") {
    p.kind = ProbeDescription::Kind::illuminance_grid;
    p.corner = o.vec3("corner");
    p.edge1 = o.vec3("edge1");
    p.edge2 = o.vec3("edge2");
    if (!(glm::length(glm::cross(p.edge1, p.edge2)) > 0.0f)) o.fail("edge2", "an edge not parallel to edge1 (zero-area grid)");
    const auto counts = o.numbers("counts", {1.0, 10000.0});
    if (counts.size() != 2 || counts[0] != std::floor(counts[0]) || counts[1] != std::floor(counts[1]))
      o.fail("counts", "[n1, n2], two integers in [1, 10000]");
    p.counts[0] = static_cast<int>(counts[0]), p.counts[1] = static_cast<int>(counts[1]);
    p.normal = unit(o, "normal", glm::normalize(glm::cross(p.edge1, p.edge2)), false);
  } else {
    o.fail("type", "a probe type (illuminance, luminance, illuminance_grid)");
  }
  p.reference = o.optional_number("reference", NumberRange::non_negative());
  p.reference_source = o.string_or("reference_source", "");
  if (!p.reference && !p.reference_source.empty()) o.fail("reference", "a reference value to go with reference_source");
  o.finish();
  return p;
}

}  // namespace candela
