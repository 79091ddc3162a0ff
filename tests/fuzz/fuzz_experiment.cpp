// libFuzzer target: any bytes as an experiment file (its scenarios are the repository's). A UserError is
// the expected outcome; any other exception, a crash or a sanitizer report is a defect.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "harness/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // in bench/, so that the seeds' relative scenario_dir resolves as for the committed experiments
  static const std::string file = std::string(PLGA_SOURCE_DIR) + "/bench/.fuzz-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    (void)plga::harness::load_experiment(file);
  } catch (const plga::UserError&) {
  }
  std::remove(file.c_str());
  return 0;
}
