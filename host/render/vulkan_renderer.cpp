#include "render/vulkan_renderer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "command_sequence.h"
#include "device_buffer.h"
#include "graphics_pipeline.h"
#include "offscreen_target.h"
#include "render/camera.h"
#include "render/ghost_tint.h"
#include "render/palette.h"
#include "shaders/render_frag.spv.h"
#include "shaders/render_vert.spv.h"

namespace sdm {
namespace {

namespace layout = shaders::render_vert::layout;

// RenderPush in shaders/include/render_view.glsl: one view's camera, light and palette.
// Each vec3 shares 16 bytes with the scalar after it, as std430 lays them out.
struct RenderPush {
  glm::vec3 right;
  float shading;
  glm::vec3 up;
  float ndcPerPixel;
  glm::vec3 forward;
  float depthPerUnit;
  glm::vec3 centre;
  float ndcPerUnit;
  glm::vec3 light;
  std::uint32_t flags;
  glm::vec3 grey;
  float unused0;
  glm::vec3 red;
  float unused1;
};
static_assert(sizeof(RenderPush) == layout::RenderPush::kSize);
static_assert(offsetof(RenderPush, shading) == layout::RenderPush::shading);
static_assert(offsetof(RenderPush, ndcPerPixel) == layout::RenderPush::ndcPerPixel);
static_assert(offsetof(RenderPush, forward) == layout::RenderPush::forward);
static_assert(offsetof(RenderPush, depthPerUnit) == layout::RenderPush::depthPerUnit);
static_assert(offsetof(RenderPush, centre) == layout::RenderPush::centre);
static_assert(offsetof(RenderPush, ndcPerUnit) == layout::RenderPush::ndcPerUnit);
static_assert(offsetof(RenderPush, light) == layout::RenderPush::light);
static_assert(offsetof(RenderPush, flags) == layout::RenderPush::flags);
static_assert(offsetof(RenderPush, grey) == layout::RenderPush::grey);
static_assert(offsetof(RenderPush, red) == layout::RenderPush::red);
static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::uvec3) == 3 * sizeof(std::uint32_t),
              "positions, colours and triangles are uploaded as packed arrays");

// RenderPush.flags (RENDER_* in render_view.glsl).
constexpr std::uint32_t kVertexColours = 1, kRedFaces = 2, kBackFacesRed = 4;
constexpr std::uint32_t kMeshBuffers = 4;  // positions, triangles, colours, red faces

// Readback per submission: views are drawn in batches whose pixels fit in this many bytes.
constexpr VkDeviceSize kReadbackBudget = VkDeviceSize(256) << 20;

// The mesh pass writes its unbiased depth (in [0, 1]) to alpha; the clear value says "nothing".
constexpr float kNothingDrawn = 2.0f;
constexpr float kClearColour[4] = {palette::kBackground.x, palette::kBackground.y, palette::kBackground.z, kNothingDrawn};

void requireConsistent(const RenderMesh& mesh, const char* what) {
  const std::size_t vertices = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    if (t.x >= vertices || t.y >= vertices || t.z >= vertices)
      throw std::invalid_argument(std::string(what) + ": face " + std::to_string(f) + " indexes past its " +
                                  std::to_string(vertices) + " vertices");
  }
  if (!mesh.vertexColours.empty() && mesh.vertexColours.size() != vertices)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(mesh.vertexColours.size()) + " colours for " +
                                std::to_string(vertices) + " vertices");
  if (!mesh.redFaces.empty() && mesh.redFaces.size() != mesh.triangles.size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(mesh.redFaces.size()) + " red-face flags for " +
                                std::to_string(mesh.triangles.size()) + " faces");
}

// What render.vert reads of one mesh, in device buffers. A list the mesh does not have is a
// 4-byte placeholder the shader never reads (its flag is off).
struct MeshBuffers {
  engine::DeviceBuffer positions, triangles, colours, redFaces;
  std::uint32_t vertexCount;  // three per face

  MeshBuffers(engine::ComputeDevice& device, const RenderMesh& mesh, const std::string& name)
      : positions(device, mesh.positions.size_bytes(), name + " positions"),
        triangles(device, mesh.triangles.size_bytes(), name + " triangles"),
        colours(device, mesh.vertexColours.size_bytes(), name + " colours"),
        // One byte per face, read as 32-bit words: rounded up to whole words.
        redFaces(device, (mesh.redFaces.size() + 3) / 4 * 4, name + " red faces"),
        vertexCount(std::uint32_t(3 * mesh.triangles.size())) {}

  void upload(engine::CommandSequence& sequence, const RenderMesh& mesh) {
    sequence.upload(positions, mesh.positions.data(), mesh.positions.size_bytes());
    sequence.upload(triangles, mesh.triangles.data(), mesh.triangles.size_bytes());
    sequence.upload(colours, mesh.vertexColours.data(), mesh.vertexColours.size_bytes());
    if (!mesh.redFaces.empty()) {
      std::vector<std::uint8_t> words((mesh.redFaces.size() + 3) / 4 * 4, 0);
      std::copy(mesh.redFaces.begin(), mesh.redFaces.end(), words.begin());
      sequence.upload(redFaces, words.data(), words.size());  // bytes in order: little-endian words, face f in byte f % 4
    }
  }
};

