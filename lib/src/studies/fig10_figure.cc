#include "gaitcont/studies/fig10_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/models.h"
#include "gnuplot_script.h"

namespace gaitcont {

namespace {

using internal::EnhancedLiteral;
using internal::Finish;
using internal::GpLines;
using internal::GpString;
using internal::Path;
using internal::Terminals;

using internal::SplitCsvRecord;

double ToDouble(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}: '{}' is not a finite number", where, text));
  }
  return v;
}

// The events marked on the panels: kind, legend text, gnuplot point type.
struct EventStyle {
  const char* kind;
  const char* legend;
  int point_type;
};
constexpr std::array<EventStyle, 7> kEventStyles = {{
    {"fold", "fold", 7},
    {"period_doubling", "period doubling", 5},
    {"neimark_sacker", "Neimark-Sacker", 9},
    {"singularity", "controller singularity", 2},
    {"fall", "fall", 3},
    {"no_heel_strike", "no heel strike", 6},
    {"grazing", "grazing", 13},
}};

// A torso_biped parameter in the paper's notation (gnuplot enhanced text).
std::string Symbol(const std::string& parameter) {
  if (parameter == "psi") return "{/Symbol y}";
  if (parameter == "phi") return "{/Symbol f}";
  if (parameter == "gamma") return "{/Symbol g}";
  return parameter;  // l_T, m_T: the underscore sets the subscript, as in the paper
}

// Axis label of a torso_biped parameter, with its unit.
std::string AxisLabel(const std::string& parameter) {
  std::string unit, description;
  for (const auto& p : FindModel("torso_biped").parameters) {
    if (p.name == parameter) {
      unit = p.unit;
      description = p.description;
    }
  }
  if (parameter == "l_T") description = "torso length";
  if (parameter == "m_T") description = "torso mass";
  if (parameter == "psi") description = "torso offset angle";
  const std::string name =
      (description.empty() ? "" : EnhancedLiteral(description) + " ") + Symbol(parameter);
  return unit.empty() || unit == "-" ? name : fmt::format("{} [{}]", name, unit);
}

std::string RadiusLegend(const std::string& label) {
  // "R=0.2" -> "R = 0.2 m"; other labels as they are.
  if (label.rfind("R=", 0) == 0 && label.find('/') == std::string::npos) {
    return fmt::format("R = {} m", label.substr(2));
  }
  return EnhancedLiteral(label);
}

// The data file of a panel and the gnuplot plot command drawing it.
struct PanelScript {
  std::string data;
  std::string plot;
};

