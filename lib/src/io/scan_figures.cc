#include "gaitcont/io/scan_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/models.h"
#include "gnuplot_script.h"

namespace gaitcont {

namespace fs = std::filesystem;

bool ScanFigureOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (width < 100 || width > 8000)
    return fail(fmt::format("width = {} is out of range: allowed 100..8000", width));
  if (height < 100 || height > 8000)
    return fail(fmt::format("height = {} is out of range: allowed 100..8000", height));
  if (!(max_multiplier_range > 1.0 && std::isfinite(max_multiplier_range))) {
    return fail(fmt::format("max_multiplier_range = {} is out of range: allowed > 1",
                            max_multiplier_range));
  }
  if (out_dir.empty()) return fail("out_dir is empty");
  for (const auto& c : curves) {
    const bool named =
        !c.colour.empty() && std::all_of(c.colour.begin(), c.colour.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '#';
        });
    if (!named)
      return fail(fmt::format("curve '{}': colour '{}' is not a colour name or #rrggbb", c.title,
                              c.colour));
    for (const auto& [x, y] : c.points) {
      if (!std::isfinite(x) || !std::isfinite(y))
        return fail(fmt::format("curve '{}': a point is not finite", c.title));
    }
  }
  return true;
}

namespace {

double Value(const std::string& s) {
  if (s.empty()) return std::nan("");
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return std::nan("");
  }
}

struct ScanTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  }
};

ScanTable ReadScanCsv(const std::string& path) {
  std::istringstream in(ReadInputFile(path, "scan figures", "the scan CSV", kMaxCsvFileBytes));
  ScanTable t;
  std::string line;
  if (!std::getline(in, line))
    throw std::invalid_argument(fmt::format("scan figures: '{}' is empty", path));
  t.columns = internal::SplitCsvRecord(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    t.rows.push_back(internal::SplitCsvRecord(line));
    if (t.rows.back().size() != t.columns.size()) {
      throw std::invalid_argument(
          fmt::format("scan figures: '{}' row {} has {} fields, the header {}", path, t.rows.size(),
                      t.rows.back().size(), t.columns.size()));
    }
  }
  return t;
}

// The unit of a parameter, or of a section coordinate from the model's section description
// ("... theta1 [rad], thetadot1 [rad/s] ..."); empty when unknown.
std::string UnitOf(const ModelInfo* model, const std::string& name) {
  if (model == nullptr) return {};
  for (const auto& p : model->parameters) {
    if (p.name == name) return p.unit == "-" ? std::string() : p.unit;
  }
  const std::string key = name + " [";
  const std::size_t at = model->section.find(key);
  if (at == std::string::npos) return {};
  const std::size_t end = model->section.find(']', at + key.size());
  if (end == std::string::npos) return {};
  return model->section.substr(at + key.size(), end - at - key.size());
}

std::string Label(const ModelInfo* model, const std::string& name) {
  const std::string u = UnitOf(model, name);
  const std::string symbol = internal::SymbolText(name);
  return internal::GpString(
      u.empty() ? symbol : fmt::format("{} [{}]", symbol, internal::EnhancedLiteral(u)));
}

// gnuplot point type and colour of a basin cell's failure.
std::pair<int, std::string> FailureMarker(const std::string& status) {
  if (status == "fall") return {2, "#d62728"};            // a cross, red
  if (status == "singularity") return {9, "#9467bd"};     // a triangle, purple
  if (status == "no_heel_strike") return {5, "#8c564b"};  // a square, brown
  if (status == "grazing") return {13, "#e377c2"};        // a diamond, pink
  if (status == "not_converged") return {7, "#808080"};   // a dot, grey
  return {6, "#17becf"};                                  // a circle
}

std::string FailureText(const std::string& status) {
  if (status == "fall") return "falls";
  if (status == "singularity") return "controller singularity";
  if (status == "no_heel_strike") return "no heel strike";
  if (status == "grazing") return "grazing heel strike";
  if (status == "not_converged") return "does not reach the gait";
  return status;
}

}  // namespace

