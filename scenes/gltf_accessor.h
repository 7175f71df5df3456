#pragma once
// Reads one glTF 2.0 accessor (glTF 2.0 section 3.6.2) as doubles, checking
// every index and byte range against the file, so that malformed data is an
// error and never a read past a buffer:
//
//  * element e of the base data lies at the accessor's byteOffset + e * stride
//    in its buffer view: the stride is the view's byteStride for vertex
//    attributes (the element size when the view has none; smaller than the
//    element is an error); indices are tightly packed (a view of indices with
//    a byteStride other than the element size is an error);
//  * without a buffer view the base data are zeros (section 3.6.2.3);
//  * a sparse accessor then replaces sparse.count elements (1 to count): at
//    the positions sparse.indices gives (UNSIGNED_BYTE, UNSIGNED_SHORT or
//    UNSIGNED_INT, tightly packed, strictly increasing, each below count) by
//    the elements of sparse.values (tightly packed, of the accessor's
//    component type and normalisation);
//  * normalised integers map to [0, 1] (unsigned) or [-1, 1] (signed) as
//    section 3.11 defines; indices must be of an unsigned integer type and
//    not normalised.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace candela {

// A malformed accessor. where(): the part of the file at fault, always
// starting with the accessor (e.g. "accessors[3]", "accessors[3].sparse.indices"),
// or empty when the accessor index itself is out of range; what(): what was
// expected and what the file has.
class GltfAccessorError : public std::runtime_error {
 public:
  GltfAccessorError(std::string where, const std::string& what) : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

enum class GltfAccessorUse { vertex_attribute, indices };

struct GltfAccessorValues {
  std::size_t count = 0;       // elements
  std::size_t components = 0;  // per element (1 for SCALAR ... 4 for VEC4)
  std::vector<double> values;  // count * components, element after element
};

// accessors[index], which must be of type expected_type (TINYGLTF_TYPE_SCALAR,
// _VEC2, _VEC3 or _VEC4). Throws GltfAccessorError.
GltfAccessorValues read_gltf_accessor(const tinygltf::Model& model, int index, int expected_type, GltfAccessorUse use);

}  // namespace candela
