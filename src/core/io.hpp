#pragma once
// Files written so that a killed run never leaves a partial file looking complete: every write goes to a
// temporary sibling first and is renamed into place.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>

namespace plga {

/// The one line for a path the file system cannot resolve: "WHAT 'PATH': too many levels of symbolic links (a
/// symlink loop?); allowed: ALLOWED" for ELOOP, the error's own words for any other (permission denied, file
/// name too long).
std::string path_error(const std::filesystem::path& path, std::string_view what, const std::error_code& error,
                       std::string_view allowed);

/// What is at `path`, symlinks followed: file_type::not_found when nothing is (or a component is no
/// directory). A symlink loop or another error of the file system is a UserError with path_error's line.
std::filesystem::file_status path_status(const std::filesystem::path& path, std::string_view what,
                                         std::string_view allowed);

/// Whether anything is at `path`, with path_status's errors.
bool path_exists(const std::filesystem::path& path, std::string_view what, std::string_view allowed);

/// Create `dir` (and parents) and prove it writable; a UserError names the directory and the reason.
void ensure_output_dir(const std::filesystem::path& dir);

/// Write `bytes` to `path` atomically (temporary file, then rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

/// Remove the temporaries of write_file_atomic (NAME.tmpPID) under `dir` whose process is gone: what a run
/// killed mid-write or stopped by a full disk left behind. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

/// Pretty JSON with a trailing newline, written atomically.
void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& value);

/// What read_text_file reads at most unless told: far above any file plga writes or is given.
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(1) << 30;

/// The whole of a regular file of at most `max_bytes`; a UserError names the file when it cannot be read,
/// is not a regular file (a directory, a FIFO, a device such as /dev/zero) or is larger.
std::string read_text_file(const std::filesystem::path& path, std::string_view what,
                           std::uintmax_t max_bytes = kMaxFileBytes);

/// The length of the well-formed UTF-8 sequence at text[i], 0 if there is none (overlong forms, surrogates
/// and values past U+10FFFF are not UTF-8, as nlohmann's dump rejects them too).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

/// The offset of the first byte of `text` that is not well-formed UTF-8, npos when all of it is.
std::size_t first_invalid_utf8(std::string_view text);

/// 1-based line and column of byte `offset` in `text`, as "L:C".
std::string line_column(std::string_view text, std::size_t offset);

/// Build facts recorded with every output: git revision, build type, version.
nlohmann::json build_info();

/// The CPU family trained results depend on: the architecture and its widest vector unit ("x86_64-avx2").
/// libtorch's oneDNN picks its convolution kernels by it, so weights, and success rates, differ between
/// families (the physics and the renders do not).
std::string cpu_family();

/// This machine's host name ("unknown" when it has none), as records and lock files name it.
std::string host_name();

/// SHA-256 of a file's bytes: identifies the exact assets an output was made with.
std::string file_sha256(const std::filesystem::path& path);

/// The directory that holds assets/, scenarios/, bench/ and data/: share/plga-bench beside the running binary
/// (installed: <prefix>/share/plga-bench; the build tree: build/share/plga-bench, links into the sources), else
/// the installed one. Throws a UserError naming where it looked.
std::filesystem::path share_dir();

/// $PLGA_ASSETS, $PLGA_SCENARIOS, $PLGA_DATA when set, else that directory under share_dir().
std::filesystem::path assets_dir();
std::filesystem::path scenarios_dir();
std::filesystem::path data_dir();

}  // namespace plga
