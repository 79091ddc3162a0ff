// plga-bench: the command-line entry point. User errors end with one line on stderr and exit status 2.
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/error.hpp"

namespace {

constexpr const char* kUsage = R"(plga-bench: Preference-Conditioned Language-Guided Abstraction benchmark

usage:
  plga-bench render SCENARIO [--seed N] [--context NAME] [--features type:texture,...] --out DIR
      top-down RGB, segmentation, caption (feature set) and mask of one sampled scene
  plga-bench demos SCENARIO [--seed N] --out DIR
      oracle demonstrations executed in Bullet: demos.jsonl and contact_sheet.png
  plga-bench catalog --out DIR
      every object type and texture as the camera sees them (types.png, textures.png)
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "render") return plga::cli::render_command(rest);
    if (command == "demos") return plga::cli::demos_command(rest);
    if (command == "catalog") return plga::cli::catalog_command(rest);
    throw plga::UserError("unknown command '" + command + "'; commands: render, demos, catalog (see plga-bench --help)");
  } catch (const plga::UserError& e) {
    std::cerr << "plga-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "plga-bench: internal error: " << e.what() << "\n";
    return 1;
  }
}
