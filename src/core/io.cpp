#include "core/io.hpp"

#include <dlfcn.h>
#include <signal.h>
#include <sys/utsname.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "plga_build_info.hpp"  // generated at build time: PLGA_GIT_REVISION

namespace plga {
namespace fs = std::filesystem;

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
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

std::string path_error(const fs::path& path, std::string_view what, const std::error_code& error,
                       std::string_view allowed) {
  std::string why = error.value() == ELOOP ? "too many levels of symbolic links (a symlink loop?)" : error.message();
  if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
  return std::string(what) + " '" + path.string() + "': " + why + "; allowed: " + std::string(allowed);
}

fs::file_status path_status(const fs::path& path, std::string_view what, std::string_view allowed) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  // not_found comes with its error code (ENOENT, ENOTDIR): nothing is there, which the caller judges
  if (ec && status.type() != fs::file_type::not_found) throw UserError(path_error(path, what, ec, allowed));
  return status;
}

bool path_exists(const fs::path& path, std::string_view what, std::string_view allowed) {
  return fs::exists(path_status(path, what, allowed));
}

void ensure_output_dir(const fs::path& dir) {
  // a symlink loop, or a parent it may not search: one line naming the path
  (void)path_status(dir, "output directory", "a directory, or a path where one can be made");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError("output directory '" + dir.string() + "' cannot be created: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw UserError("output path '" + dir.string() + "' exists and is not a directory");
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

std::string read_text_file(const fs::path& path, std::string_view what, std::uintmax_t max_bytes) {
  const std::string name = std::string(what) + " '" + path.string() + "'";
  const fs::file_status status = path_status(path, what, "a regular file");
  if (!fs::exists(status)) throw UserError(name + " cannot be read: no such file");
  if (fs::is_directory(status)) throw UserError(name + " is a directory; give a file");
  if (!fs::is_regular_file(status))
    throw UserError(name + " is not a regular file (a device, FIFO or socket); give a file");
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw UserError(name + " is " + std::to_string(size) + " bytes; at most " + std::to_string(max_bytes) +
                    " are allowed");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(name + " cannot be read: " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(ec ? 0 : size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != bytes.size())
    throw UserError(name + " could not be read whole");
  if (in.peek() != std::char_traits<char>::eof()) throw UserError(name + " changed while it was read");
  return bytes;
}

std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  return len;
}

std::size_t first_invalid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8_sequence_length(text, i);
    if (len == 0) return i;
    i += len;
  }
  return std::string_view::npos;
}

std::string line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  return std::to_string(line) + ":" + std::to_string(offset - start + 1);
}

nlohmann::json build_info() {
  return {{"git_revision", PLGA_GIT_REVISION}, {"build_type", PLGA_BUILD_TYPE}, {"version", PLGA_VERSION}};
}

std::string host_name() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

std::string cpu_family() {
  utsname u{};
  ::uname(&u);
  std::string family = u.machine;
#if defined(__x86_64__)
  __builtin_cpu_init();
  family += __builtin_cpu_supports("avx512f") ? "-avx512" : __builtin_cpu_supports("avx2") ? "-avx2" : "-sse";
#endif
  return family;
}

std::string file_sha256(const fs::path& path) { return sha256_hex(read_text_file(path, "file")); }

namespace {
// The directory of the binary or shared object this code was linked into (the CLI, a test, the Python module).
fs::path code_dir() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&code_dir), &info) == 0 || !info.dli_fname) return {};
  // a shared object's path is absolute; for the executable itself glibc gives argv[0], which may be a bare
  // name found on PATH or relative to a directory left since: the kernel's link is the truth there
  const fs::path named = info.dli_fname;
  std::error_code ec;
  const fs::path file = fs::canonical(named.is_absolute() ? named : fs::path("/proc/self/exe"), ec);
  return ec ? fs::path() : file.parent_path();
}

bool holds_share(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "assets" / "catalog.yaml", ec);
}
}  // namespace

fs::path share_dir() {
  static const fs::path found = [] {
    // <prefix>/bin/plga-bench, <prefix>/lib/python3/dist-packages/plga_bench/_core.so and the build tree's
    // binaries (beside build/share) are at most five levels below <prefix>/share
    fs::path dir = code_dir();
    for (int up = 0; up <= 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
      if (holds_share(dir / "share" / "plga-bench")) return dir / "share" / "plga-bench";
      if (dir == dir.parent_path()) break;
    }
    // a program that links the installed libraries lives anywhere: the installed share directory
    if (holds_share(PLGA_INSTALL_DATADIR)) return fs::path(PLGA_INSTALL_DATADIR);
    return fs::path();
  }();
  if (found.empty())
    throw UserError("plga-bench's data files (share/plga-bench/assets/catalog.yaml) are neither beside this binary (" +
                    code_dir().string() + " or a directory above it) nor in " + PLGA_INSTALL_DATADIR +
                    ": set PLGA_ASSETS, PLGA_SCENARIOS and PLGA_DATA");
  return found;
}

namespace {
fs::path from_env_or_share(const char* variable, const char* name) {
  if (const char* env = std::getenv(variable); env && *env) return env;
  return share_dir() / name;
}
}  // namespace

fs::path assets_dir() { return from_env_or_share("PLGA_ASSETS", "assets"); }
fs::path scenarios_dir() { return from_env_or_share("PLGA_SCENARIOS", "scenarios"); }
fs::path data_dir() { return from_env_or_share("PLGA_DATA", "data"); }

}  // namespace plga
