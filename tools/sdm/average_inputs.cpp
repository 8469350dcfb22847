#include "average_inputs.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/input/file_bytes.h"
#include "io/mesh_io.h"

namespace sdm::cli {
namespace {

std::string faceText(const glm::uvec3& f) {
  std::string text = std::to_string(f.x) + " " + std::to_string(f.y) + " " + std::to_string(f.z);
  text.insert(text.begin(), '(');  // appended piece by piece: "(" + to_string() trips GCC 12's -Wrestrict
  return text + ")";
}

// Fits of one template have its vertices and its faces, in its order.
void requireSameTemplate(const Mesh& mesh, const std::string& path, const Mesh& first,
                         const std::string& firstPath) {
  const std::string why = " (all fits must come from one template)";
  if (mesh.vertexCount() != first.vertexCount())
    throw InputError(path + ": " + std::to_string(mesh.vertexCount()) + " vertices, but " + firstPath +
                     " has " + std::to_string(first.vertexCount()) + why);
  if (mesh.faceCount() != first.faceCount())
    throw InputError(path + ": " + std::to_string(mesh.faceCount()) + " faces, but " + firstPath + " has " +
                     std::to_string(first.faceCount()) + why);
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
    if (mesh.triangles[f] != first.triangles[f])
      throw InputError(path + ": face " + std::to_string(f) + " is " + faceText(mesh.triangles[f]) +
                       ", but " + firstPath + "'s is " + faceText(first.triangles[f]) + why);
}

Mesh checkedFit(Mesh mesh, const std::string& path) {
  if (mesh.faceCount() == 0)
    throw InputError(path + ": no faces (the mesh has " + std::to_string(mesh.vertexCount()) +
                     " vertices; a fit has its template's faces)");
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::vec3 p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(path + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  return mesh;
}

}  // namespace

ManifestFits readManifest(const std::string& path) {
  const std::string bytes = readFileBytes(path);
  if (bytes.empty())
    throw InputError(path + ": empty file (expected a batch summary, a JSON object with \"items\")");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(withoutUtf8Bom(bytes));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not JSON (at byte " + std::to_string(e.byte) + ")");
  }
  if (!summary.is_object() || !summary.contains("items") || !summary["items"].is_array())
    throw InputError(path + ": no \"items\" array (a batch summary is a JSON object with one)");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  ManifestFits fits;
  const auto& items = summary["items"];
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto& item = items[k];
    const std::string where = path + ": item " + std::to_string(k);
    if (!item.is_object() || !item.contains("status") || !item["status"].is_string())
      throw InputError(where + " has no \"status\" string");
    if (item["status"] != "ok") {
      ++fits.leftOut;
      continue;
    }
    if (!item.contains("output") || !item["output"].is_string() || item["output"].get<std::string>().empty())
      throw InputError(where + " has status \"ok\" but no \"output\" path");
    const std::filesystem::path output = item["output"].get<std::string>();
    fits.files.push_back((output.is_absolute() ? output : folder / output).string());
  }
  if (fits.files.empty())
    throw InputError(path + ": no item has status \"ok\" (" + std::to_string(fits.leftOut) + " left out)");
  return fits;
}

AverageInputs readFits(std::vector<FitInput> fits) {
  AverageInputs inputs;
  inputs.positions.reserve(fits.size());
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const std::string& label = fits[i].label;
    Mesh mesh = checkedFit(fits[i].mesh ? std::move(*fits[i].mesh) : readMesh(label), label);
    fits[i].mesh.reset();  // one fit's whole mesh at a time, beside the positions
    if (i == 0) {
      inputs.positions.push_back(mesh.positions);
      inputs.first = std::move(mesh);
      continue;
    }
    requireSameTemplate(mesh, label, inputs.first, fits.front().label);
    inputs.positions.push_back(std::move(mesh.positions));
  }
  return inputs;
}

AverageInputs readFits(const std::vector<std::string>& files) {
  std::vector<FitInput> fits;
  for (const std::string& file : files) fits.push_back({file, std::nullopt});
  return readFits(std::move(fits));
}

}  // namespace sdm::cli
