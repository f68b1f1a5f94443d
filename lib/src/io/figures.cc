#include "gaitcont/io/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/demand.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/poincare/walk.h"
#include "gnuplot_script.h"
#include "subprocess.h"

namespace gaitcont {

namespace fs = std::filesystem;

using internal::Finish;
using internal::GpLines;
using internal::GpString;
using internal::GpText;
using internal::Path;
using internal::Terminals;

namespace {

// A colour index per body role (gnuplot linetype).
int RoleColor(const std::string& role) {
  if (role.rfind("stance", 0) == 0) return 1;
  if (role.rfind("swing", 0) == 0) return 2;
  if (role.rfind("torso", 0) == 0) return 3;
  return 4;
}

SectionVector Check(const ReturnMap& map, const SectionVector& z, const FigureOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("figure options: " + why);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec)
    throw std::invalid_argument(
        fmt::format("--out: cannot create '{}' ({})", o.out_dir, ec.message()));
  if (z.size() != map.dim())
    throw std::invalid_argument("figure: the gait has the wrong dimension");
  return z;
}

}  // namespace

bool FigureOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (width < 100 || width > 8000)
    return fail(fmt::format("width = {} is out of range: allowed 100..8000", width));
  if (height < 100 || height > 8000)
    return fail(fmt::format("height = {} is out of range: allowed 100..8000", height));
  if (steps < 1 || steps > 100)
    return fail(fmt::format("steps = {} is out of range: allowed 1..100", steps));
  if (!(sample_dt >= 1e-4 && sample_dt <= 0.1))
    return fail(fmt::format("sample_dt = {} is out of range: allowed 1e-4..0.1", sample_dt));
  if (stick_poses < 2 || stick_poses > 100)
    return fail(fmt::format("stick_poses = {} is out of range: allowed 2..100", stick_poses));
  if (!(frame_dt >= 0.01 && frame_dt <= 1.0))
    return fail(fmt::format("frame_dt = {} is out of range: allowed 0.01..1", frame_dt));
  if (layout != "1x3" && layout != "3x1")
    return fail(fmt::format("layout = '{}' is not allowed: 1x3 or 3x1", Printable(layout)));
  if (!(font_scale >= 0.25 && font_scale <= 4.0))
    return fail(fmt::format("font_scale = {} is out of range: allowed 0.25..4", font_scale));
  if (out_dir.empty()) return fail("out_dir is empty");
  return true;
}

void CheckImagePath(const std::string& path, std::string_view option) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".svg" && ext != ".png") {
    throw std::invalid_argument(fmt::format("{}: '{}' must end in .svg or .png", option, path));
  }
  CheckOutputPath(path, option);
}

void RunGnuplot(const std::string& gnuplot, const std::string& script) {
  // An absolute path: a script named "-e..." must not read as an option.
  const std::string file = fs::absolute(script).string();
  const internal::ProgramRun run = internal::RunProgram({gnuplot, file});
  if (run.interrupted) throw Interrupted();
  if (run.spawn_error == ENOENT) {
    throw std::runtime_error(
        fmt::format("'{}' was not found: figures need gnuplot (Debian package gnuplot-nox; `make "
                    "run` installs it)",
                    gnuplot));
  }
  if (run.spawn_error != 0) {
    throw std::runtime_error(
        fmt::format("cannot run '{}' ({})", gnuplot, std::strerror(run.spawn_error)));
  }
  if (!run.ok()) {
    const std::string how = run.exited ? fmt::format("exit status {}", run.exit_code)
                                       : fmt::format("signal {}", run.signal);
    throw std::runtime_error(fmt::format("gnuplot failed on {} ({}): {}", script, how, run.output));
  }
}

namespace internal {

void RunGnuplotFor(const std::string& gnuplot, const std::string& script,
                   const std::vector<std::string>& images) {
  try {
    RunGnuplot(gnuplot, script);
    for (const auto& image : images) {
      std::error_code ec;
      fs::rename(TempImage(image), image, ec);
      if (ec) {
        throw std::runtime_error(
            fmt::format("cannot rename '{}' to '{}' ({})", TempImage(image), image, ec.message()));
      }
    }
  } catch (...) {
    for (const auto& image : images) {
      std::error_code ec;
      fs::remove(TempImage(image), ec);
    }
    throw;
  }
}

}  // namespace internal

