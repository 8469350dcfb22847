#include "mesh_arrays.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string_view>

namespace sdm::python {
namespace {

// Booleans, complex numbers, strings, objects and dates are not coordinates or indices.
void requireNumbers(const py::array& array, const std::string& name, bool integersOnly) {
  const char kind = array.dtype().kind();
  const bool integer = kind == 'i' || kind == 'u';
  if (integersOnly ? !integer : !(integer || kind == 'f'))
    throw py::value_error(name + ": dtype " + std::string(py::str(array.dtype())) + " is not " +
                          (integersOnly ? "an integer type" : "a real number type"));
}

void requireShape(const py::array& array, std::size_t columns, const std::string& name) {
  const bool ok = columns == 0 ? array.ndim() == 1 : array.ndim() == 2 && std::size_t(array.shape(1)) == columns;
  if (!ok) {
    std::string shape;
    for (py::ssize_t d = 0; d < array.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(array.shape(d));
    throw py::value_error(name + ": shape (" + shape + ") is not " + (columns == 0 ? "(n,)" : "(n, " + std::to_string(columns) + ")"));
  }
}

std::size_t hashFaces(const py::array_t<std::uint32_t>& faces) {
  return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(faces.data()), std::size_t(faces.nbytes())));
}

template <class T>
std::vector<T> copyRows(const py::array_t<float>& array) {
  std::vector<T> out(std::size_t(array.shape(0)));
  if (!out.empty()) std::memcpy(out.data(), array.data(), out.size() * sizeof(T));
  return out;
}

// "TEXCOORD_2" -> 2; -1 when `key` is not `prefix` followed by a number.
int setIndex(const std::string& key, const std::string& prefix) {
  if (key.rfind(prefix, 0) != 0 || key.size() == prefix.size() || key.size() > prefix.size() + 3) return -1;
  int index = 0;
  for (char c : key.substr(prefix.size())) {
    if (c < '0' || c > '9') return -1;
    index = index * 10 + (c - '0');
  }
  return index;
}

std::string setName(const char* prefix, std::size_t index) { return prefix + std::to_string(index); }

}  // namespace

py::array_t<float> floatRows(py::handle value, std::size_t columns, const std::string& name) {
  if (value.is_none()) throw py::value_error(name + ": an array is needed, not None");
  const py::array array = py::array::ensure(value);
  if (!array) throw py::value_error(name + ": not an array");
  requireNumbers(array, name, false);
  requireShape(array, columns, name);
  auto rows = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  const float* data = rows.data();
  const std::size_t count = std::size_t(rows.size()), width = std::max<std::size_t>(columns, 1);
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(data[i]))
      throw py::value_error(name + ": row " + std::to_string(i / width) + " is not finite (as float32)");
  return rows;
}

py::array_t<std::uint32_t> faceRows(py::handle value, std::size_t vertexCount, const std::string& name) {
  if (value.is_none()) throw py::value_error(name + ": an array is needed, not None");
  const py::array array = py::array::ensure(value);
  if (!array) throw py::value_error(name + ": not an array");
  if (array.size() > 0 || array.ndim() != 1) {  // [] and an empty list stand for no faces
    requireNumbers(array, name, true);
    requireShape(array, 3, name);
  }
  // uint32 rows are used as they are; any other integer type reads exactly as int64 except uint64 past 2^63, which no index reaches.
  if (py::isinstance<py::array_t<std::uint32_t, py::array::c_style>>(array) && array.ndim() == 2) {
    const auto faces = py::array_t<std::uint32_t, py::array::c_style>::ensure(array);
    const std::uint32_t* in = faces.data();
    for (py::ssize_t i = 0; i < faces.size(); ++i)
      if (in[i] >= vertexCount)
        throw py::value_error(name + ": face " + std::to_string(i / 3) + " names vertex " + std::to_string(in[i]) + " but there are " +
                              std::to_string(vertexCount) + " vertices");
    return faces;
  }
  const auto wide = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const std::size_t count = std::size_t(wide.size());
  py::array_t<std::uint32_t> faces(std::vector<py::ssize_t>{py::ssize_t(count / 3), 3});
  std::uint32_t* out = faces.mutable_data();
  const std::int64_t* in = wide.data();
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t v = in[i];
    if (v < 0 || std::uint64_t(v) >= vertexCount)
      throw py::value_error(name + ": face " + std::to_string(i / 3) + " names vertex " + std::to_string(v) + " but there are " +
                            std::to_string(vertexCount) + " vertices");
    out[i] = std::uint32_t(v);
  }
  return faces;
}

py::array_t<std::uint32_t> noFaces() { return py::array_t<std::uint32_t>(std::vector<py::ssize_t>{0, 3}); }

