#pragma once
// A watertight, manifold surface around anything (CGAL's 3D alpha wrapping, Portaneri et al.
// 2022): a soup with cracks, many pieces and non-manifold parts, or a bare point set. Its genus
// follows alpha: a ball of radius alpha cannot pass through gaps narrower than itself, so a larger
// alpha closes more of them; the offset is how far outside the input the surface lies.
#include <span>

#include <glm/vec3.hpp>

#include "target/triangle_soup.h"

namespace sdm {

/// Wraps the triangles of `soup`, or its points when it has no triangles.
TriangleSoup alphaWrap(const TriangleSoup& soup, double alpha, double offset);

}  // namespace sdm
