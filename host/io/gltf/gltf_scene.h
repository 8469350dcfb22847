#pragma once
// Which nodes a glTF scene draws, in which order, and where.
#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>
#include <string>
#include <vector>

namespace sdm::gltf {

struct PlacedNode {
  int node = -1;
  glm::dmat4 world{1.0};  // node space -> world space, parents' transforms included
};

/// The nodes of the default scene (scene 0 when none is named; every parentless node when the
/// file has no scenes), depth first: a parent before its children, children in the order listed.
/// Throws InputError for dangling indices, cycles and nodes with two parents.
std::vector<PlacedNode> placeSceneNodes(const tinygltf::Model& model, const std::string& label);

/// The node's own transform: its matrix, or translation * rotation * scale.
glm::dmat4 localTransform(const tinygltf::Node& node, int index, const std::string& label);

}  // namespace sdm::gltf