std::string ParameterLine(const ReturnMap& map) {
  std::string s;
  for (const auto& p : map.parameter_info()) {
    s += fmt::format("{}{}={}", s.empty() ? "" : " ", p.name,
                     FormatDouble(map.GetParameter(p.name)));
  }
  for (const auto& c : map.choice_info()) s += fmt::format(" {}={}", c.name, map.GetChoice(c.name));
  return s;
}

std::vector<std::string> RenderFig8(const ReturnMap& map, const SectionVector& z_star,
                                    const FigureOptions& o) {
  Check(map, z_star, o);
  const std::vector<std::string> cols = map.trajectory_columns();
  std::string data = "# t";
  for (const auto& c : cols) data += " " + c;
  data += "\n";
  const TrajectorySink sink = [&data](double t, const std::vector<double>& row) {
    data += fmt::format("{:.12g}", t);
    for (double v : row) data += fmt::format(" {:.12g}", v);
    data += "\n";
  };
  WalkOptions wo;
  wo.steps = o.steps;
  wo.sample_dt = o.sample_dt;
  const WalkResult w = Walk(map, z_star, wo, &sink);
  if (!w.completed)
    throw std::runtime_error("fig8: the gait failed to walk: " + w.steps.back().message);
  std::vector<std::string> files = {Path(o, "fig8.dat")};
  WriteFileAtomically(files[0], data);

  // The model's panels (one of every column when it names none), lettered in order.
  std::vector<TrajectoryPanel> panels = map.trajectory_panels();
  if (panels.empty()) panels.push_back({"trajectory", "value", cols});
  for (std::size_t i = 0; i < panels.size(); ++i) {
    panels[i].title = fmt::format("({}) {}", static_cast<char>('a' + i % 26), panels[i].title);
    for (const auto& c : panels[i].columns) {
      GAITCONT_DEMAND(
          std::find(cols.begin(), cols.end(), c) != cols.end(),
          fmt::format("fig8: panel '{}' names '{}', which is not a trajectory column of {}",
                      panels[i].title, c, map.model_name()));
    }
  }
  const std::string title =
      GpLines(GpText(fmt::format("{}: {} steps of the periodic gait (period {:.4f} s)",
                                 map.model_name(), o.steps, w.steps.front().duration)),
              GpString("{/*0.75 " + internal::EnhancedLiteral(ParameterLine(map)) + "}"));
  const std::size_t columns = panels.size() > 1 ? 2 : 1;
  // Legends beside each panel, off the curves; column names with their symbols (theta1 as
  // the Greek letter with a subscript).
  std::string body = fmt::format(
      "set multiplot layout {},{} title {}\nset grid\nset key outside right top vertical\nset "
      "xlabel 't [s]'\n",
      (panels.size() + columns - 1) / columns, columns, title);
  for (const auto& p : panels) {
    if (p.columns.empty()) continue;
    body += fmt::format("set title {}\nset ylabel {}\nplot ", GpText(p.title), GpText(p.ylabel));
    for (std::size_t i = 0; i < p.columns.size(); ++i) {
      body += fmt::format("{}{} using 1:{} with lines lw 2 title {}", i ? ", " : "",
                          internal::GpFile(files[0]), internal::ColumnIndex(cols, p.columns[i]) + 2,
                          GpString(internal::SymbolText(p.columns[i])));
    }
    body += "\n";
  }
  body += "unset multiplot\n";
  std::vector<std::string> images;
  const std::string script = Terminals(o, "fig8", body, &images);
  Finish(o, "fig8", script, images);
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

namespace {

// Data blocks for gnuplot: lines as "x0 z0 dx dz", circles as "x z r", points as "x z".
struct ShapeData {
  std::string lines, circles, points;
  std::set<int> colours;  // of the lines and circles drawn
  void Add(const std::vector<Shape>& shapes) {
    for (const auto& s : shapes) {
      if (s.kind != Shape::Kind::kPoint) colours.insert(RoleColor(s.role));
      switch (s.kind) {
        case Shape::Kind::kLine:
          lines += fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {}\n", s.x0, s.z0, s.x1 - s.x0,
                               s.z1 - s.z0, RoleColor(s.role));
          break;
        case Shape::Kind::kCircle:
          circles += fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {}\n", s.x0, s.z0, s.radius,
                                 s.arc_from, s.arc_to, RoleColor(s.role));
          break;
        case Shape::Kind::kPoint:
          points += fmt::format("{:.9g} {:.9g}\n", s.x0, s.z0);
          break;
      }
    }
  }
};

