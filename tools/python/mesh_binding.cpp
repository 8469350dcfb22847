// sdm.Mesh, sdm.load, sdm.save, sdm.primitive and sdm.point_cloud.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "fit_inputs.h"
#include "io/mesh_io.h"
#include "mesh_arrays.h"
#include "primitives/primitives.h"

namespace sdm::python {
namespace {

PyMesh load(py::object path) {
  const std::string file = pathText(path);
  Mesh mesh;
  {
    py::gil_scoped_release released;
    mesh = readMesh(file);
  }
  return toPython(std::move(mesh));
}

void save(const PyMesh& mesh, py::object path) {
  const std::string file = pathText(path);
  const Mesh content = fromPython(mesh, "mesh");
  py::gil_scoped_release released;
  writeMesh(content, file);
}

// A parameter as the spec writes it: a number, or AxBxC for a vector.
std::string specValue(py::handle value, const std::string& key) {
  if (py::isinstance<py::str>(value)) return py::str(value);
  if (py::isinstance<py::bool_>(value)) throw py::type_error(key + ": expected a number, not a bool");
  if (py::isinstance<py::sequence>(value)) {
    std::string text;
    for (py::handle item : py::reinterpret_borrow<py::sequence>(value)) text += (text.empty() ? "" : "x") + specValue(item, key);
    return text;
  }
  if (!PyNumber_Check(value.ptr())) throw py::type_error(key + ": expected a number or a sequence of numbers");
  return py::str(value);
}

// The parameters `sdm primitive` takes as options, in the same spec.
const char* const kPrimitiveKeys[] = {"level", "radius", "radii", "height", "size", "segments", "resolution", "center"};

PyMesh primitive(const std::string& kind, py::kwargs parameters) {
  std::string spec = kind;
  for (const auto& [keyObject, value] : parameters) {
    const std::string key = py::str(keyObject);
    if (std::find(std::begin(kPrimitiveKeys), std::end(kPrimitiveKeys), key) == std::end(kPrimitiveKeys))
      throw py::type_error("primitive() got an unexpected keyword argument '" + key + "'");
    spec += (spec.find(':') == std::string::npos ? ":" : ",") + key + "=" + specValue(value, key);
  }
  Mesh mesh;
  {
    py::gil_scoped_release released;
    mesh = makePrimitive(parsePrimitiveSpec(spec));
  }
  return toPython(std::move(mesh));
}

PyMesh pointCloud(py::object points, py::object normals) {
  PyMesh cloud;
  cloud.vertices = floatRows(points, 3, "points");
  cloud.faces = noFaces();
  if (!normals.is_none()) {
    const py::array_t<float> rows = floatRows(normals, 3, "normals");
    if (rows.shape(0) != cloud.vertices.shape(0))
      throw py::value_error("normals: " + std::to_string(rows.shape(0)) + " rows for " + std::to_string(cloud.vertices.shape(0)) + " points");
    cloud.attributes["NORMAL"] = rows;
  }
  return cloud;
}

std::string describe(const PyMesh& mesh) {
  std::string names;
  for (const auto& item : mesh.attributes) names += (names.empty() ? "" : ", ") + std::string(py::str(item.first));
  return "sdm.Mesh(" + std::to_string(mesh.vertices.shape(0)) + " vertices, " + std::to_string(mesh.faces.shape(0)) + " faces" +
         (names.empty() ? "" : "; " + names) + (mesh.keepsSource() ? "; with its source file" : "") + ")";
}

}  // namespace

void bindMesh(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<PyMesh>(m, "Mesh",
                     "A triangle mesh: vertices (n, 3) float32, faces (m, 3) uint32 and attributes, a dict of per-vertex\n"
                     "arrays: NORMAL (n, 3), TEXCOORD_k (n, 2), COLOR_k (n, 4, linear RGBA) and scalars such as _ERROR (n,).\n"
                     "A mesh loaded from a file keeps that file's document while its vertex count and faces are\n"
                     "unchanged, so that saving it to the same format family loses nothing.")
      .def(py::init([](py::object vertices, py::object faces, py::object attributes) {
             PyMesh mesh;
             mesh.vertices = floatRows(vertices, 3, "vertices");
             mesh.faces = faceRows(faces, std::size_t(mesh.vertices.shape(0)), "faces");
             if (!attributes.is_none()) mesh.attributes = py::dict(attributes);
             fromPython(mesh, "mesh");  // refuses bad attributes now rather than at the first use
             return mesh;
           }),
           "vertices"_a, "faces"_a, "attributes"_a = py::none())
      .def_property(
          "vertices", [](const PyMesh& mesh) { return mesh.vertices; },
          [](PyMesh& mesh, py::object value) { mesh.vertices = floatRows(value, 3, "vertices"); })
      .def_property(
          "faces", [](const PyMesh& mesh) { return mesh.faces; },
          [](PyMesh& mesh, py::object value) { mesh.faces = faceRows(value, std::size_t(mesh.vertices.shape(0)), "faces"); })
      .def_property(
          "attributes", [](const PyMesh& mesh) { return mesh.attributes; },
          [](PyMesh& mesh, py::dict value) { mesh.attributes = value; })
      .def_property_readonly("has_source", &PyMesh::keepsSource,
                             "Whether saving writes the source file's document back (with the new positions)")
      .def("__repr__", &describe);
  m.def("load", &load, "path"_a, "Read a mesh or point cloud (.gltf .glb .obj .ply .off .stl).");
  m.def("save", &save, "mesh"_a, "path"_a, "Write a mesh (.gltf .glb .obj .ply .off) by the path's extension.");
  m.def("primitive", &primitive, "kind"_a,
        "A built-in shape, as `sdm primitive` makes it: primitive('sphere', level=5), primitive('cylinder:r=0.5,h=2'),\n"
        "primitive('box', size=(1, 2, 3)). Parameters: level, radius, radii, height, size, segments, resolution, center.");
  m.def("point_cloud", &pointCloud, "points"_a, "normals"_a = py::none(),
        "A point-cloud target: points (n, 3) and, optionally, their normals (n, 3); a Mesh without faces.");
}

}  // namespace sdm::python
