#include "imaging/ocio_color_conversion.h"

#include <stdexcept>
#include <vector>

#include "imaging/ocio_config.h"
#include "imaging/ocio_config_loader.h"

namespace candela {

struct OcioColorConversion::Impl {
  OCIO::ConstCPUProcessorRcPtr cpu;
};

OcioColorConversion::OcioColorConversion(const std::filesystem::path& config_path, const std::string& from,
                                         const std::string& to) {
  const std::filesystem::path path = resolve_ocio_config(config_path);
  const OCIO::ConstConfigRcPtr config = load_ocio_config(path);
  for (const std::string* name : {&from, &to}) {
    if (!config->getColorSpace(name->c_str())) {
      std::vector<std::string> names;
      for (int i = 0; i < config->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL); ++i)
        names.emplace_back(
            config->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL, i));
      throw std::invalid_argument("unknown colour space \"" + *name + "\" in OpenColorIO config '" +
                                  path.string() + "'; available: " + quoted_list(names));
    }
  }
  try {
    auto impl = std::make_shared<Impl>();
    impl->cpu = config->getProcessor(from.c_str(), to.c_str())->getDefaultCPUProcessor();
    impl_ = std::move(impl);
  } catch (const std::exception& e) {
    throw std::runtime_error("OpenColorIO config '" + path.string() + "': cannot convert \"" + from +
                             "\" to \"" + to + "\": " + e.what());
  }
}

void OcioColorConversion::apply(std::span<float> triples) const {
  if (triples.size() % 3 != 0) throw std::invalid_argument("OcioColorConversion::apply: size not a multiple of 3");
  if (triples.empty()) return;
  OCIO::PackedImageDesc desc(triples.data(), static_cast<long>(triples.size() / 3), 1, 3);
  impl_->cpu->apply(desc);
}

std::array<double, 3> OcioColorConversion::apply(const std::array<double, 3>& triple) const {
  float v[3] = {static_cast<float>(triple[0]), static_cast<float>(triple[1]), static_cast<float>(triple[2])};
  impl_->cpu->applyRGB(v);
  return {v[0], v[1], v[2]};
}

}  // namespace candela