std::vector<std::pair<double, StateVector>> StatesOfOneStep(const ReturnMap& map,
                                                            const SectionVector& z, double dt,
                                                            StepRecord* rec) {
  std::vector<std::pair<double, StateVector>> states;
  *rec = map.SampleStates(map.Embed(z), dt,
                          [&states](double t, const StateVector& x) { states.emplace_back(t, x); });
  if (!rec->ok()) throw std::runtime_error("the gait failed to walk: " + rec->message);
  states.emplace_back(rec->duration, rec->x_minus);
  return states;
}

}  // namespace

bool DrawsStickFigure(const ReturnMap& map) {
  return !map.Draw(map.Embed(map.DefaultStart()), 0.0).empty();
}

std::vector<std::string> RenderFig9(const ReturnMap& map, const SectionVector& z_star,
                                    const FigureOptions& o) {
  Check(map, z_star, o);
  StepRecord rec;
  const auto probe = StatesOfOneStep(map, z_star, 1e3, &rec);  // only the period
  const double T = rec.duration;
  const double dt = T / (o.stick_poses - 1);
  const auto states = StatesOfOneStep(map, z_star, dt * (1 - 1e-12), &rec);
  ShapeData d;
  std::string data;
  double xmin = 1e300, xmax = -1e300, zmax = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (k > 0 && k + 1 < states.size() && states[k].first > T - 1e-9) continue;
    const auto shapes = map.Draw(states[k].second, 0.0);
    if (shapes.empty())
      throw std::invalid_argument("fig9: model " + std::string(map.model_name()) +
                                  " draws no stick figure");
    d.Add(shapes);
    for (const auto& s : shapes) {
      xmin = std::min({xmin, s.x0 - s.radius, s.x1});
      xmax = std::max({xmax, s.x0 + s.radius, s.x1});
      zmax = std::max({zmax, s.z0, s.z1});
    }
  }
  data =
      "# stick diagram of one step; block 0: lines x0 z0 dx dz, block 1: circles x z r, block 2: "
      "points x z\n" +
      d.lines + "\n\n" + (d.circles.empty() ? "nan nan nan 0 360 4\n" : d.circles) + "\n\n" +
      d.points;
  std::vector<std::string> files = {Path(o, "fig9.dat")};
  WriteFileAtomically(files[0], data);
  const double pad = 0.1 * (xmax - xmin);
  // The legend: one entry per role colour drawn (RoleColor), from no data.
  std::string legend;
  for (const int c : d.colours) {
    static constexpr const char* kRole[] = {"", "stance leg", "swing leg", "torso", "other bodies"};
    legend += fmt::format(", NaN with lines lw 2 lc {} title '{}'", c, kRole[c]);
  }
  const std::string body = fmt::format(
      "set title {}\n"
      "set size ratio -1\nset xrange [{:.6g}:{:.6g}]\nset yrange [-0.05:{:.6g}]\n"
      "set xlabel 'x [m]'\nset ylabel 'z [m]'\nset grid\nset key below horizontal\n"
      "set arrow from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb '#555555'\n"
      "set linetype 1 lc rgb '#1f4e9c'\nset linetype 2 lc rgb '#27ae60'\nset linetype 3 lc rgb "
      "'#333333'\n"
      "set linetype 4 lc rgb '#c0392b'\n"
      "plot {} index 0 using 1:2:3:4:5 with vectors nohead lw 2 lc variable notitle, "
      "'' index 1 using 1:2:3:4:5:6 with circles lw 1.5 lc variable notitle, "
      "'' index 2 using 1:2 with points pt 7 ps 0.8 lc rgb '#000000' title 'joints, centres of "
      "mass'{}\n",
      GpLines(GpText(fmt::format("{}: one step, {} poses every {:.4f} s (step length {:.4f} m)",
                                 map.model_name(), o.stick_poses, dt, rec.figures.step_length)),
              GpString("{/*0.75 " + internal::EnhancedLiteral(ParameterLine(map)) + "}")),
      xmin - pad, xmax + pad, zmax * 1.1, internal::GpFile(files[0]), legend);
  (void)probe;
  std::vector<std::string> images;
  const std::string script = Terminals(o, "fig9", body, &images);
  Finish(o, "fig9", script, images);
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

