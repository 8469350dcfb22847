#pragma once
// Reading glTF accessors out of tinygltf's resolved buffers, trusting nothing in the file: every
// index, offset, stride and count is checked before a byte is read.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sdm::gltf {

struct AccessorValues {
  int components = 0;  // 1 for SCALAR ... 4 for VEC4
  std::size_t count = 0;
  std::vector<float> values;  // count * components
};

/// The elements of a SCALAR/VECn accessor as floats: normalized integers mapped to [0, 1] or
/// [-1, 1] as the glTF spec (and KHR_mesh_quantization) says, other integers converted as they are,
/// sparse substitutions applied. `where` names the accessor's use ("mesh 0 primitive 1 POSITION");
/// failures are InputError "label: where: what is wrong".
AccessorValues readFloatAccessor(const tinygltf::Model& model, int index, const std::string& where,
                                 const std::string& label);

/// An accessor's count, capped by what its bufferView could hold (or by the limit on accessors
/// without one): a cheap upper bound on what reading it can yield, for sizing checks made before
/// anything is read. 0 for a missing accessor.
std::size_t boundedCount(const tinygltf::Model& model, int index);

/// The elements of an index accessor (SCALAR, unsigned byte, short or int).
std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index,
                                             const std::string& where, const std::string& label);

}  // namespace sdm::gltf
