#include "core/io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <signal.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "plga_build_info.hpp"  // generated at build time: PLGA_GIT_REVISION

namespace plga {
namespace fs = std::filesystem;

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 == name.size() || name.size() - at - 4 > 10) continue;
    const std::string digits = name.substr(at + 4);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code gone;
      removed += fs::remove(it->path(), gone) ? 1 : 0;
    }
  }
  return removed;
}

void ensure_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError("output directory '" + dir.string() + "' cannot be created: " + ec.message());
  if (!fs::is_directory(dir)) throw UserError("output path '" + dir.string() + "' exists and is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UserError("output directory '" + dir.string() + "' is not writable: " + std::strerror(errno));
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw UserError("cannot write '" + tmp.string() + "': " + std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw UserError("writing '" + tmp.string() + "' failed: " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw UserError("cannot move '" + tmp.string() + "' into place as '" + path.string() + "'");
  }
}

void write_json_atomic(const fs::path& path, const nlohmann::json& value) {
  write_file_atomic(path, value.dump(2) + "\n");
}

std::string read_text_file(const fs::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(std::string(what) + " '" + path.string() + "' cannot be read: " + std::strerror(errno));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json build_info() {
  return {{"git_revision", PLGA_GIT_REVISION}, {"build_type", PLGA_BUILD_TYPE}, {"version", PLGA_VERSION}};
}

std::string file_sha256(const fs::path& path) { return sha256_hex(read_text_file(path, "file")); }

fs::path assets_dir() {
  if (const char* env = std::getenv("PLGA_ASSETS"); env && *env) return env;
  return fs::path(PLGA_SOURCE_DIR) / "assets";
}

}  // namespace plga
