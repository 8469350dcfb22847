#pragma once
// What sdm.fit and sdm.eval take as a template, a target or a mesh to measure: a Mesh, a
// (vertices, faces) pair, a path (str or os.PathLike) or a primitive spec ("sphere:L5"); a target
// may also be an (n, 3) array of points. And the fit's keyword options, which are the CLI's.
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "fit_flags.h"
#include "mesh/mesh.h"

namespace sdm::python {

namespace py = pybind11;

/// A mesh in memory, or a path or spec for sdm to read or make (the CLI's argument).
struct MeshInput {
  std::string label;         // the path or spec, or the role ("template") for a mesh in memory
  std::optional<Mesh> mesh;  // set for a mesh in memory
};

/// `role` names the argument in messages. Points alone are accepted where `pointsAllowed`.
MeshInput meshInput(py::handle value, const std::string& role, bool pointsAllowed);

/// A path given as str, bytes or os.PathLike.
std::string pathText(py::handle path);

/// Parses keyword arguments as the CLI flags registered on `app` (finish_retries=0 is
/// --finish-retries 0; None is the default; True sets a flag). Throws TypeError, naming
/// `function`, for a name `app` does not have or that is in `notOptions`, and ValueError (the
/// CLI's message) for a value the parser refuses.
void parseCliOptions(CLI::App& app, const py::dict& options, const std::vector<std::string>& notOptions,
                     const std::string& function);

/// The fit options: the keyword arguments as the CLI's flags (finish_retries=0 is
/// --finish-retries 0), checked by the CLI's own parser. Throws TypeError for a name the CLI does
/// not have and ValueError (the CLI's message) for a value it refuses.
cli::FitFlags fitFlags(const py::dict& options);

}  // namespace sdm::python