PanelScript BuildPanel(const Fig10PanelData& panel, const std::string& dat_path) {
  PanelScript out;
  out.data = fmt::format(
      "# Fig. 10 panel: speed [m/s] against {}; one block per curve and style, then "
      "one per event kind\n",
      panel.parameter);
  int index = 0;
  std::vector<std::string> clauses;
  const std::string file = internal::GpFile(dat_path);
  for (std::size_t k = 0; k < panel.curves.size(); ++k) {
    const Fig10Curve& c = panel.curves[k];
    // Runs of equal stability; an event row joins the run before it to the run after it, a
    // change without one gives the connecting segment to the new run.
    std::array<std::string, 2> blocks;  // [0] unstable, [1] stable
    int style = -1;
    const Fig10Curve::Point* last = nullptr;
    for (const auto& p : c.points) {
      const std::string row = fmt::format("{:.17g} {:.17g}\n", p.value, p.speed);
      if (p.stable < 0) {
        if (style >= 0) blocks[style] += row;
        last = &p;
        continue;
      }
      if (p.stable != style) {
        if (style >= 0) blocks[style] += "\n";
        style = p.stable;
        if (last != nullptr)
          blocks[style] += fmt::format("{:.17g} {:.17g}\n", last->value, last->speed);
      }
      blocks[style] += row;
      last = &p;
    }
    const int lt = static_cast<int>(k % 8) + 1;
    for (int s : {1, 0}) {
      if (blocks[s].empty()) continue;
      out.data += fmt::format("# {} {}\n{}\n\n", c.label, s ? "stable" : "unstable", blocks[s]);
      clauses.push_back(
          fmt::format("{} index {} with lines lw 2 lt {} dt {} {}", file, index++, lt, s ? 1 : 2,
                      s ? "title " + GpString(RadiusLegend(c.label)) : std::string("notitle")));
    }
  }
  clauses.push_back("NaN with lines lw 2 dt 2 lc rgb '#777777' title 'unstable (dashed)'");
  // The events drawn: the known kinds in their styles, then any other a model names (its own
  // failure kinds), each in a style of its own.
  std::vector<EventStyle> styles(kEventStyles.begin(), kEventStyles.end());
  std::vector<std::string> other_kinds;
  for (const auto& c : panel.curves) {
    for (const auto& p : c.points) {
      if (p.event.empty() || p.event == "end") continue;
      const bool known = std::any_of(styles.begin(), styles.end(),
                                     [&](const EventStyle& st) { return p.event == st.kind; });
      if (!known && std::find(other_kinds.begin(), other_kinds.end(), p.event) == other_kinds.end())
        other_kinds.push_back(p.event);
    }
  }
  for (std::size_t i = 0; i < other_kinds.size(); ++i) {
    styles.push_back({other_kinds[i].c_str(), other_kinds[i].c_str(), 10 + static_cast<int>(i)});
  }
  for (const auto& e : styles) {
    std::string block;
    for (const auto& c : panel.curves) {
      for (const auto& p : c.points) {
        if (p.event == e.kind) block += fmt::format("{:.17g} {:.17g}\n", p.value, p.speed);
      }
    }
    if (block.empty()) continue;
    out.data += fmt::format("# event {}\n{}\n\n", e.kind, block);
    clauses.push_back(fmt::format("{} index {} with points pt {} ps 1.4 lc rgb '#000000' title {}",
                                  file, index++, e.point_type, GpString(e.legend)));
  }
  out.plot = "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i)
    out.plot += (i ? ", \\\n     " : "") + clauses[i];
  out.plot += "\n";
  return out;
}

std::string PanelSettings(const Fig10PanelData& panel) {
  return fmt::format(
      "set title {}\nset xlabel {}\nset ylabel 'walking speed v [m/s]'\n"
      "set grid\nset key below horizontal maxcols 3 font ',9' spacing 1.1\n"
      // Room for four rows of legend below every panel (gnuplot's own margin lets a
      // four-row legend run into the x label in a multiplot).
      "set bmargin 8\nset autoscale\n"
      "set offsets 0, 0, graph 0.05, graph 0.05\n",
      GpString("walking speed against " + Symbol(panel.parameter)),
      GpString(AxisLabel(panel.parameter)));
}

constexpr const char* kCaption = "Table I parameters, tan({/Symbol f}) = 0.01";

}  // namespace

