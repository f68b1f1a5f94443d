// The orbit diagram's CSV and figure (io/analysis_output.h).
#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "gaitcont/common/output_file.h"
#include "gaitcont/io/analysis_output.h"
#include "gaitcont/io/figures.h"
#include "gnuplot_script.h"

namespace gaitcont {

std::string OrbitDiagramCsv(const ReturnMap& map, const OrbitDiagram& d) {
  std::string s = d.parameter + ",k,ok,period";
  for (const std::string& n : map.section_names()) s += "," + n;
  s += "\n";
  const std::size_t dims = map.section_names().size();
  for (const OrbitColumn& c : d.columns) {
    if (!c.ok) {
      s += fmt::format("{:.17g},,0,", c.value);
      for (std::size_t i = 0; i < dims; ++i) s += ",";
      s += "\n";
      continue;
    }
    for (std::size_t k = 0; k < c.states.size(); ++k) {
      s += fmt::format("{:.17g},{},1,{}", c.value, k, c.period);
      for (int i = 0; i < c.states[k].size(); ++i) s += fmt::format(",{:.17g}", c.states[k][i]);
      s += "\n";
    }
  }
  return s;
}

std::vector<std::string> RenderOrbitDiagram(const std::string& csv, const std::string& parameter,
                                            const std::string& coordinate, int column,
                                            const std::string& out, const std::string& title,
                                            const FigureOptions& o) {
  CheckImagePath(out, "--figure");
  const std::string ext = std::filesystem::path(out).extension().string();
  std::string s =
      ext == ".svg" ? fmt::format(
                          "set terminal svg size {},{} dynamic enhanced background "
                          "'#ffffff'\n",
                          o.width, o.height)
                    : fmt::format("set terminal pngcairo size {},{} enhanced\n", o.width, o.height);
  // Columns of OrbitDiagramCsv: the parameter, k, ok, period, then the section coordinates.
  s += fmt::format(
      "set output {}\nset datafile separator ','\nset datafile missing ''\nset grid\n"
      "set key off\nset title {}\nset xlabel {}\nset ylabel {}\n"
      "plot {} every ::1 using 1:($3==1?${}:NaN) with points pt 7 ps 0.25 lc rgb '#1f3a93'\n"
      "unset output\n",
      internal::GpFile(internal::TempImage(out)), internal::GpText(title),
      internal::GpText(parameter), internal::GpText(coordinate), internal::GpFile(csv), column);
  const std::string gp = out + ".gp";
  WriteFileAtomically(gp, s);
  internal::RunGnuplotFor(o.gnuplot, gp, {out});
  return {out, gp};
}

}  // namespace gaitcont