bool fitsDevice(const engine::DeviceInfo& info, const RenderMesh& mesh) {
  const std::size_t limit = info.maxStorageBufferRange;
  return mesh.positions.size_bytes() <= limit && mesh.triangles.size_bytes() <= limit && 3 * mesh.triangles.size() <= UINT32_MAX;
}

// The depth range the views map to [0, 1]: every finite point of mesh and ghost lies within
// `extent` of the framing centre along any view direction, so no face is clipped in depth (the
// software renderer clips nothing).
float depthExtent(const RenderScene& scene) {
  float farthest = 0.0f;
  const auto include = [&](std::span<const glm::vec3> points) {
    for (const glm::vec3& p : points) {
      const float d = glm::length(p - scene.framing.centre);
      if (std::isfinite(d)) farthest = std::max(farthest, d);
    }
  };
  include(scene.mesh.positions);
  if (scene.ghost) include(scene.ghost->positions);
  return farthest > 0.0f ? 1.01f * farthest : 1.0f;
}

RenderPush pushFor(const View& view, const Framing& framing, int size, float extent, const RenderMesh& mesh, bool ghost) {
  const Camera camera = cameraFor(view, framing, size);
  RenderPush push{};
  push.right = camera.right;
  push.up = camera.up;
  push.forward = camera.forward;
  push.centre = camera.centre;
  push.light = camera.light;
  push.grey = palette::kGrey;
  push.red = palette::kRed;
  push.ndcPerUnit = camera.pixelsPerUnit / camera.half;
  push.ndcPerPixel = 1.0f / camera.half;
  push.depthPerUnit = 0.5f / extent;
  push.shading = mesh.shading;
  if (!ghost) {
    push.flags = (mesh.vertexColours.empty() ? 0 : kVertexColours) | (mesh.redFaces.empty() ? 0 : kRedFaces) |
                 (mesh.backFacesRed ? kBackFacesRed : 0);
  }
  return push;
}

// A depth in [0, 1] back to depth along the view, what the software renderer's z-buffer holds;
// 1 and above (the cleared values) are "nothing drawn".
float viewDepth(float stored, float depthPerUnit) {
  return stored >= 1.0f ? std::numeric_limits<float>::infinity() : (stored - 0.5f) / depthPerUnit;
}

}  // namespace

struct VulkanRenderer::Gpu {
  std::unique_ptr<engine::OffscreenTarget> meshTarget, ghostTarget;  // colour + depth; depth only
  std::unique_ptr<engine::GraphicsPipeline> meshPipeline, ghostPipeline;

  void resize(engine::ComputeDevice& device, std::uint32_t size) {
    if (meshTarget && meshTarget->shape().width == size) return;
    meshTarget.reset(), ghostTarget.reset();  // free first: the old and new images need not fit together
    meshTarget = std::make_unique<engine::OffscreenTarget>(device, engine::OffscreenTargetShape{size, size, true});
    ghostTarget = std::make_unique<engine::OffscreenTarget>(device, engine::OffscreenTargetShape{size, size, false});
  }
};

VulkanRenderer::VulkanRenderer(engine::DeviceOptions options) : gpu_(std::make_unique<Gpu>()) {
  options.graphicsQueue = true;
  device_ = std::make_unique<engine::ComputeDevice>(options);
  // Pipelines are made for the targets' render passes, which any size shares: a 1-pixel pair
  // builds them now, so that a device that cannot draw fails here, before any picture.
  gpu_->resize(*device_, 1);
  engine::GraphicsPipelineSource mesh{"render", shaders::render_vert::spirv, shaders::render_frag::spirv, kMeshBuffers,
                                      sizeof(RenderPush)};
  gpu_->meshPipeline = std::make_unique<engine::GraphicsPipeline>(*device_, *gpu_->meshTarget, mesh);
  engine::GraphicsPipelineSource ghost{"render ghost depth", shaders::render_vert::spirv, {}, kMeshBuffers, sizeof(RenderPush)};
  gpu_->ghostPipeline = std::make_unique<engine::GraphicsPipeline>(*device_, *gpu_->ghostTarget, ghost);
}

// The members' destructors run in reverse order: everything on the device, then the device.
VulkanRenderer::~VulkanRenderer() { gpu_.reset(); }

std::string VulkanRenderer::name() const { return "vulkan (" + device_->info().name + ")"; }

