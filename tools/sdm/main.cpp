// sdm: fit a triangle mesh onto a target surface, keeping its connectivity.
//
// Exit codes: 0 success, 2 bad input or arguments, 1 internal error, 3 some items of `sdm batch`
// failed. Logs and errors go to stderr; results (reports, tables) to stdout or to the files named
// by the options.
#include <iostream>

#include "commands.h"
#include "core/errors.h"
#include "core/version.h"
#include "io/atomic_file.h"

int main(int argc, char** argv) {
  CLI::App app{"sdm: Self-organizing Deformable Model - fit a mesh onto a target surface keeping its connectivity", "sdm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sdm ") + sdm::kSdmVersion);
  sdm::cli::addInfoCommand(app);
  sdm::cli::addConvertCommand(app);
  sdm::cli::addPrimitiveCommand(app);
  sdm::cli::addFitCommand(app);
  sdm::cli::addEvalCommand(app);
  sdm::cli::addAverageCommand(app);
  sdm::cli::addRenderCommand(app);
  sdm::cli::addDevicesCommand(app);
  sdm::cli::addBatchCommand(app);
  sdm::installInterruptCleanup();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const sdm::cli::CommandExit& e) {
    return e.code;
  } catch (const CLI::ParseError& e) {
    std::cerr << "sdm: " << e.what() << " (see sdm --help)\n";
    return 2;
  } catch (const sdm::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "sdm: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sdm: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
