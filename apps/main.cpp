// granary: simulate LiDAR rigs in grain warehouses, register them, score against truth.
// Exit codes: 0 success, 2 invalid input (one line on stderr), 1 a failed check or other failure.
#include <pcl/console/print.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <vector>

#include "command.hpp"
#include "granary/core/config_error.hpp"
#include "granary/registration/pipeline.hpp"
#include "granary/scenes/mesh_file.hpp"

int main(int argc, char** argv) {
  using namespace granary::apps;
  CLI::App app{"granary: multi-LiDAR extrinsic registration, simulated in grain warehouses and scored against truth"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("--verbose", verbose, "also print PCL's own console messages");
  const std::vector<Command> commands = {
      add_run_command(app),      add_register_command(app),  add_sweep_command(app),
      add_merge_command(app),    add_summarize_command(app), add_check_command(app),
      add_simulate_command(app), add_evaluate_command(app),  add_scene_command(app),
      add_photo_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "granary: " << e.what() << " (see granary --help)\n";
    return kExitInvalidInput;
  }

  // PCL prints its reasons beside granary's; the one line on stderr is granary's own.
  pcl::console::setVerbosityLevel(verbose ? pcl::console::L_INFO : pcl::console::L_ALWAYS);
  try {
    for (const Command& command : commands) {
      if (command.parser->parsed()) return command.run();
    }
  } catch (const granary::core::ConfigError& e) {
    std::cerr << "granary: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const granary::scenes::SceneFileError& e) {
    std::cerr << "granary: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const granary::registration::PipelineError& e) {
    std::cerr << "granary: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system refuses (too long, no permission): its name and the system's reason, not
    // the library's words around them.
    std::cerr << "granary: " << e.path1().string() << ": " << e.code().message() << "\n";
    return kExitInvalidInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "granary: error: out of memory (a size in the input may be larger than intended)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "granary: error: " << e.what() << "\n";
    return 1;
  }
  return kExitOk;
}
