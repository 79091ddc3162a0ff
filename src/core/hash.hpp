#pragma once
// Content hashes: SHA-256 (OpenSSL) for cache keys and checksums.
#include <string>
#include <string_view>

namespace plga {

/// SHA-256 of `bytes` as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace plga
