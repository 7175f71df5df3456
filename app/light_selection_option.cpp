#include "app/light_selection_option.h"

#include <stdexcept>

namespace candela {

void add_light_selection_option(CLI::App& command, std::string& selection) {
  command
      .add_option("--light-selection", selection,
                  "Next-event light choice: power (proportional to radiant power), uniform, or spatial (by the most "
                  "irradiance each light can give the shading point, with 0.1 % of the power choice kept)")
      ->check(CLI::IsMember({"power", "uniform", "spatial"}))
      ->capture_default_str();
}

LightSelection parse_light_selection(const std::string& selection) {
  if (selection == "power") return LightSelection::power;
  if (selection == "uniform") return LightSelection::uniform;
  if (selection == "spatial") return LightSelection::spatial;
  throw std::invalid_argument("--light-selection: expected power, uniform or spatial, got '" + selection + "'");
}

}  // namespace candela
