// libFuzzer target: any bytes as a scenario file. A UserError (bad input, clearly refused) is the expected
// outcome; any other exception, a crash or a sanitizer report is a defect.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "config/catalog.hpp"
#include "config/scenario.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "/tmp/plga-fuzz-scenario-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    (void)plga::Scenario::load(file, plga::Catalog::standard());
  } catch (const plga::UserError&) {
  }
  return 0;
}
