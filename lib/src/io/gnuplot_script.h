// Pieces of the gnuplot scripts the figures share (private to lib/src/io).
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/common/output_file.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/io/figures.h"

namespace gaitcont::internal {

namespace fs = std::filesystem;

inline std::string Path(const FigureOptions& o, const std::string& name) {
  return (fs::path(o.out_dir) / name).string();
}

// A gnuplot string literal holding `s` as it is: single-quoted, in which gnuplot knows no
// backslash escapes (nor backquote substitution), with each ' doubled. A control character
// (a newline would end the command and start another) becomes a blank. gnuplot 5.4 misreads
// a doubled quote right after the opening one ('''a'), so leading quotes are concatenated
// in front as "'" strings ("'".'a').
inline std::string GpString(std::string_view s) {
  std::string out;
  while (!s.empty() && s.front() == '\'') {
    out += "\"'\".";
    s.remove_prefix(1);
  }
  out += "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'')
      out += "''";
    else if (u < 0x20 || u == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

// A file name in a gnuplot script. A control character in it would change the name (or end
// the command): refused with std::invalid_argument.
inline std::string GpFile(const std::string& path) {
  for (char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      throw std::invalid_argument(
          fmt::format("'{}': a file name with a control character cannot be drawn by gnuplot",
                      Printable(path)));
    }
  }
  return GpString(path);
}

// Text that an enhanced-text terminal shows literally: a backslash before each of its
// markup characters (underscore and caret would set sub- and superscripts).
inline std::string EnhancedLiteral(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::string_view("\\_^{}@&~").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

// A gnuplot string literal of text shown as it is (titles, labels, legends).
inline std::string GpText(std::string_view s) { return GpString(EnhancedLiteral(s)); }

// Two lines of a title: gnuplot's string concatenation around a double-quoted newline.
inline std::string GpLines(const std::string& first_literal, const std::string& second_literal) {
  return first_literal + ".\"\\n\"." + second_literal;
}

// gnuplot writes the images under temporary names; they are renamed once it succeeded.
inline std::string TempImage(const std::string& image) {
  const fs::path p(image);
  return (p.parent_path() / (p.stem().string() + ".tmp" + p.extension().string())).string();
}

inline std::string Terminals(const FigureOptions& o, const std::string& stem,
                             const std::string& body, std::vector<std::string>* files) {
  std::string s;
  for (const char* ext : {"svg", "png"}) {
    const std::string image = Path(o, stem + "." + ext);
    s += std::string(ext) == "svg"
             ? fmt::format(
                   "set terminal svg size {},{} dynamic enhanced font 'Helvetica,12' background "
                   "'#ffffff'\n",
                   o.width, o.height)
             : fmt::format("set terminal pngcairo size {},{} enhanced font 'Helvetica,10'\n",
                           o.width, o.height);
    s += fmt::format("set output {}\n{}\nunset output\n", GpFile(TempImage(image)), body);
    files->push_back(image);
  }
  return s;
}

// Runs gnuplot on the script, then renames each image's temporary file (TempImage) to the
// image; on a failure or an interrupt the temporary files are removed and the error thrown.
void RunGnuplotFor(const std::string& gnuplot, const std::string& script,
                   const std::vector<std::string>& images);

// Runs the script; the temporary images become the images, or are removed when gnuplot
// failed or was interrupted.
inline void Finish(const FigureOptions& o, const std::string& stem, const std::string& script,
                   const std::vector<std::string>& images) {
  const std::string gp = Path(o, stem + ".gp");
  WriteFileAtomically(gp, script);
  RunGnuplotFor(o.gnuplot, gp, images);
}

}  // namespace gaitcont::internal
