#include "gaitcont/io/curve_figure.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "gaitcont/common/output_file.h"
#include "gnuplot_script.h"

namespace gaitcont {

namespace {

std::string UnitOf(const ReturnMap& map, const std::string& name) {
  for (const auto& p : map.parameter_info()) {
    if (p.name == name) return p.unit == "-" ? std::string() : p.unit;
  }
  return {};
}

std::string Label(const ReturnMap& map, const std::string& name) {
  const std::string u = UnitOf(map, name);
  const std::string s = internal::SymbolText(name);
  return internal::GpString(u.empty() ? s
                                      : fmt::format("{} [{}]", s, internal::EnhancedLiteral(u)));
}

std::string KindText(CurveKind kind) {
  switch (kind) {
    case CurveKind::kFold:
      return "fold";
    case CurveKind::kPeriodDoubling:
      return "period-doubling";
    case CurveKind::kNeimarkSacker:
      return "Neimark-Sacker";
  }
  return "bifurcation";
}

}  // namespace

std::vector<std::string> RenderCurveFigure(const CurveSummary& curve, const ReturnMap& map,
                                           const FigureOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("figure options: " + why);
  if (curve.points.empty()) throw std::invalid_argument("curve figure: the curve has no points");
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    throw std::invalid_argument(
        fmt::format("--figures: cannot create '{}' ({})", o.out_dir, ec.message()));
  }
  const std::string stem =
      fmt::format("curve_{}_{}_{}", ToString(curve.kind), curve.parameter, curve.parameter2);
  // Block 0: the curve (p1 p2 speed); block 1: its codimension-two points (p1 p2 speed).
  std::string data = fmt::format("# {} {} speed\n", curve.parameter, curve.parameter2);
  std::string labels;
  for (const CurvePoint& p : curve.points) {
    data += fmt::format("{:.12g} {:.12g} {:.12g}\n", p.p1, p.p2, p.figures.speed);
  }
  data += "\n\n";
  bool have_labels = false;
  for (const CurvePoint& p : curve.points) {
    if (p.label.empty()) continue;
    have_labels = true;
    data += fmt::format("{:.12g} {:.12g} {:.12g}\n", p.p1, p.p2, p.figures.speed);
    labels += fmt::format("set label {} at first {:.12g}, first {:.12g} offset 1,0.5\n",
                          internal::GpText(p.label), p.p1, p.p2);
  }
  if (!have_labels) data += "NaN NaN NaN\n";
  const std::string dat = internal::Path(o, stem + ".dat");
  WriteFileAtomically(dat, data);
  const std::string title = internal::GpLines(
      internal::GpText(fmt::format("{} curve of {}", KindText(curve.kind), map.model_name())),
      internal::GpString(
          fmt::format("{{/*0.8 {} points; {}}}", curve.points.size(),
                      internal::EnhancedLiteral(std::string(ToString(curve.termination))))));
  std::string body =
      fmt::format("set multiplot layout 1,2 title {}\nset grid\nset key below\n", title);
  body += fmt::format("set xlabel {}\nset ylabel {}\n{}", Label(map, curve.parameter),
                      Label(map, curve.parameter2), labels);
  body += fmt::format(
      "plot {0} index 0 using 1:2 with lines lw 2 lc rgb '#7b3294' title {1}, "
      "{0} index 1 using 1:2 with points pt 7 ps 1.2 lc rgb 'black' title 'codimension-two "
      "points'\n",
      internal::GpFile(dat), internal::GpText(KindText(curve.kind) + " curve"));
  body += "unset label\n";
  body += fmt::format("set xlabel {}\nset ylabel 'walking speed v [m/s]'\n",
                      Label(map, curve.parameter2));
  body += fmt::format("plot {} index 0 using 2:3 with lines lw 2 lc rgb '#7b3294' title {}\n",
                      internal::GpFile(dat), internal::GpText("speed along the curve"));
  body += "unset multiplot\n";
  FigureOptions wide = o;
  std::vector<std::string> images;
  const std::string script = internal::Terminals(wide, stem, body, &images);
  internal::Finish(wide, stem, script, images);
  std::vector<std::string> files = {dat, internal::Path(o, stem + ".gp")};
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

}  // namespace gaitcont