std::vector<std::string> RenderAnimation(const ReturnMap& map, const SectionVector& z_star,
                                         const FigureOptions& o) {
  Check(map, z_star, o);
  std::string data;
  int frames = 0;
  double xmin = 1e300, xmax = -1e300, zmax = 0;
  StateVector x = map.Embed(z_star);
  double x_offset = 0.0, t_offset = 0.0;
  for (int k = 0; k < o.steps; ++k) {
    std::vector<std::pair<double, StateVector>> states;
    // Frames on the global grid t = n frame_dt.
    const double first = std::ceil(t_offset / o.frame_dt - 1e-9) * o.frame_dt - t_offset;
    const StepRecord rec = map.SampleStates(x, o.frame_dt, [&](double t, const StateVector& s) {
      if (t + 1e-12 >= first) states.emplace_back(t, s);
    });
    if (!rec.ok()) throw std::runtime_error("animation: the gait failed to walk: " + rec.message);
    for (const auto& [t, s] : states) {
      ShapeData d;
      const auto shapes = map.Draw(s, x_offset);
      if (shapes.empty()) {
        throw std::invalid_argument("animation: model " + std::string(map.model_name()) +
                                    " draws no stick figure");
      }
      d.Add(shapes);
      for (const auto& sh : shapes) {
        xmin = std::min({xmin, sh.x0 - sh.radius, sh.x1});
        xmax = std::max({xmax, sh.x0 + sh.radius, sh.x1});
        zmax = std::max({zmax, sh.z0, sh.z1});
      }
      data += fmt::format("# frame {} t = {:.4f}\n", frames, t + t_offset) + d.lines + "\n\n" +
              (d.circles.empty() ? "nan nan nan 0 360 4\n" : d.circles) + "\n\n" + d.points +
              "\n\n";
      ++frames;
    }
    x_offset += map.ProgressCoordinate(rec.x_minus) - map.ProgressCoordinate(rec.x_plus);
    t_offset += rec.duration;
    x = rec.x_plus;
  }
  std::vector<std::string> files = {Path(o, "animation.dat")};
  WriteFileAtomically(files[0], data);
  const std::string gif = Path(o, "animation.gif");
  std::string script = fmt::format(
      "set terminal gif animate delay {} size {},{} optimize\nset output {}\n"
      "set size ratio -1\nset xrange [{:.6g}:{:.6g}]\nset yrange [-0.05:{:.6g}]\nset xlabel 'x "
      "[m]'\n"
      "set ylabel 'z [m]'\nunset key\nset grid\n"
      "set linetype 1 lc rgb '#1f4e9c'\nset linetype 2 lc rgb '#27ae60'\nset linetype 3 lc rgb "
      "'#333333'\n"
      "set linetype 4 lc rgb '#c0392b'\n"
      "set arrow from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb '#555555'\n"
      "do for [i=0:{}] {{\n"
      "  set title {}.sprintf(': %d steps of the periodic gait, t = %.2f s', {}, i*{:.6g})\n"
      "  plot {} index 3*i using 1:2:3:4:5 with vectors nohead lw 3 lc variable, "
      "'' index 3*i+1 using 1:2:3:4:5:6 with circles lw 2 lc variable, "
      "'' index 3*i+2 using 1:2 with points pt 7 ps 1 lc rgb '#000000'\n}}\nunset output\n",
      static_cast<int>(std::lround(o.frame_dt * 100)), o.width, o.height,
      internal::GpFile(internal::TempImage(gif)), xmin - 0.1, xmax + 0.1, zmax * 1.1, frames - 1,
      GpText(map.model_name()), o.steps, o.frame_dt, internal::GpFile(files[0]));
  const std::string gp = Path(o, "animation.gp");
  WriteFileAtomically(gp, script);
  internal::RunGnuplotFor(o.gnuplot, gp, {gif});
  files.push_back(gif);
  return files;
}

}  // namespace gaitcont