std::vector<Image> VulkanRenderer::render(const RenderScene& scene, std::span<const View> views, int size) {
  if (size < 1) throw std::invalid_argument("a view needs at least one pixel");
  if (views.empty()) return {};
  const RenderMesh* ghostMesh = scene.ghost && !scene.ghost->triangles.empty() ? scene.ghost : nullptr;
  requireConsistent(scene.mesh, "mesh");
  if (ghostMesh) requireConsistent(*ghostMesh, "ghost");
  if (!fitsDevice(device_->info(), scene.mesh) || (ghostMesh && !fitsDevice(device_->info(), *ghostMesh))) {
    std::cerr << "sdm: the mesh is larger than one storage buffer of " << device_->info().name
              << " can hold; drawing it with the software renderer\n";
    return makeSoftwareRenderer()->render(scene, views, size);
  }

  engine::ComputeDevice& device = *device_;
  gpu_->resize(device, std::uint32_t(size));
  const engine::OffscreenTarget& meshTarget = *gpu_->meshTarget;
  const engine::OffscreenTarget& ghostTarget = *gpu_->ghostTarget;

  MeshBuffers mesh(device, scene.mesh, "mesh");
  engine::GraphicsPipeline::Bindings meshBindings(device, *gpu_->meshPipeline);
  meshBindings.bind({&mesh.positions, &mesh.triangles, &mesh.colours, &mesh.redFaces});
  std::unique_ptr<MeshBuffers> ghost;
  std::unique_ptr<engine::GraphicsPipeline::Bindings> ghostBindings;
  if (ghostMesh) {
    ghost = std::make_unique<MeshBuffers>(device, *ghostMesh, "ghost");
    ghostBindings = std::make_unique<engine::GraphicsPipeline::Bindings>(device, *gpu_->ghostPipeline);
    ghostBindings->bind({&ghost->positions, &ghost->triangles, &ghost->colours, &ghost->redFaces});
  }

  // Readback layout of a batch of n views: n colour images (depth in alpha), then n ghost depth
  // images (colour offsets stay multiples of a colour texel).
  const VkDeviceSize colourBytes = meshTarget.colourBytes(), depthBytes = ghostTarget.depthBytes();
  const VkDeviceSize viewBytes = colourBytes + (ghostMesh ? depthBytes : 0);
  const std::size_t batch = std::clamp<std::size_t>(std::size_t(kReadbackBudget / viewBytes), 1, views.size());
  engine::DeviceBuffer readback(device, batch * viewBytes, "render readback");
  const auto colourAt = [&](std::size_t v) { return v * colourBytes; };
  const auto ghostDepthAt = [&](std::size_t v) { return batch * colourBytes + v * depthBytes; };

  const float extent = depthExtent(scene);
  const float coincident = 0.01f * scene.framing.radius;
  const std::size_t pixels = std::size_t(size) * size;
  engine::CommandSequence sequence(device, 0);
  std::vector<Image> images;
  images.reserve(views.size());
  for (std::size_t first = 0; first < views.size(); first += batch) {
    const std::size_t count = std::min(batch, views.size() - first);
    sequence.begin();
    if (first == 0) {
      mesh.upload(sequence, scene.mesh);
      if (ghost) ghost->upload(sequence, *ghostMesh);
      sequence.barrier(engine::Hazard::TransferWriteVertexRead);  // staging copies before the draws read them
    }
    const VkCommandBuffer commands = sequence.recordingBuffer();
    for (std::size_t v = 0; v < count; ++v) {
      const View& view = views[first + v];
      const RenderPush meshPush = pushFor(view, scene.framing, size, extent, scene.mesh, false);
      meshTarget.begin(commands, kClearColour);
      gpu_->meshPipeline->draw(commands, meshTarget, meshBindings, &meshPush, sizeof(meshPush), mesh.vertexCount);
      meshTarget.end(commands);
      meshTarget.copyColourTo(commands, readback, colourAt(v));
      if (ghost) {
        const RenderPush ghostPush = pushFor(view, scene.framing, size, extent, *ghostMesh, true);
        ghostTarget.begin(commands, kClearColour);
        gpu_->ghostPipeline->draw(commands, ghostTarget, *ghostBindings, &ghostPush, sizeof(ghostPush), ghost->vertexCount);
        ghostTarget.end(commands);
        ghostTarget.copyDepthTo(commands, readback, ghostDepthAt(v));
      }
    }
    sequence.download(readback, batch * viewBytes);
    sequence.submitAndWait();

    const float depthPerUnit = 0.5f / extent;
    std::vector<float> colour(4 * pixels), depth(pixels), ghostDepth(ghost ? pixels : 0);
    for (std::size_t v = 0; v < count; ++v) {
      sequence.read(readback, colour.data(), colourBytes, colourAt(v));
      Image image(size, size, palette::kBackground);
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const std::size_t i = std::size_t(y) * size + x;
          const float* c = &colour[4 * i];
          image.set(x, y, glm::vec3(c[0], c[1], c[2]));
          depth[i] = viewDepth(c[3], depthPerUnit);
        }
      if (ghost) {
        sequence.read(readback, ghostDepth.data(), depthBytes, ghostDepthAt(v));
        for (float& d : ghostDepth) d = viewDepth(d, depthPerUnit);
        tintGhost(image, depth, ghostDepth, coincident);
      }
      images.push_back(std::move(image));
    }
  }
  return images;
}

}  // namespace sdm
