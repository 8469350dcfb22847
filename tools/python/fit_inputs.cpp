#include "fit_inputs.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <vector>

#include "mesh_arrays.h"

namespace sdm::python {
namespace {

// The CLI flags that sdm.fit has no use for: its progress is a callable.
const std::vector<std::string> kNotOptions = {"progress", "help"};

std::string flagName(const std::string& keyword) {
  std::string flag = "--" + keyword;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

}  // namespace

std::string pathText(py::handle path) { return py::str(py::module_::import("os").attr("fsdecode")(path)); }

MeshInput meshInput(py::handle value, const std::string& role, bool pointsAllowed) {
  if (py::isinstance<PyMesh>(value)) return {role, fromPython(value.cast<const PyMesh&>(), role)};
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || py::hasattr(value, "__fspath__"))
    return {pathText(value), std::nullopt};
  if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(value);
    if (pair.size() != 2)
      throw py::type_error(role + ": a (vertices, faces) pair has 2 items, not " + std::to_string(pair.size()));
    PyMesh mesh;
    mesh.vertices = floatRows(pair[0], 3, role + " vertices");
    mesh.faces = faceRows(pair[1], std::size_t(mesh.vertices.shape(0)), role + " faces");
    return {role, fromPython(mesh, role)};
  }
  if (pointsAllowed && py::isinstance<py::array>(value)) {
    PyMesh cloud;
    cloud.vertices = floatRows(value, 3, role + " points");
    cloud.faces = noFaces();
    return {role, fromPython(cloud, role)};
  }
  throw py::type_error(role + ": expected a Mesh, a (vertices, faces) pair, a path or a primitive spec" +
                       std::string(pointsAllowed ? ", or an (n, 3) array of points" : "") + ", not " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

void parseCliOptions(CLI::App& app, const py::dict& options, const std::vector<std::string>& notOptions,
                     const std::string& function) {
  std::vector<std::string> args;
  for (const auto& [key, value] : options) {
    const std::string keyword = py::str(key);
    const std::string flag = flagName(keyword);
    const CLI::Option* option = app.get_option_no_throw(flag);
    if (!option || keyword.find('-') != std::string::npos || std::count(notOptions.begin(), notOptions.end(), keyword))
      throw py::type_error(function + "() got an unexpected keyword argument '" + keyword + "'");
    if (value.is_none()) continue;  // the CLI's default
    if (option->get_expected_max() == 0) {  // a flag: True sets it
      if (!py::isinstance<py::bool_>(value)) throw py::type_error(keyword + ": expected True or False");
      if (value.cast<bool>()) args.push_back(flag);
      continue;
    }
    if (py::isinstance<py::bool_>(value)) throw py::type_error(keyword + ": expected a value, not a bool");
    args.push_back(flag);
    args.push_back(py::str(value));
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw py::value_error(e.what());
  }
}

cli::FitFlags fitFlags(const py::dict& options) {
  cli::FitFlags flags;
  CLI::App app{"sdm fit", "sdm fit"};
  cli::addFitFlags(&app, flags, "progress: given to fit() as a callable");
  parseCliOptions(app, options, kNotOptions, "fit");
  return flags;
}

}  // namespace sdm::python
