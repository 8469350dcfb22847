// Every numeric option of every command is refused outside its range - NaN and infinities
// always - with one line naming the option, exit 2 and nothing written, before any work.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "support/test_support.h"

using namespace sdm::test;

namespace {

struct BadOption {
  std::string arguments;  // what follows the command's base arguments
  std::string option;     // the name the message must carry
};

void expectOptionRefused(const CommandResult& result, const std::string& option) {
  INFO("stderr: " << result.err);
  CHECK(result.exitCode == 2);
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK_THAT(result.err, Catch::Contains(option + ":"));
  CHECK_THAT(result.err, Catch::Contains("must be"));
}

// Runs base + each bad option; every one is refused and `output` never appears.
void checkRefusals(const std::string& base, const std::vector<BadOption>& cases, const std::filesystem::path& output) {
  for (const BadOption& bad : cases) {
    INFO(base << " " << bad.arguments);
    expectOptionRefused(runSdm(base + " " + bad.arguments), bad.option);
    CHECK_FALSE(std::filesystem::exists(output));
  }
}

}  // namespace

TEST_CASE("sdm fit refuses every numeric option outside its range", "[cli][options]") {
  const auto dir = scratchDir("options-fit");
  const auto out = dir / "fit.glb";
  checkRefusals("fit sphere:L1 sphere:L2 -o " + shellQuote(out.string()),
                {
                    {"--seed -1", "--seed"},
                    {"--seed 18446744073709551616", "--seed"},
                    {"--seed 1e3", "--seed"},
                    {"--batch -1", "--batch"},
                    {"--batch 4097", "--batch"},
                    {"--batch 1.5", "--batch"},
                    {"--threads -1", "--threads"},
                    {"--threads 100000", "--threads"},
                    {"--beta nan", "--beta"},
                    {"--beta inf", "--beta"},
                    {"--beta -0.1", "--beta"},
                    {"--target-points -5", "--target-points"},
                    {"--target-points 20000001", "--target-points"},
                    {"--primitive-scale 0", "--primitive-scale"},
                    {"--primitive-scale nan", "--primitive-scale"},
                    {"--eta0 -1", "--eta0"},
                    {"--eta0 nan", "--eta0"},
                    {"--eta0 inf", "--eta0"},
                    {"--eta0 0", "--eta0"},
                    {"--eta0 1001", "--eta0"},
                    {"--eta0 1e999", "--eta0"},
                    {"--eta1 -1", "--eta1"},
                    {"--eta1 101", "--eta1"},
                    {"--finish-sweeps -1", "--finish-sweeps"},
                    {"--finish-pull-sweeps -2", "--finish-pull-sweeps"},
                    {"--finish-lambda nan", "--finish-lambda"},
                    {"--finish-lambda -1", "--finish-lambda"},
                    {"--finish-sphere-eta -0.5", "--finish-sphere-eta"},
                    {"--finish-sphere-eta nan", "--finish-sphere-eta"},
                    {"--finish-coverage-rounds -1", "--finish-coverage-rounds"},
                    {"--finish-coverage-rounds nan", "--finish-coverage-rounds"},
                    {"--finish-refine-passes 1001", "--finish-refine-passes"},
                    {"--finish-retries 101", "--finish-retries"},
                    {"--finish-retries -infinity", "--finish-retries"},
                },
                out);
}