template <class T>
py::array ownedArray(std::vector<T>&& values, std::size_t columns) {
  using Scalar = typename T::value_type;
  auto* owned = new std::vector<T>(std::move(values));
  const py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  const auto data = reinterpret_cast<const Scalar*>(owned->data());
  static_assert(sizeof(T) % sizeof(Scalar) == 0);
  if (columns == 0) return py::array_t<Scalar>({py::ssize_t(owned->size())}, data, free);
  return py::array_t<Scalar>({py::ssize_t(owned->size()), py::ssize_t(columns)}, data, free);
}

// Plain floats (scalar attributes) are their own element type.
template <>
py::array ownedArray(std::vector<float>&& values, std::size_t) {
  auto* owned = new std::vector<float>(std::move(values));
  const py::capsule free(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>({py::ssize_t(owned->size())}, owned->data(), free);
}

template py::array ownedArray(std::vector<glm::vec2>&&, std::size_t);
template py::array ownedArray(std::vector<glm::vec3>&&, std::size_t);
template py::array ownedArray(std::vector<glm::vec4>&&, std::size_t);
template py::array ownedArray(std::vector<glm::uvec3>&&, std::size_t);

bool PyMesh::keepsSource() const {
  return source && std::size_t(vertices.shape(0)) == sourceVertices && hashFaces(faces) == sourceFacesHash;
}

PyMesh toPython(Mesh&& mesh) {
  PyMesh out;
  out.vertices = py::array_t<float>(ownedArray(std::move(mesh.positions), 3));
  out.faces = py::array_t<std::uint32_t>(ownedArray(std::move(mesh.triangles), 3));
  if (!mesh.normals.empty()) out.attributes["NORMAL"] = ownedArray(std::move(mesh.normals), 3);
  for (std::size_t k = 0; k < mesh.texcoords.size(); ++k) out.attributes[py::str(setName("TEXCOORD_", k))] = ownedArray(std::move(mesh.texcoords[k]), 2);
  for (std::size_t k = 0; k < mesh.colors.size(); ++k) out.attributes[py::str(setName("COLOR_", k))] = ownedArray(std::move(mesh.colors[k]), 4);
  for (ScalarAttribute& s : mesh.scalars) out.attributes[py::str(s.name)] = ownedArray(std::move(s.values), 0);
  out.source = std::move(mesh.source);
  out.sourceVertices = std::size_t(out.vertices.shape(0));
  out.sourceFacesHash = hashFaces(out.faces);
  return out;
}

Mesh fromPython(const PyMesh& in, const std::string& name) {
  Mesh mesh;
  const py::array_t<float> vertices = floatRows(in.vertices, 3, name + " vertices");
  const std::size_t n = std::size_t(vertices.shape(0));
  const py::array_t<std::uint32_t> faces = faceRows(in.faces, n, name + " faces");
  mesh.positions = copyRows<glm::vec3>(vertices);
  mesh.triangles.resize(std::size_t(faces.shape(0)));
  if (!mesh.triangles.empty()) std::memcpy(mesh.triangles.data(), faces.data(), std::size_t(faces.nbytes()));
  // Texture and colour sets are numbered from 0 without gaps, as glTF numbers them.
  std::vector<std::pair<int, std::vector<glm::vec2>>> texcoords;
  std::vector<std::pair<int, std::vector<glm::vec4>>> colors;
  for (const auto& [keyObject, value] : in.attributes) {
    if (!py::isinstance<py::str>(keyObject)) throw py::value_error(name + " attributes: keys are names (str)");
    const std::string key = py::str(keyObject);
    const std::string label = name + " attributes['" + key + "']";
    const int texcoord = setIndex(key, "TEXCOORD_"), color = setIndex(key, "COLOR_");
    const std::size_t columns = key == "NORMAL" ? 3 : texcoord >= 0 ? 2 : color >= 0 ? 4 : 0;
    const py::array_t<float> rows = floatRows(value, columns, label);
    if (std::size_t(rows.shape(0)) != n)
      throw py::value_error(label + ": " + std::to_string(rows.shape(0)) + " rows for " + std::to_string(n) + " vertices");
    if (key == "NORMAL") mesh.normals = copyRows<glm::vec3>(rows);
    else if (texcoord >= 0) texcoords.emplace_back(texcoord, copyRows<glm::vec2>(rows));
    else if (color >= 0) colors.emplace_back(color, copyRows<glm::vec4>(rows));
    else mesh.scalars.push_back({key, copyRows<float>(rows)});
  }
  const auto numbered = [&](auto& sets, auto& into, const char* prefix) {
    std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (sets[k].first != int(k)) throw py::value_error(name + " attributes: " + setName(prefix, k) + " is missing (sets are numbered from 0)");
      into.push_back(std::move(sets[k].second));
    }
  };
  numbered(texcoords, mesh.texcoords, "TEXCOORD_");
  numbered(colors, mesh.colors, "COLOR_");
  if (in.keepsSource()) mesh.source = in.source;
  return mesh;
}

}  // namespace sdm::python
