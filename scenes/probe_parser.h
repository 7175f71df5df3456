#pragma once
// Reads one entry of the scene's "probes" array.

#include "scenes/json_reader.h"
#include "scenes/probe_description.h"

namespace candela {

ProbeDescription parse_probe(JsonObject o);

}  // namespace candela
