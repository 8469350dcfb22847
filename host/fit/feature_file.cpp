#include "fit/feature_file.h"

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"

namespace sdm {
namespace {

using Json = nlohmann::json;

/// A vertex index: a JSON integer from 0 to 2^32 - 1 (a mesh has at most that many vertices).
/// Throws "where: "key" ..." for anything else.
std::uint32_t vertexIndex(const Json& value, const char* key, const std::string& where) {
  const std::string name = std::string("\"") + key + "\"";
  if (!value.is_number_integer()) throw InputError(where + ": " + name + " must be a non-negative integer");
  if (value.is_number_unsigned() ? value.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()
                                 : value.get<std::int64_t>() < 0)
    throw InputError(where + ": " + name + " must be a non-negative integer below 4294967296");
  return static_cast<std::uint32_t>(value.get<std::uint64_t>());
}

/// A coordinate: a JSON number that is finite as a float.
float coordinate(const Json& value, const std::string& where) {
  const double x = value.get<double>();
  if (!std::isfinite(x) || std::fabs(x) > std::numeric_limits<float>::max())
    throw InputError(where + ": \"point\" has a coordinate that is not a finite float");
  return static_cast<float>(x);
}

/// Which feature the parser is in, from its events, so that a number no double can hold (1e400,
/// which nlohmann reports without a position) is reported with its feature. The features are the
/// elements of the root array, or of the root object's "features" array.
class FeatureTracker {
 public:
  bool operator()(int depth, Json::parse_event_t event, const Json& parsed) {
    using Event = Json::parse_event_t;
    if (!started_) {
      started_ = true;
      elementDepth_ = event == Event::object_start ? 2 : 1;
    }
    if (elementDepth_ == 2 && depth == 1 && event == Event::key) inFeatures_ = parsed == "features";
    const bool inList = elementDepth_ == 1 || inFeatures_;
    const bool starts = event == Event::object_start || event == Event::array_start || event == Event::value;
    if (inList && depth == elementDepth_ && starts) ++current_;
    return true;
  }
  /// " (feature N)", or nothing before the first feature.
  std::string where() const { return current_ < 0 ? "" : " (feature " + std::to_string(current_) + ")"; }

 private:
  bool started_ = false, inFeatures_ = false;
  int elementDepth_ = 1;
  long current_ = -1;
};

}  // namespace

std::vector<FeaturePair> readFeatureFile(const std::filesystem::path& path) {
  const std::string label = displayPath(path);
  const std::string bytes = readFileBytes(path);
  const std::string_view text = withoutUtf8Bom(bytes);
  Json json;
  FeatureTracker tracker;
  try {
    json = Json::parse(text.begin(), text.end(), std::ref(tracker));
  } catch (const Json::parse_error& e) {
    throw InputError(label + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const Json::exception&) {  // out_of_range: a number like 1e400 that no double holds
    throw InputError(label + ": a number too large for a double" + tracker.where());
  }
  const Json& list = json.is_object() && json.contains("features") ? json["features"] : json;
  if (!list.is_array()) throw InputError(label + ": expected an array of features or {\"features\": [...]}");
  std::vector<FeaturePair> features;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Json& entry = list[i];
    const std::string where = label + ": feature " + std::to_string(i);
    if (!entry.is_object() || !entry.contains("vertex") || !entry["vertex"].is_number_integer())
      throw InputError(where + " needs an integer \"vertex\"");
    FeaturePair pair;
    pair.vertex = vertexIndex(entry["vertex"], "vertex", where);
    if (entry.contains("target_vertex")) {
      pair.targetVertex = vertexIndex(entry["target_vertex"], "target_vertex", where);
    } else if (entry.contains("point")) {
      const Json& p = entry["point"];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        throw InputError(where + ": \"point\" must be [x, y, z]");
      pair.point = {coordinate(p[0], where), coordinate(p[1], where), coordinate(p[2], where)};
    } else {
      throw InputError(where + " needs \"target_vertex\" or \"point\"");
    }
    features.push_back(pair);
  }
  return features;
}

}  // namespace sdm
