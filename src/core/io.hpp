#pragma once
// Files written so that a killed run never leaves a partial file looking complete: every write goes to a
// temporary sibling first and is renamed into place.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace plga {

/// Create `dir` (and parents) and prove it writable; a UserError names the directory and the reason.
void ensure_output_dir(const std::filesystem::path& dir);

/// Write `bytes` to `path` atomically (temporary file, then rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

/// Remove the temporaries of write_file_atomic (NAME.tmpPID) under `dir` whose process is gone: what a run
/// killed mid-write or stopped by a full disk left behind. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

/// Pretty JSON with a trailing newline, written atomically.
void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& value);

/// The whole file; a UserError names the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

/// Build facts recorded with every output: git revision, build type, source directory.
nlohmann::json build_info();

/// SHA-256 of a file's bytes: identifies the exact assets an output was made with.
std::string file_sha256(const std::filesystem::path& path);

/// Where assets/ lives: $PLGA_ASSETS if set, else the source tree's assets/.
std::filesystem::path assets_dir();

}  // namespace plga
