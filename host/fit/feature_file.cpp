#include "fit/feature_file.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "core/errors.h"

namespace sdm {

std::vector<FeaturePair> readFeatureFile(const std::filesystem::path& path) {
  const std::string label = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(label + ": cannot open feature file");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(label + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  const nlohmann::json& list = json.is_object() && json.contains("features") ? json["features"] : json;
  if (!list.is_array()) throw InputError(label + ": expected an array of features or {\"features\": [...]}");
  std::vector<FeaturePair> features;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& entry = list[i];
    const std::string where = label + ": feature " + std::to_string(i);
    if (!entry.is_object() || !entry.contains("vertex") || !entry["vertex"].is_number_integer())
      throw InputError(where + " needs an integer \"vertex\"");
    if (entry["vertex"].get<long long>() < 0) throw InputError(where + " has a negative vertex index");
    FeaturePair pair;
    pair.vertex = entry["vertex"].get<std::uint32_t>();
    if (entry.contains("target_vertex")) {
      if (!entry["target_vertex"].is_number_integer() || entry["target_vertex"].get<long long>() < 0)
        throw InputError(where + ": \"target_vertex\" must be a non-negative integer");
      pair.targetVertex = entry["target_vertex"].get<std::uint32_t>();
    } else if (entry.contains("point")) {
      const nlohmann::json& p = entry["point"];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        throw InputError(where + ": \"point\" must be [x, y, z]");
      pair.point = {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()};
      if (!std::isfinite(pair.point.x) || !std::isfinite(pair.point.y) || !std::isfinite(pair.point.z))
        throw InputError(where + ": \"point\" is not finite");
    } else {
      throw InputError(where + " needs \"target_vertex\" or \"point\"");
    }
    features.push_back(pair);
  }
  return features;
}

}  // namespace sdm
