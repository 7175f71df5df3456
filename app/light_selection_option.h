#pragma once
// `--light-selection power|uniform|spatial`: how next-event estimation chooses a light (lights/light_sampler.h),
// for the commands that render images (render, converge).

#include <CLI/CLI.hpp>
#include <string>

#include "lights/light_sampler.h"

namespace candela {

void add_light_selection_option(CLI::App& command, std::string& selection);
// One of the option's values (CLI11 has checked it); std::invalid_argument otherwise.
LightSelection parse_light_selection(const std::string& selection);

}  // namespace candela
