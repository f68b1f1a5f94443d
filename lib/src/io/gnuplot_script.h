// Pieces of the gnuplot scripts the figures share (private to lib/src/io).
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "gaitcont/io/figures.h"
#include "gaitcont/io/output_file.h"

namespace gaitcont::internal {

namespace fs = std::filesystem;

inline std::string Path(const FigureOptions& o, const std::string& name) {
  return (fs::path(o.out_dir) / name).string();
}

// gnuplot writes the images under temporary names; they are renamed once it succeeded.
inline std::string Terminals(const FigureOptions& o, const std::string& stem, const std::string& body,
                      std::vector<std::string>* files) {
  std::string s;
  for (const char* ext : {"svg", "png"}) {
    const std::string tmp = Path(o, stem + ".tmp." + ext);
    s += std::string(ext) == "svg"
             ? fmt::format("set terminal svg size {},{} dynamic enhanced font 'Helvetica,12' background '#ffffff'\n",
                           o.width, o.height)
             : fmt::format("set terminal pngcairo size {},{} enhanced font 'Helvetica,10'\n", o.width, o.height);
    s += fmt::format("set output '{}'\n{}\nunset output\n", tmp, body);
    files->push_back(Path(o, stem + "." + ext));
  }
  return s;
}

inline void Finish(const FigureOptions& o, const std::string& stem, const std::string& script,
            const std::vector<std::string>& images) {
  const std::string gp = Path(o, stem + ".gp");
  WriteFileAtomically(gp, script);
  RunGnuplot(o.gnuplot, gp);
  for (const auto& img : images) {
    const fs::path p(img);
    const fs::path tmp = p.parent_path() / (p.stem().string() + ".tmp" + p.extension().string());
    fs::rename(tmp, p);
  }
}

// Text for a double-quoted gnuplot string in enhanced mode: underscores literal.
inline std::string Quote(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"') out += "\\\"";
    else if (c == '_') out += "\\\\_";
    else out += c;
  }
  return out;
}

}  // namespace gaitcont::internal