std::vector<std::string> RenderScanFigures(const std::string& csv_path,
                                           const ScanFigureOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("scan figure options: " + why);
  const ScanTable t = ReadScanCsv(csv_path);
  const int status = t.Column("status");
  if (t.Column("index") != 0 || status < 2) {
    throw std::invalid_argument(
        fmt::format("scan figures: '{}' is not a scan CSV (index, <axes>, status, ...)", csv_path));
  }
  if (status != 3) {
    throw std::invalid_argument(
        fmt::format("scan figures: '{}' has {} grid axes: heat maps need 2", csv_path, status - 1));
  }
  const bool gait = t.Column("speed") >= 0;
  if (!gait && t.Column("steps") < 0) {
    throw std::invalid_argument(fmt::format(
        "scan figures: '{}' has neither a speed (gait) nor a steps (basin) column", csv_path));
  }
  // Grid shape from the rows (first axis slow): nx values of the second axis per block.
  const std::size_t n = t.rows.size();
  std::size_t nx = 1;
  while (nx < n && t.rows[nx][1] == t.rows[0][1]) ++nx;
  if (n < 4 || nx < 2 || n % nx != 0 || n / nx < 2) {
    throw std::invalid_argument(fmt::format(
        "scan figures: '{}' is not a grid of at least 2 x 2 points ({} rows)", csv_path, n));
  }
  const std::size_t ny = n / nx;
  std::vector<double> x(n), y(n);
  std::vector<int> inside(n);  // stable gait / reaches the gait
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = Value(t.rows[i][1]);
    x[i] = Value(t.rows[i][2]);
    const bool ok = t.rows[i][status] == "ok";
    inside[i] = gait ? (ok && t.rows[i][t.Column("stable")] == "1") : ok;
  }
  const double dx = (x[nx - 1] - x[0]) / static_cast<double>(nx - 1);
  const double dy = (y[n - 1] - y[0]) / static_cast<double>(ny - 1);

  ModelInfo info;
  const ModelInfo* model = nullptr;
  try {
    info = FindModel(options.model);
    model = &info;
  } catch (const std::invalid_argument&) {
    model = nullptr;  // axes without units
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    throw std::invalid_argument(
        fmt::format("--figures: cannot create '{}' ({})", options.out_dir, ec.message()));
  }
  FigureOptions fo;
  fo.out_dir = options.out_dir;
  fo.width = options.width;
  fo.height = options.height;
  fo.gnuplot = options.gnuplot;
  const std::string stem = fs::path(csv_path).stem().string();

  // The boundary: a cell edge between neighbours on either side of it.
  std::string boundary, failed;
  std::map<std::string, std::string> failed_by;  // status -> points
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = j * nx + i;
      if (i + 1 < nx && inside[k] != inside[k + 1]) {
        boundary += fmt::format("{:.12g} {:.12g} 0 {:.12g}\n", x[k] + dx / 2, y[k] - dy / 2, dy);
      }
      if (j + 1 < ny && inside[k] != inside[k + nx]) {
        boundary += fmt::format("{:.12g} {:.12g} {:.12g} 0\n", x[k] - dx / 2, y[k] + dy / 2, dx);
      }
      if (t.rows[k][status] != "ok") {
        failed += fmt::format("{:.12g} {:.12g}\n", x[k], y[k]);
        failed_by[t.rows[k][status]] += fmt::format("{:.12g} {:.12g}\n", x[k], y[k]);
      }
    }
  }
  const std::string boundary_file = internal::Path(fo, stem + "_boundary.dat");
  const std::string failed_file = internal::Path(fo, stem + "_failed.dat");
  WriteFileAtomically(boundary_file, boundary);
  if (gait) {
    WriteFileAtomically(failed_file, failed);
  } else {
    std::string blocks;
    for (const auto& [failure, points] : failed_by) blocks += points + "\n\n";
    WriteFileAtomically(failed_file, blocks);
  }
  // Basin: z* in the axes' coordinates, and the other coordinates held at their z* values.
  bool have_gait_point = false;
  double gx = 0, gy = 0;
  std::string held;
  if (!gait && !options.gait_point.empty()) {
    int found = 0;
    for (const auto& [name, value] : options.gait_point) {
      if (name == t.columns[2]) {
        gx = value;
        ++found;
      } else if (name == t.columns[1]) {
        gy = value;
        ++found;
      } else {
        held += fmt::format("{}{} = {:.6g}", held.empty() ? "" : ", ", internal::SymbolText(name),
                            value);
      }
    }
    have_gait_point = found == 2;
  }

  struct Map {
    std::string name, column, cblabel, title;
    std::string colours;  // "set palette ...", "set cbrange ..."
  };
  // Viridis at five stops (perceptually uniform, legible in grey and to colour-blind readers).
  const std::string viridis =
      "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n";
  std::vector<Map> maps;
  if (gait) {
    maps.push_back({"speed", "speed", "speed v [m/s] (Eq. 24)", "walking speed", viridis});
    // Diverging, white exactly at |mu| = 1: the palette's positions are cbrange values.
    maps.push_back(
        {"max_multiplier", "max_multiplier_abs", "max |{/Symbol m}| [-]",
         "largest |Floquet multiplier|",
         fmt::format("set palette defined (0 '#2166ac', 0.5 '#92c5de', 1 '#f7f7f7', "
                     "{0} '#f4a582', {1} '#b2182b')\nset cbrange [0:{1}]\n",
                     (1 + options.max_multiplier_range) / 2, options.max_multiplier_range)});
    maps.push_back(
        {"stable_region", "stable", "", "stable gaits (shaded)",
         "set palette defined (0 '#d9d9d9', 1 '#74c476')\nset cbrange [0:1]\nunset colorbox\n"});
  } else {
    maps.push_back({"steps", "steps", "steps to the gait",
                    "steps until within the tolerance of the gait", viridis});
  }
  // The curves, one data block each.
  std::string curve_data;
  for (const auto& c : options.curves) {
    for (const auto& [cx, cy] : c.points) curve_data += fmt::format("{:.12g} {:.12g}\n", cx, cy);
    curve_data += "\n\n";
  }
  const std::string curve_file = internal::Path(fo, stem + "_curves.dat");
  if (!options.curves.empty()) WriteFileAtomically(curve_file, curve_data);
  const std::string boundary_title =
      gait ? "stability boundary (|{/Symbol m}|_{max} = 1 or end of the gait)"
           : "edge of the basin";
  std::vector<std::string> images;
  for (const Map& m : maps) {
    const int col = t.Column(m.column);
    std::string data = fmt::format("# {} {} {}\n", t.columns[2], t.columns[1], m.column);
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t k = j * nx + i;
        const double v = Value(t.rows[k][col]);
        data += fmt::format("{:.12g} {:.12g} {}\n", x[k], y[k],
                            std::isfinite(v) ? fmt::format("{:.12g}", v) : std::string("NaN"));
      }
      data += "\n";
    }
    const std::string dat = internal::Path(fo, fmt::format("{}_{}.dat", stem, m.name));
    WriteFileAtomically(dat, data);
    std::string body;
    const std::string title =
        options.title.empty()
            ? internal::GpText(fmt::format("{} ({})", m.title, stem))
            : internal::GpString(fmt::format(
                  "{} in the ({}, {}) plane: {}", internal::EnhancedLiteral(options.title),
                  internal::SymbolText(t.columns[2]), internal::SymbolText(t.columns[1]),
                  internal::EnhancedLiteral(m.title)));
    body += fmt::format(
        "set title {}\n",
        held.empty() ? title
                     : internal::GpLines(
                           title, internal::GpString(fmt::format(
                                      "{{/*0.8 the other coordinates held at z*: {}}}", held))));
    body += fmt::format("set xlabel {} offset 0,0.3\nset ylabel {}\nset cblabel {}\n",
                        Label(model, t.columns[2]), Label(model, t.columns[1]),
                        internal::GpString(m.cblabel));
    body += fmt::format("set xrange [{:.12g}:{:.12g}]\nset yrange [{:.12g}:{:.12g}]\n",
                        x[0] - dx / 2, x[n - 1] + dx / 2, y[0] - dy / 2, y[n - 1] + dy / 2);
    body += "set datafile missing 'NaN'\nset key below horizontal\nset bmargin 6\n";
    body += m.colours;
    // Each point a filled cell (boxxyerror) rather than `with image`: failed points have no
    // value, and an image with holes is no longer a regular grid to gnuplot.
    body += fmt::format(
        "plot {} using 1:2:({:.12g}):({:.12g}):3 with boxxyerror fill solid 1.0 noborder "
        "lc palette notitle",
        internal::GpFile(dat), dx / 2, dy / 2);
    if (!boundary.empty()) {
      body += fmt::format(", {} using 1:2:3:4 with vectors nohead lw 2.5 lc rgb 'black' title {}",
                          internal::GpFile(boundary_file), internal::GpString(boundary_title));
    }
    if (!failed.empty() && gait) {
      body +=
          fmt::format(", {} using 1:2 with points pt 7 ps 0.4 lc rgb '#808080' title {}",
                      internal::GpFile(failed_file), internal::GpString("no gait (failed point)"));
    }
    if (!gait) {
      // A marker per way of failing, in the order of the map (std::map: by name).
      int block = 0;
      for (const auto& [failure, points] : failed_by) {
        body += fmt::format(", {} index {} using 1:2 with points pt {} ps 0.6 lc rgb '{}' title {}",
                            internal::GpFile(failed_file), block++, FailureMarker(failure).first,
                            FailureMarker(failure).second, internal::GpText(FailureText(failure)));
      }
      if (have_gait_point) {
        body += fmt::format(", '-' using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb 'black' title {}",
                            internal::GpString("the gait's z*"));
      }
    }
    for (std::size_t c = 0; c < options.curves.size(); ++c) {
      body += fmt::format(", {} index {} using 1:2 with lines lw 3 lc rgb '{}' title {}",
                          internal::GpFile(curve_file), c, options.curves[c].colour,
                          internal::GpText(options.curves[c].title));
    }
    body += "\n";
    if (have_gait_point && !gait) body += fmt::format("{:.12g} {:.12g}\ne\n", gx, gy);
    const std::string fig = fmt::format("{}_{}", stem, m.name);
    std::vector<std::string> files;
    const std::string script = internal::Terminals(fo, fig, body, &files);
    internal::Finish(fo, fig, script, files);
    images.insert(images.end(), files.begin(), files.end());
  }
  return images;
}

}  // namespace gaitcont
