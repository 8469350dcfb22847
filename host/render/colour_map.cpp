#include "render/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/palette.h"

namespace sdm {
namespace {

// viridis sampled at t = 0, 1/32, ..., 1 (matplotlib's 256-entry _viridis_data at entry
// round(255 t)); linear interpolation between these stays within 2/255 of the full table.
constexpr std::array<glm::vec3, 33> kViridis = {{
    {0.267004f, 0.004874f, 0.329415f},
    {0.277018f, 0.050344f, 0.375715f},
    {0.282327f, 0.094955f, 0.417331f},
    {0.282884f, 0.135920f, 0.453427f},
    {0.278826f, 0.175490f, 0.483397f},
    {0.270595f, 0.214069f, 0.507052f},
    {0.258965f, 0.251537f, 0.524736f},
    {0.244972f, 0.287675f, 0.537260f},
    {0.229739f, 0.322361f, 0.545706f},
    {0.214298f, 0.355619f, 0.551184f},
    {0.199430f, 0.387607f, 0.554642f},
    {0.185556f, 0.418570f, 0.556753f},
    {0.172719f, 0.448791f, 0.557885f},
    {0.160665f, 0.478540f, 0.558115f},
    {0.149039f, 0.508051f, 0.557250f},
    {0.137770f, 0.537492f, 0.554906f},
    {0.127568f, 0.566949f, 0.550556f},
    {0.121148f, 0.592739f, 0.544641f},
    {0.120081f, 0.622161f, 0.534946f},
    {0.130067f, 0.651384f, 0.521608f},
    {0.153894f, 0.680203f, 0.504172f},
    {0.191090f, 0.708366f, 0.482284f},
    {0.239374f, 0.735588f, 0.455688f},
    {0.296479f, 0.761561f, 0.424223f},
    {0.360741f, 0.785964f, 0.387814f},
    {0.430983f, 0.808473f, 0.346476f},
    {0.506271f, 0.828786f, 0.300362f},
    {0.585678f, 0.846661f, 0.249897f},
    {0.668054f, 0.861999f, 0.196293f},
    {0.751884f, 0.874951f, 0.143228f},
    {0.835270f, 0.886029f, 0.102646f},
    {0.916242f, 0.896091f, 0.100717f},
    {0.993248f, 0.906157f, 0.143936f}
}};

}  // namespace

glm::vec3 viridis(float t) {
  if (!(t > 0.0f)) return kViridis.front();  // also NaN
  if (t >= 1.0f) return kViridis.back();
  const float u = t * float(kViridis.size() - 1);
  const std::size_t i = std::min(std::size_t(u), kViridis.size() - 2);
  const float f = u - float(i);
  return (1.0f - f) * kViridis[i] + f * kViridis[i + 1];
}

float defaultErrorScale(std::span<const float> distances) {
  float largest = 0.0f;
  for (float d : distances)
    if (std::isfinite(d)) largest = std::max(largest, d);
  return largest > 0.0f ? largest : 1.0f;
}

std::vector<glm::vec3> errorColours(std::span<const float> distances, float scale) {
  std::vector<glm::vec3> colours(distances.size());
  const float inverse = 1.0f / std::max(scale, 1e-30f);
  for (std::size_t i = 0; i < distances.size(); ++i) colours[i] = viridis(distances[i] * inverse);
  return colours;
}

std::vector<glm::vec3> labelColours(std::span<const float> distances, float anchorDistance, std::size_t* anchors) {
  std::vector<glm::vec3> colours(distances.size());
  std::size_t count = 0;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const bool anchor = distances[i] <= anchorDistance;
    count += anchor;
    colours[i] = anchor ? palette::kAnchor : palette::kFree;
  }
  if (anchors) *anchors = count;
  return colours;
}

}  // namespace sdm
