#include "gaitcont/studies/stability_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/input_file.h"

namespace gaitcont {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = "stability_";
constexpr std::string_view kScanSuffix = "_scan.csv";

bool EndsWith(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// "fold", "pd" or "ns" when `file` is stability_<plane>_<kind>_<k>.csv, else empty.
std::string CurveKindOfFile(const std::string& file, const std::string& plane) {
  const std::string head = std::string(kPrefix) + plane + "_";
  if (file.rfind(head, 0) != 0 || !EndsWith(file, ".csv")) return {};
  const std::string rest = file.substr(head.size(), file.size() - head.size() - 4);
  const std::size_t u = rest.find('_');
  if (u == std::string::npos || u + 1 == rest.size()) return {};
  const std::string kind = rest.substr(0, u);
  if (kind != "fold" && kind != "pd" && kind != "ns") return {};
  if (rest.find_first_not_of("0123456789", u + 1) != std::string::npos) return {};
  return kind;
}

ScanFigureCurve ReadCurve(const std::string& path, const std::string& kind) {
  std::istringstream in(
      ReadInputFile(path, "stability figures", "the curve CSV", kMaxCsvFileBytes));
  std::string line;
  if (!std::getline(in, line) || line.rfind("index,kind,", 0) != 0) {
    throw std::invalid_argument(
        fmt::format("stability figures: '{}' is not a curve CSV (index, kind, p1, p2, ...)", path));
  }
  ScanFigureCurve c;
  c.title = kind == "fold" ? "fold curve"
            : kind == "pd" ? "period-doubling curve"
                           : "Neimark-Sacker curve";
  c.colour = kind == "fold" ? "#d95f02" : kind == "pd" ? "#7b3294" : "#e7298a";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = internal::SplitCsvRecord(line);
    try {
      if (f.size() < 4) throw std::invalid_argument("too few fields");
      c.points.emplace_back(std::stod(f[2]), std::stod(f[3]));
    } catch (const std::exception&) {
      throw std::invalid_argument(fmt::format(
          "stability figures: '{}' row {} has no numbers p1, p2", path, c.points.size() + 1));
    }
  }
  return c;
}

}  // namespace

std::vector<StabilityFiles> FindStabilityFiles(const std::string& study_dir) {
  if (!fs::is_directory(study_dir)) {
    throw std::invalid_argument(fmt::format("--study: '{}' is not a directory", study_dir));
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(study_dir)) {
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<StabilityFiles> planes;
  for (const auto& n : names) {
    if (n.rfind(kPrefix, 0) != 0 || !EndsWith(n, kScanSuffix) ||
        n.size() <= kPrefix.size() + kScanSuffix.size()) {
      continue;
    }
    StabilityFiles f;
    f.plane = n.substr(kPrefix.size(), n.size() - kPrefix.size() - kScanSuffix.size());
    f.scan_csv = (fs::path(study_dir) / n).string();
    for (const auto& m : names) {
      if (!CurveKindOfFile(m, f.plane).empty())
        f.curve_csvs.push_back((fs::path(study_dir) / m).string());
    }
    planes.push_back(std::move(f));
  }
  if (planes.empty()) {
    throw std::invalid_argument(
        fmt::format("--study: '{}' holds no stability_<plane>_scan.csv (write them with `gaitcont "
                    "study stability --out {}`)",
                    study_dir, study_dir));
  }
  return planes;
}

std::vector<std::string> RenderStabilityFigures(const std::string& study_dir,
                                                const ScanFigureOptions& options) {
  std::vector<std::string> images;
  for (const StabilityFiles& f : FindStabilityFiles(study_dir)) {
    ScanFigureOptions o = options;
    o.title = "stability region";
    for (const auto& c : f.curve_csvs) {
      o.curves.push_back(ReadCurve(c, CurveKindOfFile(fs::path(c).filename().string(), f.plane)));
    }
    const auto files = RenderScanFigures(f.scan_csv, o);
    images.insert(images.end(), files.begin(), files.end());
  }
  return images;
}

}  // namespace gaitcont