TEST_CASE("sdm eval, average, render and primitive refuse every numeric option outside its range", "[cli][options]") {
  const auto dir = scratchDir("options-other");
  const auto sphere = dir / "sphere.off";
  REQUIRE(runSdm("primitive sphere:L1 -o " + shellQuote(sphere.string())).exitCode == 0);
  const std::string before = readFile(sphere);
  checkRefusals("eval " + shellQuote(sphere.string()) + " --target sphere:L2",
                {
                    {"--samples -1", "--samples"},
                    {"--samples 100000001", "--samples"},
                    {"--seed -1", "--seed"},
                    {"--coverage nan", "--coverage"},
                    {"--coverage -0.5", "--coverage"},
                    {"--coverage 1.5", "--coverage"},
                    {"--coverage inf", "--coverage"},
                },
                dir / "none");
  const auto png = dir / "render.png";
  checkRefusals("render sphere:L1 -o " + shellQuote(png.string()),
                {
                    {"--views 0", "--views"},
                    {"--views 7", "--views"},
                    {"--size 15", "--size"},
                    {"--size 8193", "--size"},
                    {"--size nan", "--size"},
                    {"--error-max nan", "--error-max"},
                    {"--error-max -1", "--error-max"},
                    {"--error-max inf", "--error-max"},
                },
                png);
  const auto mean = dir / "mean.glb";
  checkRefusals("average " + shellQuote(sphere.string()) + " " + shellQuote(sphere.string()) + " -o " +
                    shellQuote(mean.string()),
                {
                    {"--modes -1", "--modes"},
                    {"--modes 10001", "--modes"},
                    {"--modes 1.5", "--modes"},
                    {"--modes nan", "--modes"},
                },
                mean);
  const auto mesh = dir / "primitive.off";
  const std::string o = " -o " + shellQuote(mesh.string());
  checkRefusals("primitive",
                {
                    {"sphere --level -1" + o, "--level"},
                    {"sphere --level 11" + o, "--level"},
                    {"sphere --radius nan" + o, "--radius"},
                    {"sphere --radius 0" + o, "--radius"},
                    {"sphere --radius 1e7" + o, "--radius"},
                    {"cylinder --height inf" + o, "--height"},
                    {"cylinder --segments 2" + o, "--segments"},
                    {"cylinder --segments 100000" + o, "--segments"},
                    {"box --resolution 0" + o, "--resolution"},
                    {"box --resolution 1301" + o, "--resolution"},
                },
                mesh);
  CHECK(readFile(sphere) == before);
}

TEST_CASE("the ends of the ranges are accepted", "[cli][options]") {
  const auto dir = scratchDir("options-ends");
  const std::string o = " -o " + shellQuote((dir / "p.off").string());
  CHECK(runSdm("primitive sphere --level 0 --radius 1e-6" + o).exitCode == 0);
  CHECK(runSdm("primitive cylinder --segments 3 --radius 1e6 --height 1e6" + o).exitCode == 0);
  CHECK(runSdm("primitive box --resolution 1" + o).exitCode == 0);
  CHECK(runSdm("eval " + shellQuote((dir / "p.off").string()) + " --target box --coverage 0 --samples 0").exitCode == 0);
  const CommandResult fit = runSdm("fit sphere:L1 sphere:L2 -o " + shellQuote((dir / "f.glb").string()) +
                                   " --seed 18446744073709551615 --eta0 0.001 --batch 4096 --threads 1 --finish-pull-sweeps -1"
                                   " --finish-sphere-eta -1 --finish-retries 0");
  INFO(fit.err);
  CHECK(fit.exitCode == 0);
}

TEST_CASE("counts derived from the options are bounded before anything is allocated", "[cli][options]") {
  const auto dir = scratchDir("options-derived");
  const auto out = dir / "fit.glb";
  // eta0 x control points: 1000 x 1,000,001 selections a pass, more than the cap.
  const CommandResult fit =
      runSdm("fit sphere:L1 sphere:L2 --eta0 1000 --target-points 1000001 -o " + shellQuote(out.string()));
  INFO(fit.err);
  CHECK(fit.exitCode == 2);
  CHECK(std::count(fit.err.begin(), fit.err.end(), '\n') == 1);
  CHECK_THAT(fit.err, Catch::Contains("--eta0 1000: 1000001000 selections a pass"));
  CHECK_FALSE(std::filesystem::exists(out));
  // Segments and height within their ranges, together beyond the primitive vertex cap.
  const auto mesh = dir / "cylinder.off";
  const CommandResult primitive = runSdm("primitive cylinder --segments 4096 --height 4 -o " + shellQuote(mesh.string()));
  INFO(primitive.err);
  CHECK(primitive.exitCode == 2);
  CHECK_THAT(primitive.err, Catch::Contains("segments=4096"));
  CHECK_THAT(primitive.err, Catch::Contains("more than the 10,485,762 a primitive may have"));
  CHECK_FALSE(std::filesystem::exists(mesh));
}
