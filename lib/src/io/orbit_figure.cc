// The orbit diagram's CSV and figure (io/analysis_output.h).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "csv_record.h"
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

namespace {

// What the figure needs of OrbitDiagramCsv's rows: the grid's extent and whether any value
// kept a walk (a row with ok = 1).
struct CsvExtent {
  double lo = INFINITY, hi = -INFINITY;
  bool any_kept = false;
};

CsvExtent ReadExtent(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(fmt::format("orbit figure: cannot read '{}'", csv));
  CsvExtent e;
  std::string line;
  std::getline(in, line);
  const int ok = internal::ColumnIndex(internal::SplitCsvRecord(line), "ok");
  while (std::getline(in, line)) {
    const std::vector<std::string> f = internal::SplitCsvRecord(line);
    const double v = std::strtod(f[0].c_str(), nullptr);
    if (std::isfinite(v)) {
      e.lo = std::min(e.lo, v);
      e.hi = std::max(e.hi, v);
    }
    if (ok >= 0 && static_cast<std::size_t>(ok) < f.size() && f[ok] == "1") e.any_kept = true;
  }
  return e;
}

}  // namespace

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
      "set key off\nset title {}\nset xlabel {}\nset ylabel {}\n",
      internal::GpFile(internal::TempImage(out)), internal::GpText(title),
      internal::GpText(parameter), internal::GpText(coordinate));
  // The grid's extent, also where the walker fell (a single value: gnuplot widens it).
  const CsvExtent e = ReadExtent(csv);
  if (e.lo < e.hi) s += fmt::format("set xrange [{:.17g}:{:.17g}]\n", e.lo, e.hi);
  if (e.any_kept) {
    s += fmt::format(
        "plot {} every ::1 using 1:($3==1?${}:NaN) with points pt 7 ps 0.25 lc rgb '#1f3a93'\n",
        internal::GpFile(csv), column);
  } else {
    // No point to draw, so no range for gnuplot to scale to ("x range is invalid"): an empty
    // frame with fixed ranges saying so, as the scan's figures draw an all-failed grid.
    if (!(e.lo < e.hi)) {
      const double x = std::isfinite(e.lo) ? e.lo : 0.0;
      const double w = std::max(1e-3, 1e-3 * std::abs(x));
      s += fmt::format("set xrange [{:.17g}:{:.17g}]\n", x - w, x + w);
    }
    s += fmt::format(
        "set yrange [-1:1]\nset format y ''\nset label 1 {} at graph 0.5, graph 0.5 center\n"
        "plot NaN notitle\n",
        internal::GpString("no value kept a walk: the walk failed at every value"));
  }
  s += "unset output\n";
  const std::string gp = out + ".gp";
  WriteFileAtomically(gp, s);
  internal::RunGnuplotFor(o.gnuplot, gp, {out});
  return {out, gp};
}

}  // namespace gaitcont
