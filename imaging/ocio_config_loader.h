#pragma once
// Internal to the imaging library (includes OpenColorIO): loading and
// validating a config, shared by the classes that run OCIO processors.

#include <OpenColorIO/OpenColorIO.h>

#include <filesystem>
#include <string>
#include <vector>

namespace candela {

namespace OCIO = OCIO_NAMESPACE;

// Config::CreateFromFile + validate(); std::runtime_error naming the path on failure.
OCIO::ConstConfigRcPtr load_ocio_config(const std::filesystem::path& path);

// "\"a\", \"b\", \"c\"" for error messages.
std::string quoted_list(const std::vector<std::string>& names);

std::vector<std::string> active_displays(const OCIO::Config& config);
std::vector<std::string> active_views(const OCIO::Config& config, const std::string& display);

}  // namespace candela
