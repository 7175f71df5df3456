#include "imaging/exr_reader.h"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfStringAttribute.h>

#include <charconv>
#include <stdexcept>

namespace candela {
namespace {

template <class T>
std::string shortest(T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string attribute_text(const Imf::Attribute& a) {
  if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&a)) return s->value();
  if (const auto* i = dynamic_cast<const Imf::IntAttribute*>(&a)) return std::to_string(i->value());
  if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) return shortest(f->value());
  if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a)) return shortest(d->value());
  return std::string("<") + a.typeName() + ">";
}

const char* pixel_type_name(Imf::PixelType t) {
  switch (t) {
    case Imf::UINT: return "UINT";
    case Imf::HALF: return "HALF";
    case Imf::FLOAT: return "FLOAT";
    default: return "UNKNOWN";
  }
}

}  // namespace

ExrChannels read_exr_channels(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const IMATH_NAMESPACE::Box2i dw = header.dataWindow();
    ExrChannels out;
    out.width = dw.max.x - dw.min.x + 1;
    out.height = dw.max.y - dw.min.y + 1;
    const std::size_t pixels = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);

    for (auto it = header.begin(); it != header.end(); ++it) {
      out.attributes[it.name()] = attribute_text(it.attribute());
      out.attribute_types[it.name()] = it.attribute().typeName();
    }
    Imf::FrameBuffer fb;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
        throw std::runtime_error(std::string("subsampled channel ") + it.name() + " is not supported");
      out.pixel_types[it.name()] = pixel_type_name(it.channel().type);
      std::vector<float>& values = out.channels[it.name()];
      values.assign(pixels, 0.0f);
      fb.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, values.data(), dw));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR image '" + path.string() + "': " + e.what());
  }
}

}  // namespace candela
