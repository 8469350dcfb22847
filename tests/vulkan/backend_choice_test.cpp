// --backend auto|cpu|vulkan and --device: what is picked, what is refused, and what the command
// says about it.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "device_info.h"
#include "device_selection.h"
#include "instance.h"
#include "support/test_support.h"
#include "vulkan/backend_factory.h"

using namespace sdm;

namespace {

// The type of the device `--backend vulkan` would take by default.
VkPhysicalDeviceType defaultDeviceType() {
  const engine::Instance instance;
  const std::vector<engine::DeviceInfo> devices = engine::describeDevices(instance);
  return devices[engine::selectDevice(devices, "")].type;
}

}  // namespace

TEST_CASE("backend choice: cpu, vulkan and auto", "[vulkan][backend]") {
  std::string description;
  CHECK(makeBackend("cpu", "", 2, description)->name() == "cpu");
  CHECK(description == "cpu (2 threads)");

  const auto vulkan = makeBackend("vulkan", "", 2, description);
  CHECK(vulkan->name() == "vulkan");
  CHECK(description.rfind("vulkan on ", 0) == 0);

  // auto takes a GPU; a CPU driver such as lavapipe only when asked for by name.
  const auto automatic = makeBackend("auto", "", 2, description);
  if (defaultDeviceType() == VK_PHYSICAL_DEVICE_TYPE_CPU) {
    CHECK(automatic->name() == "cpu");
    CHECK(description.find("is a CPU driver") != std::string::npos);
    CHECK(makeBackend("auto", "0", 2, description)->name() == "vulkan");
  } else {
    CHECK(automatic->name() == "vulkan");
  }
}

TEST_CASE("backend choice: refusals name the problem", "[vulkan][backend]") {
  std::string description;
  CHECK_THROWS_WITH(makeBackend("gpu", "", 2, description), Catch::Contains("unknown backend 'gpu'"));
  CHECK_THROWS_WITH(makeBackend("cpu", "0", 2, description), Catch::Contains("--backend cpu computes on the CPU"));
  CHECK_THROWS_AS(makeBackend("vulkan", "no-such-device", 2, description), InputError);
  CHECK_THROWS_WITH(makeBackend("vulkan", "no-such-device", 2, description),
                    Catch::Contains("no Vulkan device name contains 'no-such-device'"));
  CHECK_THROWS_WITH(makeBackend("vulkan", "17", 2, description), Catch::Contains("there is no Vulkan device 17"));
}

TEST_CASE("sdm devices lists the devices, as text and as JSON", "[vulkan][cli]") {
  const test::CommandResult text = test::runSdm("devices");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("(default)") != std::string::npos);
  CHECK(text.out.find("compute queue") != std::string::npos);

  const test::CommandResult json = test::runSdm("devices --json");
  REQUIRE(json.exitCode == 0);
  const nlohmann::json parsed = nlohmann::json::parse(json.out);
  REQUIRE(parsed["devices"].size() >= 1);
  int defaults = 0;
  for (const auto& d : parsed["devices"]) {
    CHECK(d.contains("name"));
    CHECK(d.contains("type"));
    CHECK(d["max_workgroup_invocations"].get<int>() > 0);
    defaults += d["default"].get<bool>();
  }
  CHECK(defaults == 1);
}

TEST_CASE("sdm fit --backend: the report names backend, device and kernel times; bad choices exit 2", "[vulkan][cli]") {
  const auto dir = test::scratchDir("backend-choice");
  const std::string out = (dir / "fit.glb").string(), report = (dir / "fit.json").string();
  const test::CommandResult ok =
      test::runSdm("fit sphere:L2 ellipsoid --backend vulkan --progress none -o " + out + " --report " + report);
  INFO(ok.err);
  REQUIRE(ok.exitCode == 0);
  CHECK(ok.err.find("backend vulkan on ") != std::string::npos);
  const nlohmann::json parsed = nlohmann::json::parse(test::readFile(report));
  CHECK(parsed["backend"]["name"] == "vulkan");
  CHECK(!parsed["backend"]["device"].get<std::string>().empty());
  CHECK(parsed["backend"]["kernel_seconds"]["winners"].get<double>() > 0);
  CHECK(parsed["backend"]["kernel_seconds"]["updates"].get<double>() > 0);

  const std::string refused = (dir / "refused.glb").string();
  for (const std::string arguments : {"--backend vulkan --device no-such-device", "--backend gpu", "--backend cpu --device 0"}) {
    const test::CommandResult bad = test::runSdm("fit sphere:L2 ellipsoid -o " + refused + " " + arguments);
    INFO(arguments << ": " << bad.err);
    CHECK(bad.exitCode == 2);
    CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
    CHECK(!std::filesystem::exists(refused));
  }
}
