#include "results/document.hpp"

#include <sstream>

#include "core/io.hpp"

namespace plga::results {
namespace fs = std::filesystem;

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += table[(v >> k) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace

std::string markdown(const std::vector<Block>& blocks) {
  std::ostringstream md;
  for (const Block& b : blocks) {
    if (b.kind == Block::heading) md << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n\n";
    if (b.kind == Block::paragraph) md << b.text << "\n\n";
    if (b.kind == Block::image) md << "![" << b.text << "](" << b.file << ")\n\n";
    if (b.kind == Block::table) {
      for (std::size_t r = 0; r < b.rows.size(); ++r) {
        md << "|";
        for (const auto& c : b.rows[r]) md << " " << c << " |";
        md << "\n";
        if (r == 0) {
          md << "|";
          for (std::size_t k = 0; k < b.rows[0].size(); ++k) md << "---|";
          md << "\n";
        }
      }
      md << "\n";
    }
  }
  return md.str();
}

std::string html(const std::vector<Block>& blocks, const fs::path& dir, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title) << "</title>\n<style>"
    << "body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;color:#222}"
    << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    << "th{background:#f3f3f3}img{max-width:100%}code{background:#f3f3f3;padding:0 3px}</style></head><body>\n";
  for (const Block& b : blocks) {
    if (b.kind == Block::heading) h << "<h" << b.level << ">" << html_escape(b.text) << "</h" << b.level << ">\n";
    if (b.kind == Block::paragraph) h << "<p>" << html_escape(b.text) << "</p>\n";
    if (b.kind == Block::image)
      h << "<figure><img alt=\"" << html_escape(b.text) << "\" src=\"data:image/png;base64,"
        << base64(read_text_file(dir / b.file, "figure")) << "\"><figcaption>" << html_escape(b.text)
        << "</figcaption></figure>\n";
    if (b.kind == Block::table) {
      h << "<table>\n";
      for (std::size_t r = 0; r < b.rows.size(); ++r) {
        h << "<tr>";
        for (const auto& c : b.rows[r]) h << (r ? "<td>" : "<th>") << html_escape(c) << (r ? "</td>" : "</th>");
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace plga::results
