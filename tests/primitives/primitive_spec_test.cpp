// parsePrimitiveSpec, primitiveKinds and looksLikePrimitiveSpec.
#include <catch2/catch.hpp>

#include <limits>

#include "core/errors.h"
#include "primitives/primitive_shapes.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

// The InputError message for a spec, or "" when it parses.
std::string parseError(const std::string& text) {
  try {
    parsePrimitiveSpec(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("primitiveKinds lists every built-in shape", "[primitives][spec]") {
  const std::vector<std::string> expected = {"sphere", "ellipsoid", "cylinder", "capsule",
                                             "box",    "humanoid",  "quadruped"};
  CHECK(primitiveKinds() == expected);
  for (const std::string& kind : expected) CHECK(parsePrimitiveSpec(kind).kind == kind);
}

TEST_CASE("a bare kind takes the documented defaults", "[primitives][spec]") {
  const PrimitiveSpec spec = parsePrimitiveSpec("sphere");
  const PrimitiveSpec defaults;
  CHECK(spec.level == defaults.level);
  CHECK(spec.radius == defaults.radius);
  CHECK(spec.center == glm::vec3(0.0f));
  CHECK(parsePrimitiveSpec("box").resolution == 48);
  CHECK(parsePrimitiveSpec("cylinder").segments == 64);
}

TEST_CASE("spec parameters are parsed", "[primitives][spec]") {
  CHECK(parsePrimitiveSpec("sphere:L5").level == 5);
  CHECK(parsePrimitiveSpec("sphere:L0").level == 0);
  CHECK(parsePrimitiveSpec("ellipsoid:L2").level == 2);

  const PrimitiveSpec sphere = parsePrimitiveSpec("sphere:level=3,r=2.5");
  CHECK(sphere.level == 3);
  CHECK(sphere.radius == 2.5f);
  CHECK(parsePrimitiveSpec("sphere:radius=0.25,L6").radius == 0.25f);

  const PrimitiveSpec cylinder = parsePrimitiveSpec("cylinder:r=0.5,h=3,segments=32,center=1x-2x3.5");
  CHECK(cylinder.radius == 0.5f);
  CHECK(cylinder.height == 3.0f);
  CHECK(cylinder.segments == 32);
  CHECK(cylinder.center == glm::vec3(1.0f, -2.0f, 3.5f));
  CHECK(parsePrimitiveSpec("capsule:radius=0.5,height=2").height == 2.0f);

  CHECK(parsePrimitiveSpec("ellipsoid:radii=1x2x3").radii == glm::vec3(1.0f, 2.0f, 3.0f));
  CHECK(parsePrimitiveSpec("box:size=2").size == glm::vec3(2.0f));
  CHECK(parsePrimitiveSpec("box:size=1x2x3,res=8").size == glm::vec3(1.0f, 2.0f, 3.0f));
  CHECK(parsePrimitiveSpec("box:resolution=12").resolution == 12);
  CHECK(parsePrimitiveSpec("humanoid:h=1.8,res=32").height == 1.8f);
  CHECK(parsePrimitiveSpec("quadruped:size=2x1x1,resolution=40").size == glm::vec3(2.0f, 1.0f, 1.0f));
  CHECK(parsePrimitiveSpec("sphere:r=1e-2").radius == 0.01f);
  CHECK(parsePrimitiveSpec("sphere: r = 2 , L3").radius == 2.0f);  // spaces around parts are allowed
}

TEST_CASE("an unknown parameter is named with the ones the kind knows", "[primitives][spec]") {
  CHECK(parseError("cylinder:q=3") ==
        "cylinder:q=3: unknown parameter 'q' (known: r, radius, h, height, segments, center)");
  CHECK(parseError("sphere:segments=8") ==
        "sphere:segments=8: unknown parameter 'segments' (known: L, level, r, radius, center)");
  CHECK(parseError("box:r=1") == "box:r=1: unknown parameter 'r' (known: size, res, resolution, center)");
  CHECK(parseError("cylinder:L5").find("unknown parameter 'L'") != std::string::npos);
  CHECK(parseError("sphere:L5x").find("unknown parameter 'L5x'") != std::string::npos);
}

TEST_CASE("an unknown kind is named with the known kinds", "[primitives][spec]") {
  CHECK(parseError("cone:r=1") ==
        "cone:r=1: unknown primitive 'cone' (known: sphere, ellipsoid, cylinder, capsule, box, humanoid, "
        "quadruped)");
  CHECK_FALSE(parseError("Sphere").empty());  // kinds are case-sensitive
  CHECK_FALSE(parseError("").empty());
}

TEST_CASE("bad values are refused with a one-line message naming them", "[primitives][spec]") {
  struct Case {
    const char* spec;
    const char* mentions;
  };
  const Case cases[] = {
      {"sphere:r=abc", "'r' must be a number, got 'abc'"},
      {"sphere:r=", "'r' must be a number, got ''"},
      {"sphere:r=1.5.2", "'r'"},
      {"sphere:r=nan", "'r'"},
      {"sphere:r=inf", "'r'"},
      {"sphere:r=-1", "radius must be 1e-06 to 1e+06, got -1"},
      {"sphere:r=0", "radius must be 1e-06 to 1e+06, got 0"},
      {"sphere:r=1e-7", "radius must be 1e-06 to 1e+06"},
      {"sphere:r=2e6", "radius must be 1e-06 to 1e+06"},
      {"sphere:L=2.5", "'L' must be a whole number"},
      {"sphere:L=-1", "level must be 0 to 10"},
      {"sphere:L11", "level must be 0 to 10"},
      {"ellipsoid:radii=1x2", "'radii' must be three numbers"},
      {"ellipsoid:radii=1x0x2", "radii must each be 1e-06 to 1e+06"},
      {"box:size=1x2x3x4", "'size'"},
      {"box:size=-1", "size must each be 1e-06 to 1e+06"},
      {"box:size=1x1x1e7", "size must each be 1e-06 to 1e+06"},
      {"box:res=1301", "resolution must be 1 to 1300, got 1301"},
      {"box:res=0", "resolution must be 1 to"},
      {"cylinder:segments=2", "segments must be 3 to"},
      {"cylinder:segments=many", "'segments' must be a whole number"},
      {"cylinder:h=-2", "height must be 1e-06 to 1e+06"},
      {"cylinder:segments=100000", "segments must be 3 to 4096, got 100000"},
      {"capsule:segments=4097", "segments must be 3 to 4096"},
      {"humanoid:h=1e9", "height must be 1e-06 to 1e+06"},
      {"capsule:r=1,h=1", "less than the diameter"},
      {"humanoid:res=10", "resolution must be 24 to 400"},
      {"quadruped:res=100000", "resolution must be 24 to 400"},
      {"sphere:center=1x2", "'center' must be three numbers"},
      {"sphere:r=1,radius=2", "'radius' is given twice"},
      {"sphere:L3,level=4", "is given twice"},
      {"sphere:,r=1", "empty parameter"},
      {"sphere:r=1,", "empty parameter"},
      {"sphere:r", "'r' needs a value"},
  };
  for (const Case& c : cases) {
    INFO(c.spec);
    const std::string message = parseError(c.spec);
    CHECK(message.find(c.mentions) != std::string::npos);
    CHECK(message.rfind(std::string(c.spec) + ": ", 0) == 0);  // starts with the spec as written
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("looksLikePrimitiveSpec recognises a known kind before the colon", "[primitives][spec]") {
  CHECK(looksLikePrimitiveSpec("sphere"));
  CHECK(looksLikePrimitiveSpec("sphere:L5"));
  CHECK(looksLikePrimitiveSpec("box:size=1x2x3"));
  CHECK(looksLikePrimitiveSpec("humanoid:res=32"));
  CHECK(looksLikePrimitiveSpec("cylinder:q=3"));  // a known kind with a bad parameter is still a spec
  CHECK_FALSE(looksLikePrimitiveSpec("bunny.off"));
  CHECK_FALSE(looksLikePrimitiveSpec("sphere.obj"));
  CHECK_FALSE(looksLikePrimitiveSpec("spheres"));
  CHECK_FALSE(looksLikePrimitiveSpec("cone:r=1"));
  CHECK_FALSE(looksLikePrimitiveSpec("C:\\meshes\\sphere.obj"));
  CHECK_FALSE(looksLikePrimitiveSpec(""));
}

TEST_CASE("specs made in code are validated too", "[primitives][spec]") {
  PrimitiveSpec spec;
  spec.kind = "cone";
  CHECK_THROWS_AS(makePrimitive(spec), InputError);
  CHECK_THROWS_AS(makeAnalyticSurface(spec), InputError);
  spec.kind = "sphere";
  spec.radius = -1.0f;
  CHECK_THROWS_WITH(makePrimitive(spec), Catch::Contains("radius must be 1e-06 to 1e+06"));
  spec.radius = 1.0f;
  spec.level = 12;
  CHECK_THROWS_AS(makePrimitive(spec), InputError);
}

TEST_CASE("a centre far from the origin against the shape's size is refused", "[primitives][spec]") {
  // At 10^12 radii from the origin, floats merge a sphere's vertices into faces without area.
  CHECK_THAT(parseError("sphere:r=1e-6,center=1e6x0x0"),
             Catch::Contains("more than 1000 times the shape's smallest length (1e-06)"));
  CHECK_THAT(parseError("box:size=1x2x0.001,center=0x0x1.5"), Catch::Contains("smallest length (0.001)"));
  CHECK_THAT(parseError("cylinder:r=0.01,h=1,center=-11x0x0"), Catch::Contains("smallest length (0.01)"));
  CHECK(parseError("sphere:r=0.5,center=500x-500x500") == "");  // exactly 1000 radii is allowed
  CHECK(parseError("box:size=1x2x3,center=999x0x-999") == "");
  PrimitiveSpec spec;
  spec.kind = "sphere";
  spec.center = {1.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
  CHECK_THROWS_WITH(makePrimitive(spec), Catch::Contains("center must be finite"));
}

TEST_CASE("a spec whose vertex count would pass the cap is refused before anything is made", "[primitives][spec]") {
  // Each is within its parameters' ranges; together they would need gigabytes.
  struct Case {
    const char* spec;
    const char* lower;
  };
  const Case cases[] = {
      {"cylinder:segments=4096,h=4", "lower the segments"},
      {"cylinder:segments=2000,r=0.001,h=10", "lower the segments"},
      {"capsule:r=1e-6,h=1e6", "lower the segments"},
      {"capsule:segments=4096,r=1,h=6", "lower the segments"},
  };
  for (const Case& c : cases) {
    INFO(c.spec);
    const std::string message = parseError(c.spec);
    CHECK_THAT(message, Catch::Contains("vertices, more than the 10,485,762 a primitive may have"));
    CHECK_THAT(message, Catch::Contains(c.lower));
  }
  // The largest of each kind within the ranges passes.
  for (const char* spec : {"sphere:L10", "ellipsoid:L10", "box:res=1300", "cylinder:segments=4096", "capsule:segments=4096"}) {
    INFO(spec);
    const std::optional<double> planned = plannedVertexCount(parsePrimitiveSpec(spec));
    REQUIRE(planned);
    CHECK(*planned <= kMaxPrimitiveVertices);
  }
  CHECK_FALSE(plannedVertexCount(parsePrimitiveSpec("humanoid")));
}

TEST_CASE("the planned vertex count is the count makePrimitive makes", "[primitives][spec]") {
  const char* specs[] = {"sphere:L0", "sphere:L3", "ellipsoid:L2", "cylinder", "cylinder:segments=3",
                         "cylinder:r=0.1,h=3,segments=24", "cylinder:r=2,h=0.2,segments=40", "cylinder:r=1,h=1e-4",
                         "capsule", "capsule:segments=3", "capsule:r=0.5,h=1.01", "capsule:r=0.2,h=3,segments=12",
                         "capsule:r=0.01,h=50,segments=5", "box", "box:res=1", "box:size=1x2x3,res=10",
                         "box:size=0.1x1x1,res=16", "box:size=1x1x1e-3,res=20"};
  for (const char* text : specs) {
    INFO(text);
    const PrimitiveSpec spec = parsePrimitiveSpec(text);
    const std::optional<double> planned = plannedVertexCount(spec);
    REQUIRE(planned);
    CHECK(*planned == double(makePrimitive(spec).vertexCount()));
  }
}
