// Parsing and validation of "kind[:key=value,...]" primitive specs.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "core/errors.h"
#include "primitives/primitive_shapes.h"
#include "primitives/primitives.h"

namespace sdm {
namespace {

// Which field of PrimitiveSpec a key sets; aliases ("r", "radius") share one field.
enum class Field { Level, Radius, Radii, Height, Size, Segments, Resolution, Center };

struct KeyName {
  std::string_view name;
  Field field;
};

struct KindKeys {
  std::string_view kind;
  std::vector<KeyName> keys;  // in the order error messages list them
};

const std::vector<KindKeys>& kindTable() {
  static const std::vector<KindKeys> table = {
      {"sphere",
       {{"L", Field::Level},
        {"level", Field::Level},
        {"r", Field::Radius},
        {"radius", Field::Radius},
        {"center", Field::Center}}},
      {"ellipsoid",
       {{"L", Field::Level}, {"level", Field::Level}, {"radii", Field::Radii}, {"center", Field::Center}}},
      {"cylinder",
       {{"r", Field::Radius},
        {"radius", Field::Radius},
        {"h", Field::Height},
        {"height", Field::Height},
        {"segments", Field::Segments},
        {"center", Field::Center}}},
      {"capsule",
       {{"r", Field::Radius},
        {"radius", Field::Radius},
        {"h", Field::Height},
        {"height", Field::Height},
        {"segments", Field::Segments},
        {"center", Field::Center}}},
      {"box",
       {{"size", Field::Size},
        {"res", Field::Resolution},
        {"resolution", Field::Resolution},
        {"center", Field::Center}}},
      {"humanoid",
       {{"h", Field::Height},
        {"height", Field::Height},
        {"res", Field::Resolution},
        {"resolution", Field::Resolution},
        {"center", Field::Center}}},
      {"quadruped",
       {{"size", Field::Size},
        {"res", Field::Resolution},
        {"resolution", Field::Resolution},
        {"center", Field::Center}}},
  };
  return table;
}

const KindKeys* findKind(std::string_view kind) {
  for (const KindKeys& entry : kindTable())
    if (entry.kind == kind) return &entry;
  return nullptr;
}

std::string joinKnown(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool parseFloat(std::string_view text, float& value) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

bool parseInt(std::string_view text, int& value) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

// "AxBxC"; with allowScalar, also one number meaning AxAxA.
bool parseVector(std::string_view text, bool allowScalar, glm::vec3& value) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == 'x') {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  if (parts.size() == 1 && allowScalar) {
    float s;
    if (!parseFloat(parts[0], s)) return false;
    value = glm::vec3(s);
    return true;
  }
  if (parts.size() != 3) return false;
  for (int k = 0; k < 3; ++k)
    if (!parseFloat(parts[k], value[k])) return false;
  return true;
}

std::string formatFloat(float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string formatVector(const glm::vec3& v) {
  return formatFloat(v.x) + "x" + formatFloat(v.y) + "x" + formatFloat(v.z);
}

// Sets one field from its text; throws with the whole spec as the label.
void setField(PrimitiveSpec& spec, Field field, std::string_view key, std::string_view value,
              const std::string& label) {
  auto fail = [&](const std::string& expected) {
    throw InputError(label + ": '" + std::string(key) + "' must be " + expected + ", got '" +
                     std::string(value) + "'");
  };
  switch (field) {
    case Field::Level:
      if (!parseInt(value, spec.level)) fail("a whole number");
      break;
    case Field::Segments:
      if (!parseInt(value, spec.segments)) fail("a whole number");
      break;
    case Field::Resolution:
      if (!parseInt(value, spec.resolution)) fail("a whole number");
      break;
    case Field::Radius:
      if (!parseFloat(value, spec.radius)) fail("a number");
      break;
    case Field::Height:
      if (!parseFloat(value, spec.height)) fail("a number");
      break;
    case Field::Radii:
      if (!parseVector(value, false, spec.radii)) fail("three numbers written AxBxC");
      break;
    case Field::Size:
      if (!parseVector(value, true, spec.size)) fail("a number or three numbers written AxBxC");
      break;
    case Field::Center:
      if (!parseVector(value, false, spec.center)) fail("three numbers written XxYxZ");
      break;
  }
}

// The smallest length parameter the kind uses: what the centre's distance from the origin is
// measured against.
float smallestLength(const PrimitiveSpec& spec, const KindKeys& entry) {
  float smallest = std::numeric_limits<float>::max();
  for (const KeyName& key : entry.keys) {
    if (key.field == Field::Radius || key.field == Field::Height)
      smallest = std::min(smallest, key.field == Field::Radius ? spec.radius : spec.height);
    const glm::vec3* v = key.field == Field::Radii ? &spec.radii : key.field == Field::Size ? &spec.size : nullptr;
    if (v) smallest = std::min({smallest, v->x, v->y, v->z});
  }
  return smallest;
}

// What lowers a kind's vertex count, for the message when it is too large.
std::string howToShrink(const PrimitiveSpec& spec) {
  if (spec.kind == "box") return "lower the resolution";
  if (spec.kind == "cylinder" || spec.kind == "capsule") return "lower the segments, or the height against the radius";
  return "lower the level";
}

// 10485762 -> "10,485,762".
std::string wholeNumber(double value) {
  char digits[64];
  std::snprintf(digits, sizeof digits, "%.0f", value);
  const std::string_view all = digits;
  std::string text;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0 && (all.size() - i) % 3 == 0) text += ',';
    text += all[i];
  }
  return text;
}

bool isLevelShorthand(std::string_view token) {
  return token.size() >= 2 && token[0] == 'L' &&
         std::all_of(token.begin() + 1, token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

const std::vector<std::string>& primitiveKinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> names;
    for (const KindKeys& entry : kindTable()) names.emplace_back(entry.kind);
    return names;
  }();
  return kinds;
}

bool looksLikePrimitiveSpec(const std::string& text) {
  return findKind(std::string_view(text).substr(0, text.find(':'))) != nullptr;
}

PrimitiveSpec parsePrimitiveSpec(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string_view kind = std::string_view(text).substr(0, colon);
  const KindKeys* entry = findKind(kind);
  if (!entry)
    throw InputError(text + ": unknown primitive '" + std::string(kind) +
                     "' (known: " + joinKnown(primitiveKinds()) + ")");

  PrimitiveSpec spec;
  spec.kind = std::string(kind);
  if (colon != std::string::npos) {
    std::vector<Field> seen;
    const std::string_view parameters = std::string_view(text).substr(colon + 1);
    std::size_t start = 0;
    for (std::size_t i = 0; i <= parameters.size(); ++i) {
      if (i < parameters.size() && parameters[i] != ',') continue;
      const std::string_view token = trim(parameters.substr(start, i - start));
      start = i + 1;
      if (token.empty()) throw InputError(text + ": empty parameter (write kind:key=value,key=value)");

      std::string_view key, value;
      const std::size_t equals = token.find('=');
      if (equals != std::string_view::npos) {
        key = trim(token.substr(0, equals));
        value = trim(token.substr(equals + 1));
      } else if (isLevelShorthand(token)) {
        key = "L";
        value = token.substr(1);
      } else {
        key = token;
      }

      const auto known = std::find_if(entry->keys.begin(), entry->keys.end(),
                                      [&](const KeyName& name) { return name.name == key; });
      if (known == entry->keys.end()) {
        std::vector<std::string> names;
        for (const KeyName& name : entry->keys) names.emplace_back(name.name);
        throw InputError(text + ": unknown parameter '" + std::string(key) + "' (known: " + joinKnown(names) +
                         ")");
      }
      if (equals == std::string_view::npos && !isLevelShorthand(token))
        throw InputError(text + ": parameter '" + std::string(key) + "' needs a value (" + std::string(key) +
                         "=...)");
      if (std::find(seen.begin(), seen.end(), known->field) != seen.end())
        throw InputError(text + ": parameter '" + std::string(key) + "' is given twice");
      seen.push_back(known->field);
      setField(spec, known->field, key, value, text);
    }
  }
  validatePrimitiveSpec(spec, text);
  return spec;
}

void validatePrimitiveSpec(const PrimitiveSpec& spec, const std::string& label) {
  const KindKeys* entry = findKind(spec.kind);
  if (!entry)
    throw InputError(label + ": unknown primitive '" + spec.kind +
                     "' (known: " + joinKnown(primitiveKinds()) + ")");
  auto uses = [&](Field field) {
    return std::any_of(entry->keys.begin(), entry->keys.end(),
                       [&](const KeyName& k) { return k.field == field; });
  };
  auto length = [](float v) { return v >= kMinPrimitiveLength && v <= kMaxPrimitiveLength; };
  auto lengths = [&](const glm::vec3& v) { return length(v.x) && length(v.y) && length(v.z); };
  const std::string lengthRange = formatFloat(kMinPrimitiveLength) + " to " + formatFloat(kMaxPrimitiveLength);
  auto fail = [&](const std::string& what) { throw InputError(label + ": " + what); };

  if (!(std::isfinite(spec.center.x) && std::isfinite(spec.center.y) && std::isfinite(spec.center.z)))
    fail("center must be finite");
  if (uses(Field::Level) && (spec.level < 0 || spec.level > kMaxIcosphereLevel))
    fail("level must be 0 to " + std::to_string(kMaxIcosphereLevel) + ", got " + std::to_string(spec.level));
  if (uses(Field::Radius) && !length(spec.radius))
    fail("radius must be " + lengthRange + ", got " + formatFloat(spec.radius));
  if (uses(Field::Height) && !length(spec.height))
    fail("height must be " + lengthRange + ", got " + formatFloat(spec.height));
  if (uses(Field::Radii) && !lengths(spec.radii))
    fail("radii must each be " + lengthRange + ", got " + formatVector(spec.radii));
  if (uses(Field::Size) && !lengths(spec.size))
    fail("size must each be " + lengthRange + ", got " + formatVector(spec.size));
  if (uses(Field::Segments) && (spec.segments < kMinSegments || spec.segments > kMaxSegments))
    fail("segments must be " + std::to_string(kMinSegments) + " to " + std::to_string(kMaxSegments) +
         ", got " + std::to_string(spec.segments));
  if (uses(Field::Resolution)) {
    const bool implicit = spec.kind == "humanoid" || spec.kind == "quadruped";
    const int lowest = implicit ? kMinImplicitResolution : 1;
    const int highest = implicit ? kMaxImplicitResolution : kMaxBoxResolution;
    if (spec.resolution < lowest || spec.resolution > highest)
      fail("resolution must be " + std::to_string(lowest) + " to " + std::to_string(highest) + ", got " +
           std::to_string(spec.resolution));
  }
  if (spec.kind == "capsule" && !(spec.height >= 2.0f * spec.radius))
    fail("height " + formatFloat(spec.height) + " is less than the diameter " +
         formatFloat(2.0f * spec.radius));
  // Extreme proportions make faces too thin for float precision; keep every shape's aspect sane.
  if (spec.kind == "cylinder" && (spec.height / spec.radius > 1e4f || spec.radius / spec.height > 1e4f))
    fail("height and radius differ by more than 10^4");
  const float smallest = smallestLength(spec, *entry);
  const float offset = std::max({std::abs(spec.center.x), std::abs(spec.center.y), std::abs(spec.center.z)});
  if (!(offset <= kMaxCentreOffset * smallest))
    fail("center " + formatVector(spec.center) + " is more than " + formatFloat(kMaxCentreOffset) +
         " times the shape's smallest length (" + formatFloat(smallest) + ") from the origin: float coordinates would merge its vertices");
  if (const std::optional<double> vertices = plannedVertexCount(spec); vertices && *vertices > kMaxPrimitiveVertices)
    fail("would make " + wholeNumber(*vertices) + " vertices, more than the " + wholeNumber(kMaxPrimitiveVertices) +
         " a primitive may have (" + howToShrink(spec) + ")");
}

std::optional<double> plannedVertexCount(const PrimitiveSpec& spec) {
  if (spec.kind == "sphere" || spec.kind == "ellipsoid") return 10.0 * std::pow(4.0, spec.level) + 2.0;
  if (spec.kind == "cylinder") return cylinderVertexCount(spec);
  if (spec.kind == "capsule") return capsuleVertexCount(spec);
  if (spec.kind == "box") return boxVertexCount(spec);
  return std::nullopt;
}

std::string describePrimitiveSpec(const PrimitiveSpec& spec) {
  const KindKeys* entry = findKind(spec.kind);
  if (!entry) return spec.kind;
  std::string text = spec.kind;
  char separator = ':';
  std::vector<Field> written;
  for (const KeyName& key : entry->keys) {
    if (std::find(written.begin(), written.end(), key.field) != written.end()) continue;
    written.push_back(key.field);
    std::string value;
    switch (key.field) {
      case Field::Level:
        value = std::to_string(spec.level);
        break;
      case Field::Segments:
        value = std::to_string(spec.segments);
        break;
      case Field::Resolution:
        value = std::to_string(spec.resolution);
        break;
      case Field::Radius:
        value = formatFloat(spec.radius);
        break;
      case Field::Height:
        value = formatFloat(spec.height);
        break;
      case Field::Radii:
        value = formatVector(spec.radii);
        break;
      case Field::Size:
        value = formatVector(spec.size);
        break;
      case Field::Center:
        value = formatVector(spec.center);
        break;
    }
    text += separator + std::string(key.name) + "=" + value;
    separator = ',';
  }
  return text;
}

}  // namespace sdm
