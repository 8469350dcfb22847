#include "io/gltf/gltf_scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/quaternion.hpp>

#include "core/errors.h"

namespace sdm::gltf {
namespace {

void requireSize(const std::vector<double>& values, std::size_t expected, const char* property, int node,
                 const std::string& label) {
  if (!values.empty() && values.size() != expected)
    throw InputError(label + ": node " + std::to_string(node) + ": " + property + " has " +
                     std::to_string(values.size()) + " numbers, expected " + std::to_string(expected));
}

std::vector<int> rootNodes(const tinygltf::Model& model, const std::string& label) {
  const std::size_t nodeCount = model.nodes.size();
  if (!model.scenes.empty()) {
    int scene = model.defaultScene;
    if (scene < 0) scene = 0;
    if (std::size_t(scene) >= model.scenes.size())
      throw InputError(label + ": the default scene is " + std::to_string(scene) + ", but there are " +
                       std::to_string(model.scenes.size()) + " scenes");
    return model.scenes[std::size_t(scene)].nodes;
  }
  // No scenes: every node that is nobody's child is a root.
  std::vector<bool> isChild(nodeCount, false);
  for (std::size_t i = 0; i < nodeCount; ++i) {
    for (int child : model.nodes[i].children) {
      if (child >= 0 && std::size_t(child) < nodeCount) isChild[std::size_t(child)] = true;
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < nodeCount; ++i) {
    if (!isChild[i]) roots.push_back(int(i));
  }
  return roots;
}

}  // namespace

glm::dmat4 localTransform(const tinygltf::Node& node, int index, const std::string& label) {
  requireSize(node.matrix, 16, "matrix", index, label);
  requireSize(node.translation, 3, "translation", index, label);
  requireSize(node.rotation, 4, "rotation", index, label);
  requireSize(node.scale, 3, "scale", index, label);
  if (!node.matrix.empty()) return glm::make_mat4(node.matrix.data());  // both column-major
  glm::dmat4 transform(1.0);
  if (!node.translation.empty())
    transform =
        glm::translate(transform, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (!node.rotation.empty()) {
    // glTF stores quaternions as (x, y, z, w); glm's constructor takes w first.
    const glm::dquat rotation(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    transform = transform * glm::toMat4(rotation);
  }
  if (!node.scale.empty())
    transform = glm::scale(transform, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return transform;
}

std::vector<PlacedNode> placeSceneNodes(const tinygltf::Model& model, const std::string& label) {
  const std::size_t nodeCount = model.nodes.size();
  const auto checkIndex = [&](int node, const std::string& referrer) {
    if (node < 0 || std::size_t(node) >= nodeCount)
      throw InputError(label + ": " + referrer + " names node " + std::to_string(node) + ", but there are " +
                       std::to_string(nodeCount) + " nodes");
  };

  // An explicit stack rather than recursion: a hostile file may chain a million nodes.
  std::vector<PlacedNode> stack;
  const std::vector<int> roots = rootNodes(model, label);
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
    checkIndex(*it, "the scene");
    stack.push_back({*it, glm::dmat4(1.0)});
  }
  std::vector<bool> visited(nodeCount, false);
  std::vector<PlacedNode> placed;
  while (!stack.empty()) {
    PlacedNode current = stack.back();
    stack.pop_back();
    const std::size_t index = std::size_t(current.node);
    if (visited[index])
      throw InputError(label + ": node " + std::to_string(current.node) +
                       " is reached twice in the scene (a glTF node has at most one parent and no cycles)");
    visited[index] = true;
    const tinygltf::Node& node = model.nodes[index];
    current.world = current.world * localTransform(node, current.node, label);
    placed.push_back(current);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
      checkIndex(*it, "node " + std::to_string(current.node));
      stack.push_back({*it, current.world});
    }
  }
  return placed;
}

}  // namespace sdm::gltf
