#pragma once
// The report of a finished experiment: figures/*.png, report.md and a self-contained report.html (figures
// inlined), with the paper's numbers beside ours and a verdict per claim.
#include <filesystem>

namespace plga::results {

struct Aggregate;

/// Write OUT/figures/, OUT/report.md and OUT/report.html from `results`.
void write_report(const std::filesystem::path& out, const Aggregate& results);

}  // namespace plga::results