Fig10PanelData ReadFig10Csv(const std::string& csv_path) {
  std::istringstream in(ReadInputFile(csv_path, "", "the study CSV", kMaxCsvFileBytes));
  std::string line;
  if (!std::getline(in, line))
    throw std::invalid_argument(fmt::format("{}: the file is empty", csv_path));
  const std::vector<std::string> header = SplitCsvRecord(line);
  auto column = [&](const char* name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::invalid_argument(fmt::format(
        "{}: no column '{}' (not a `gaitcont study fig10` or `continue` CSV)", csv_path, name));
  };
  const std::size_t c_label = column("label"), c_param = column("param"), c_value = column("value"),
                    c_event = column("event"), c_speed = column("speed"),
                    c_stable = column("stable");
  Fig10PanelData panel;
  std::map<std::string, std::size_t> curve_of;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvRecord(line);
    if (f.size() != header.size()) {
      throw std::invalid_argument(fmt::format("{}:{}: {} fields, the header has {}", csv_path,
                                              line_no, f.size(), header.size()));
    }
    if (panel.parameter.empty()) {
      // The parameter names the panel's files (fig10_<param>.*) and its axis: a name only.
      const std::string& p = f[c_param];
      if (p.empty() ||
          p.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
              std::string::npos) {
        throw std::invalid_argument(
            fmt::format("{}:{}: param '{}' is not a parameter name (letters, digits, _)", csv_path,
                        line_no, Printable(p)));
      }
      panel.parameter = p;
    }
    if (f[c_param] != panel.parameter) {
      throw std::invalid_argument(
          fmt::format("{}:{}: parameter '{}' after '{}': one parameter per panel", csv_path,
                      line_no, f[c_param], panel.parameter));
    }
    const std::string where = fmt::format("{}:{}", csv_path, line_no);
    if (f[c_value].empty() || f[c_speed].empty()) continue;  // an end without a gait
    Fig10Curve::Point p;
    p.value = ToDouble(f[c_value], where + " value");
    p.speed = ToDouble(f[c_speed], where + " speed");
    p.event = f[c_event];
    p.stable = p.event.empty() ? (f[c_stable] == "1" ? 1 : 0) : -1;
    auto [it, added] = curve_of.try_emplace(f[c_label], panel.curves.size());
    if (added) panel.curves.push_back({f[c_label], {}});
    panel.curves[it->second].points.push_back(std::move(p));
  }
  if (panel.curves.empty())
    throw std::invalid_argument(fmt::format("{}: no gaits to draw", csv_path));
  return panel;
}

std::vector<std::string> RenderFig10(const std::vector<std::string>& csv_paths,
                                     const FigureOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("figure options: " + why);
  if (csv_paths.empty()) throw std::invalid_argument("fig10: no study CSV given");
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec)
    throw std::invalid_argument(
        fmt::format("--out: cannot create '{}' ({})", o.out_dir, ec.message()));

  std::vector<std::string> files;
  std::string combined;
  for (const auto& csv : csv_paths) {
    const Fig10PanelData panel = ReadFig10Csv(csv);
    const std::string stem = "fig10_" + panel.parameter;
    const std::string dat = Path(o, stem + ".dat");
    const PanelScript ps = BuildPanel(panel, dat);
    WriteFileAtomically(dat, ps.data);
    files.push_back(dat);
    const std::string body = PanelSettings(panel) + ps.plot;
    std::vector<std::string> images;
    const std::string script =
        Terminals(o, stem,
                  fmt::format("set label 99 {} at screen 0.01, screen 0.02 font ',8'\n{}",
                              GpString(kCaption), body),
                  &images);
    Finish(o, stem, script, images);
    files.push_back(Path(o, stem + ".gp"));
    files.insert(files.end(), images.begin(), images.end());
    combined += body;
  }
  // The panels side by side (1x3, text 1.5 times larger so that it stays legible at a page's
  // width) or one above the other (3x1).
  FigureOptions wide = o;
  const bool stacked = o.layout == "3x1";
  const int n = static_cast<int>(csv_paths.size());
  if (stacked) {
    wide.height = std::min(8000, o.height * n);
  } else {
    wide.width = std::min(8000, o.width * n);
    wide.font_scale = 1.5 * o.font_scale;
  }
  std::vector<std::string> images;
  const std::string script = Terminals(
      wide, "fig10",
      fmt::format(
          "set multiplot layout {},{} title {} font ',{:.3g}'\n{}unset multiplot\n",
          stacked ? n : 1, stacked ? 1 : n,
          GpLines(GpString("Fig. 10: walking speed of the UVPDW walker"),
                  GpString(fmt::format("{}; stable gaits solid, unstable dashed", kCaption))),
          11 * wide.font_scale, combined),
      &images);
  Finish(wide, "fig10", script, images);
  files.push_back(Path(o, "fig10.gp"));
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

}  // namespace gaitcont
