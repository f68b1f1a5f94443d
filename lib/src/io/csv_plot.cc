// gaitcont plot: any CSV the tool writes, drawn with gnuplot (io/figures.h, RenderCsvPlot).
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/models.h"
#include "gnuplot_script.h"

namespace gaitcont {

namespace fs = std::filesystem;
using internal::GpText;

namespace {

// The unit of a column the tool writes, from its meaning: the figures of a gait, a model's
// parameters and section coordinates (rates in rad/s); empty when unknown.
std::string UnitOfColumn(const std::string& name) {
  static const std::pair<const char*, const char*> kKnown[] = {{"t", "s"},
                                                               {"speed", "m/s"},
                                                               {"period", "s"},
                                                               {"step_length", "m"},
                                                               {"duration", "s"},
                                                               {"specific_resistance", "-"},
                                                               {"max_multiplier_abs", "-"}};
  for (const auto& [n, u] : kKnown) {
    if (name == n) return u;
  }
  for (const ModelInfo& m : ListModels()) {
    if (name == std::string(m.monitor.name) + "_min") return std::string(m.monitor.unit);
    for (const auto& p : m.parameters) {
      if (p.name == name) return p.unit;
    }
    for (const auto& c : m.section_names) {
      if (c == name) return c.find("dot") != std::string::npos ? "rad/s" : "rad";
    }
  }
  if (name.rfind("theta", 0) == 0) return name.find("dot") != std::string::npos ? "rad/s" : "rad";
  return {};
}

// An axis label in enhanced text: the column's symbol and unit.
std::string AxisLabel(const std::string& name) {
  const std::string unit = UnitOfColumn(name);
  const std::string symbol = internal::SymbolText(name);
  return internal::GpString(unit.empty() || unit == "-"
                                ? symbol
                                : fmt::format("{} [{}]", symbol, internal::EnhancedLiteral(unit)));
}

}  // namespace

std::vector<std::string> RenderCsvPlot(const std::string& csv, const std::string& x,
                                       const std::vector<std::string>& ys, const std::string& out,
                                       const std::string& title, const FigureOptions& o) {
  std::istringstream in(ReadInputFile(csv, "", "the CSV file", kMaxCsvFileBytes));
  std::string header;
  std::getline(in, header);
  // The header's names as written, split at every comma (as gnuplot's `datafile separator`
  // counts columns); the rows' fields as CSV records.
  std::vector<std::string> cols;
  {
    std::stringstream hs(header);
    std::string c;
    while (std::getline(hs, c, ',')) cols.push_back(c);
  }
  if (header.empty() || cols.empty())
    throw std::invalid_argument(fmt::format("{}: the CSV file has no header", Printable(csv)));
  auto index = [&](const std::string& name, const char* opt) {
    const int i = internal::ColumnIndex(cols, name);
    if (i < 0) {
      std::string known;
      for (const auto& c : cols) known += (known.empty() ? "" : ", ") + c;
      // The file's bytes reach the terminal only with their control characters escaped.
      throw std::invalid_argument(fmt::format("{} '{}' is not a column of {}: columns are {}", opt,
                                              Printable(name), Printable(csv), Printable(known)));
    }
    return i + 1;
  };
  const int xi = index(x, "--x");
  CheckImagePath(out, "--out");
  const std::string ext = fs::path(out).extension().string();
  // A continuation CSV (continuation/branch_output.h): one curve per branch, labelled with its
  // label and period, and the continued parameter's name on the x axis for `value`.
  const int bi = internal::ColumnIndex(cols, "branch"), li = internal::ColumnIndex(cols, "label"),
            pi = internal::ColumnIndex(cols, "steps"), ni = internal::ColumnIndex(cols, "param");
  struct Branch {
    std::string id, label;
    int period = 1;
  };
  std::vector<Branch> branches;
  std::string x_name = x;
  long rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    ++rows;
    const auto f = internal::SplitCsvRecord(line);
    if (x == "value" && ni >= 0 && ni < static_cast<int>(f.size()) && x_name == x) x_name = f[ni];
    if (bi < 0 || bi >= static_cast<int>(f.size())) continue;
    if (std::none_of(branches.begin(), branches.end(),
                     [&](const Branch& b) { return b.id == f[bi]; })) {
      Branch b{f[bi], li >= 0 && li < static_cast<int>(f.size()) ? f[li] : f[bi], 1};
      if (pi >= 0 && pi < static_cast<int>(f.size())) b.period = std::atoi(f[pi].c_str());
      branches.push_back(std::move(b));
    }
  }
  if (rows == 0) {
    throw std::invalid_argument(fmt::format(
        "{}: the CSV file has no data rows (a header only): nothing to plot", Printable(csv)));
  }
  // Paths in the script are absolute, so that it re-runs from any directory.
  const std::string data = fs::absolute(csv).lexically_normal().string();
  const std::string image = fs::absolute(out).lexically_normal().string();
  const int si = internal::ColumnIndex(cols, "stable");
  std::string s =
      ext == ".svg"
          ? fmt::format("set terminal svg size {},{} dynamic enhanced background '#ffffff'\n",
                        o.width, o.height)
          : fmt::format("set terminal pngcairo size {},{} enhanced\n", o.width, o.height);
  s += fmt::format(
      "set output {}\nset datafile separator ','\nset datafile missing ''\nset grid\n"
      "set key below\nset title {}\nset xlabel {}\nset ylabel {}\nplot ",
      internal::GpFile(internal::TempImage(image)),
      si >= 0 ? internal::GpLines(GpText(title), GpText("(solid: stable, dashed: unstable)"))
              : GpText(title),
      AxisLabel(x_name), ys.size() == 1 ? AxisLabel(ys.front()) : GpText("value"));
  // One clause per y column and branch (all rows when the CSV has no branch column), stable
  // points solid and unstable dashed (NaN breaks the other style's line), a colour per curve.
  if (branches.empty()) branches.push_back({"", "", 1});
  std::string clauses;
  int colour = 0;
  for (const auto& y : ys) {
    const int yi = index(y, "--y");
    for (const Branch& b : branches) {
      ++colour;
      std::string name = y;
      // "R=0.3/period2@0.737...": the period says the rest.
      if (!b.id.empty() && branches.size() > 1)
        name += " " + b.label.substr(0, b.label.find("/period"));
      if (b.period > 1) name += fmt::format(" (period {})", b.period);
      const std::string keep = b.id.empty() ? "1" : fmt::format("strcol({})eq'{}'", bi + 1, b.id);
      auto clause = [&](const std::string& cond, const std::string& style, bool titled) {
        clauses +=
            fmt::format("{}{} using {}:(({}){}?${}:NaN) with lines lw 2 {} lc {} {}",
                        clauses.empty() ? "" : ", ", internal::GpFile(data), xi, keep, cond, yi,
                        style, colour, titled ? "title " + GpText(name) : std::string("notitle"));
      };
      if (si >= 0) {
        clause(fmt::format("&&${}==1", si + 1), "", true);
        clause(fmt::format("&&${}==0", si + 1), "dt 2", false);
      } else {
        clause("", "", true);
      }
    }
  }
  s += clauses + "\nunset output\n";
  const std::string gp = out + ".gp";
  WriteFileAtomically(gp, s);
  internal::RunGnuplotFor(o.gnuplot, gp, {image});
  return {out, gp};
}

}  // namespace gaitcont
