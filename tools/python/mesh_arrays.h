#pragma once
// NumPy arrays to and from sdm's mesh: checked (shape, dtype, finiteness, index range), converted
// where that is safe (float64 positions to float32, int64 faces to uint32), refused with a
// ValueError naming the argument otherwise. Arrays handed to Python own the C++ vectors' memory.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm::python {

namespace py = pybind11;

/// `value` as a C-contiguous float32 array of `columns` columns (0: a 1-D array), finite; no copy
/// when it is one already.
py::array_t<float> floatRows(py::handle value, std::size_t columns, const std::string& name);
/// `value` as a C-contiguous (m, 3) uint32 array, every index below `vertexCount`.
py::array_t<std::uint32_t> faceRows(py::handle value, std::size_t vertexCount, const std::string& name);

/// A (0, 3) uint32 array: the faces of a point cloud.
py::array_t<std::uint32_t> noFaces();

/// The vector's memory as a NumPy array of shape (size, columns) (columns 0: 1-D), without a copy.
template <class T>
py::array ownedArray(std::vector<T>&& values, std::size_t columns);

/// A mesh as Python sees it: arrays and a dict of per-vertex attributes, plus the file it came
/// from (kept while the vertices and faces still match it, so that saving loses nothing).
struct PyMesh {
  py::array_t<float> vertices;           // (n, 3)
  py::array_t<std::uint32_t> faces;      // (m, 3)
  py::dict attributes;                   // NORMAL, TEXCOORD_k, COLOR_k, scalar names
  std::shared_ptr<const SourceDocument> source;
  std::size_t sourceVertices = 0;        // the vertex count and faces the source was read with
  std::size_t sourceFacesHash = 0;

  /// True while `source` still describes these vertices and faces.
  bool keepsSource() const;
};

/// Moves `mesh` into Python arrays (no copy).
PyMesh toPython(Mesh&& mesh);
/// Checks and copies a Python mesh into sdm's; `name` prefixes every message.
Mesh fromPython(const PyMesh& mesh, const std::string& name);

}  // namespace sdm::python
