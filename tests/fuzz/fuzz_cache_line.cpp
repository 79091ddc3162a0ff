// libFuzzer target: a response-cache line. The bytes are tried as a whole line, and as the JSON payload of
// a line whose checksum is made to match (so the reader past the checksum is reached). nullopt for
// anything it cannot use, never an exception or a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/hash.hpp"
#include "lm/cache.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  (void)plga::lm::parse_cache_line(bytes, false);
  (void)plga::lm::parse_cache_line(bytes, true);
  if (!bytes.empty() && bytes.back() == '}') {
    const std::string line = bytes.substr(0, bytes.size() - 1) + ",\"sha256\":\"" + plga::sha256_hex(bytes) + "\"}";
    (void)plga::lm::parse_cache_line(line, false);
    (void)plga::lm::parse_cache_line(line, true);
  }
  return 0;
}
