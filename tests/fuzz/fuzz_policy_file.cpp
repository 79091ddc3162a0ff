// libFuzzer target: policy files. A real file (an untrained network, saved once) is edited by the input:
// "H" + text replaces the JSON header line, anything else is a length to cut the file to and byte edits.
// A UserError is the expected outcome; any other exception, a crash or a sanitizer report is a defect.
#include <unistd.h>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "policy/policy.hpp"

namespace {

std::string saved_policy() {
  plga::policy::Dataset data;
  for (int i = 0; i < 2; ++i) data.add(std::vector<float>(36 * 72, 0.5f * float(i)), std::vector<float>(12, float(i)));
  plga::policy::TrainSettings settings;
  settings.epochs = 0;
  const std::string file = "/tmp/plga-fuzz-policy-seed-" + std::to_string(::getpid()) + ".bin";
  plga::policy::Policy::train(data, settings, 1).save(file);
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::remove(file.c_str());
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = saved_policy();
  static const std::size_t header_end = base.find('\n', base.find('\n') + 1) + 1;
  std::string bytes = base;
  if (size > 0 && data[0] == 'H') {
    bytes = base.substr(0, base.find('\n') + 1) + std::string(reinterpret_cast<const char*>(data) + 1, size - 1) +
            "\n" + base.substr(header_end);
  } else if (size >= 4) {
    std::uint32_t cut = 0;
    std::memcpy(&cut, data, 4);
    bytes.resize(std::min<std::size_t>(cut, bytes.size()));
    for (std::size_t i = 4; i + 3 <= size; i += 3) {  // (offset: 2 bytes, value: 1 byte)
      const std::size_t at = (std::size_t(data[i]) | std::size_t(data[i + 1]) << 8) % (bytes.size() + 1);
      if (at < bytes.size()) bytes[at] = static_cast<char>(data[i + 2]);
    }
  }
  static const std::string file = "/tmp/plga-fuzz-policy-" + std::to_string(::getpid()) + ".bin";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    (void)plga::policy::Policy::load(file);
  } catch (const plga::UserError&) {
  }
  return 0;
}
