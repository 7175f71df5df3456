#pragma once
// Builds small glTF 2.0 files for tests: the JSON document is edited directly
// (nlohmann::json), binary data goes to one buffer, written either embedded
// as a base64 data URI (.gltf) or as the BIN chunk of a .glb.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace candela::test {

inline std::string base64(const std::vector<unsigned char>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t a = data[i];
    const std::uint32_t b = i + 1 < data.size() ? data[i + 1] : 0u;
    const std::uint32_t c = i + 2 < data.size() ? data[i + 2] : 0u;
    const std::uint32_t v = (a << 16) | (b << 8) | c;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < data.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[v & 63] : '=';
  }
  return out;
}

class GltfBuilder {
 public:
  static constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
                       kFloat = 5126;

  GltfBuilder() {
    doc["asset"] = {{"version", "2.0"}, {"generator", "candela tests"}};
    doc["scene"] = 0;
    doc["scenes"] = nlohmann::json::array({nlohmann::json::object({{"nodes", nlohmann::json::array()}})});
    doc["nodes"] = nlohmann::json::array();
    doc["meshes"] = nlohmann::json::array();
    doc["accessors"] = nlohmann::json::array();
    doc["bufferViews"] = nlohmann::json::array();
  }

  // A buffer view holding the bytes (4-byte aligned), with a byteStride when
  // byte_stride > 0; returns its index.
  int add_view(const void* data, std::size_t bytes, std::size_t byte_stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    if (byte_stride > 0) doc["bufferViews"].back()["byteStride"] = byte_stride;
    return static_cast<int>(doc["bufferViews"].size() - 1);
  }

  // An accessor of count elements over buffer view `view` (none when view < 0)
  // from byte byte_offset of it; returns its index.
  int add_accessor(int view, int component_type, std::size_t count, const std::string& type, std::size_t byte_offset = 0,
                   bool normalized = false) {
    nlohmann::json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (byte_offset > 0) a["byteOffset"] = byte_offset;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(std::move(a));
    return static_cast<int>(doc["accessors"].size() - 1);
  }

  // Makes accessors[accessor] sparse: its elements at `indices` (of
  // index_type) replaced by `values` (components of the accessor's type),
  // each in a buffer view of its own.
  template <class I, class V>
  void make_sparse(int accessor, const std::vector<I>& indices, int index_type, const std::vector<V>& values) {
    const int iv = add_view(indices.data(), indices.size() * sizeof(I));
    const int vv = add_view(values.data(), values.size() * sizeof(V));
    doc["accessors"][static_cast<std::size_t>(accessor)]["sparse"] = {
        {"count", indices.size()},
        {"indices", {{"bufferView", iv}, {"componentType", index_type}}},
        {"values", {{"bufferView", vv}}}};
  }

  // A float accessor of "VEC3", "VEC2" or "SCALAR" elements; returns its index.
  int add_floats(const std::vector<float>& v, const std::string& type) {
    const std::size_t n = type == "VEC3" ? 3 : type == "VEC2" ? 2 : 1;
    return add_accessor(add_view(v.data(), v.size() * sizeof(float)), kFloat, v.size() / n, type);
  }

  template <class T>
  int add_indices(const std::vector<T>& v, int component_type) {
    return add_accessor(add_view(v.data(), v.size() * sizeof(T)), component_type, v.size(), "SCALAR");
  }

  // A mesh of one primitive; returns the mesh index.
  int add_mesh(nlohmann::json primitive) {
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({std::move(primitive)})}});
    return static_cast<int>(doc["meshes"].size() - 1);
  }

  int add_node(nlohmann::json node, bool root) {
    doc["nodes"].push_back(std::move(node));
    const int index = static_cast<int>(doc["nodes"].size() - 1);
    if (root) doc["scenes"][0]["nodes"].push_back(index);
    return index;
  }

  nlohmann::json with_buffer(const std::string& uri) const {
    nlohmann::json d = doc;
    nlohmann::json buffer = {{"byteLength", bin.size()}};
    if (!uri.empty()) buffer["uri"] = uri;
    d["buffers"] = nlohmann::json::array({buffer});
    return d;
  }

  std::string gltf_text() const {
    return with_buffer("data:application/octet-stream;base64," + base64(bin)).dump(1);
  }

  std::string glb_bytes() const {
    std::string json = with_buffer("").dump();
    while (json.size() % 4) json += ' ';
    std::vector<unsigned char> b = bin;
    while (b.size() % 4) b.push_back(0);
    std::string out;
    const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    out += "glTF";
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534Au);  // JSON
    out += json;
    u32(static_cast<std::uint32_t>(b.size()));
    u32(0x004E4942u);  // BIN
    out.append(reinterpret_cast<const char*>(b.data()), b.size());
    return out;
  }

  static void write(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }

  nlohmann::json doc;
  std::vector<unsigned char> bin;
};

}  // namespace candela::test
