// The CSV text of a scan (scan/scan_setup.h): the header, a line's rows, the whole map.
#include "gaitcont/scan/scan_setup.h"

#include <fmt/format.h>

#include "gaitcont/common/csv_number.h"
#include "gaitcont/common/demand.h"

namespace gaitcont {

std::string ScanSetup::Header() const {
  std::string h = "index";
  for (const auto& a : grid().axes) {
    h += ',';
    h += a.name;
  }
  if (options_.kind == ScanKind::kGait) {
    h += ",status,speed,period,step_length,max_multiplier_abs,stable";
    for (const auto& n : map_->section_names()) {
      h += ',';
      h += n;
    }
    h += ",residual,iterations,warm_start,found_by,branch_switch";
    if (options_.all_gaits) h += ",gaits,other_gaits";
  } else {
    h += ",status,steps,distance";
  }
  h += '\n';
  return h;
}

std::string ScanSetup::LineCsv(const std::vector<ScanPoint>& points) const {
  std::string s;
  const int dim = map_->dim();
  for (const auto& p : points) {
    s += fmt::format("{}", p.index);
    for (double c : p.coordinates) {
      s += ',';
      s += CsvNumber(c);
    }
    s += ',';
    s += p.status;
    if (options_.kind == ScanKind::kGait) {
      if (p.ok()) {
        s += fmt::format(",{},{},{},{},{}", CsvNumber(p.figures.speed), CsvNumber(p.figures.period),
                         CsvNumber(p.figures.step_length), CsvNumber(p.max_multiplier_abs),
                         p.stable ? 1 : 0);
        for (int i = 0; i < dim; ++i) {
          s += ',';
          s += CsvNumber(p.z[i]);
        }
        s += fmt::format(",{},{},{},{},{}", CsvNumber(p.residual), p.iterations,
                         p.warm_start ? 1 : 0, p.found_by, p.branch_switch ? 1 : 0);
        if (options_.all_gaits) s += fmt::format(",{},{}", p.gaits, p.other_gaits);
      } else {
        s += ",,,,,";
        for (int i = 0; i < dim; ++i) s += ",";
        s +=
            fmt::format(",,{},{},,{}", p.iterations, p.warm_start ? 1 : 0, p.branch_switch ? 1 : 0);
        if (options_.all_gaits) s += fmt::format(",{},{}", p.gaits, p.other_gaits);
      }
    } else {
      s += fmt::format(",{},{}", p.ok() ? fmt::format("{}", p.steps) : std::string(),
                       CsvNumber(p.distance));
    }
    s += "\n";
  }
  return s;
}

std::string ScanSetup::Csv(const std::map<long, std::string>& lines) const {
  std::string s = Header();
  const long n = grid().lines();
  for (long k = 0; k < n; ++k) {
    const auto it = lines.find(k);
    GAITCONT_DEMAND(it != lines.end(), fmt::format("scan CSV: line {} is missing", k));
    s += it->second;
  }
  return s;
}

}  // namespace gaitcont
