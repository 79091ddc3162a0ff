#pragma once
// The report as a document: a list of blocks, written once as Markdown and once as HTML (the HTML with its
// images inline, so report.html is one file to send).
#include <filesystem>
#include <string>
#include <vector>

namespace plga::results {

struct Block {
  enum Kind { heading, paragraph, table, image } kind = paragraph;
  int level = 2;
  std::string text;                            ///< heading, paragraph, image caption
  std::vector<std::vector<std::string>> rows;  ///< table: the first row is the header
  std::string file;                            ///< image, relative to the report's directory
};

std::string markdown(const std::vector<Block>& blocks);
/// `dir` is where the images' files are (read and embedded as base64).
std::string html(const std::vector<Block>& blocks, const std::filesystem::path& dir, const std::string& title);

}  // namespace plga::results
