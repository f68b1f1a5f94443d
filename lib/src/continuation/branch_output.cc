// Branches as CSV and text (continuation/branch_output.h); the JSON form is io/json.h's.
#include "gaitcont/continuation/branch_output.h"

#include <fmt/format.h>

#include <cmath>

#include "gaitcont/common/csv_number.h"

namespace gaitcont {

namespace {

// RFC 4180 quoting where a field needs it.
std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

struct Row {
  std::string event;
  double value = 0.0;
  bool has_gait = false;
  const GaitFigures* figures = nullptr;
  double max_abs = 0.0;
  bool stable = false;
  const SectionVector* z = nullptr;
  const std::vector<Multiplier>* multipliers = nullptr;
  double residual = std::nan("");
  double arclength = std::nan("");
  double bracket = std::nan("");
  std::string termination, message;
};

std::string CsvRow(int index, const BranchSummary& b, const Row& r, int n) {
  std::string for_param, for_value;
  if (!b.settings.empty()) {
    for_param = b.settings.front().first;
    for_value = CsvNumber(b.settings.front().second);
  }
  std::string out = fmt::format("{},{},{},{},{},{},{},{}", index, Quote(b.label), for_param,
                                for_value, b.period, b.parameter, CsvNumber(r.value), r.event);
  if (r.has_gait) {
    const GaitFigures& f = *r.figures;
    out += fmt::format(",{},{},{},{},{},{}", CsvNumber(f.speed), CsvNumber(f.period),
                       CsvNumber(f.step_length), CsvNumber(f.specific_resistance),
                       CsvNumber(r.max_abs), r.stable ? 1 : 0);
    // (fmt::format rather than "," + std::string: g++ 12 warns falsely, -Wrestrict)
    for (int i = 0; i < n; ++i) out += fmt::format(",{}", CsvNumber((*r.z)[i]));
    for (int i = 0; i < n; ++i) {
      const bool have = i < static_cast<int>(r.multipliers->size());
      out += fmt::format(",{},{}", have ? CsvNumber((*r.multipliers)[i].re) : std::string(),
                         have ? CsvNumber((*r.multipliers)[i].im) : std::string());
    }
    out += fmt::format(",{}", CsvNumber(f.monitor_min));
  } else {
    out += ",,,,,,";
    for (int i = 0; i < 3 * n + 1; ++i) out += ",";
  }
  out += fmt::format(",{},{},{},{},{}\n", CsvNumber(r.residual), CsvNumber(r.arclength),
                     CsvNumber(r.bracket), r.termination, Quote(r.message));
  return out;
}

Row PointRow(const BranchPoint& p) {
  Row r;
  r.value = p.parameter;
  r.has_gait = true;
  r.figures = &p.figures;
  r.max_abs = p.max_multiplier_abs;
  r.stable = p.stable;
  r.z = &p.z;
  r.multipliers = &p.multipliers;
  r.residual = p.residual;
  r.arclength = p.arclength;
  return r;
}

Row EventRow(const BranchEvent& e, int n) {
  Row r;
  r.event = std::string(EventName(e));
  r.value = e.parameter;
  r.has_gait = e.z.size() == n && !e.multipliers.empty();
  r.figures = &e.figures;
  r.max_abs = e.multipliers.empty() ? 0.0 : e.multipliers.front().abs;
  r.stable = e.stable;
  r.z = &e.z;
  r.multipliers = &e.multipliers;
  r.arclength = e.arclength;
  r.bracket = e.bracket;
  if (e.termination != BranchTermination::kNotRun) {
    r.termination = std::string(ToString(e.termination));
  }
  r.message = e.message;
  return r;
}

}  // namespace

std::string BranchesCsv(const std::vector<BranchSummary>& branches, const ReturnMap& map) {
  const auto names = map.section_names();
  const int n = map.dim();
  std::string out =
      "branch,label,for_param,for_value,steps,param,value,event,speed,period,step_length,"
      "specific_resistance,max_multiplier_abs,stable";
  for (const auto& name : names) out += fmt::format(",{}", name);
  for (int i = 1; i <= n; ++i) out += fmt::format(",mu{}_re,mu{}_im", i, i);
  out +=
      fmt::format(",{}_min,residual,arclength,bracket,termination,message\n", map.monitor().name);
  for (std::size_t k = 0; k < branches.size(); ++k) {
    const BranchSummary& b = branches[k];
    const int index = static_cast<int>(k);
    auto events_after = [&](int i) {
      for (const auto& e : b.events) {
        if (e.after_point == i) out += CsvRow(index, b, EventRow(e, n), n);
      }
    };
    events_after(-1);
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      out += CsvRow(index, b, PointRow(b.points[i]), n);
      events_after(static_cast<int>(i));
    }
  }
  return out;
}

std::string BranchesText(const std::vector<BranchSummary>& branches, int every) {
  std::string out;
  for (const auto& b : branches) out += b.BriefReport() + "\n";
  out += "\n";
  for (const auto& b : branches) out += b.FullReport() + "\n" + BranchTable(b, every) + "\n";
  return out;
}

std::string_view TableLabel(const BranchEvent& e) {
  switch (e.type) {
    case BranchEventType::kFold:
      return "LP";
    case BranchEventType::kPeriodDoubling:
      return "PD";
    case BranchEventType::kNeimarkSacker:
      return "NS";
    default:
      return "EP";
  }
}

namespace {

// What a special point is, in the table's last column.
std::string TableNote(const BranchEvent& e) {
  if (e.termination == BranchTermination::kPhysicalEnd) return std::string(EventName(e));
  if (e.termination != BranchTermination::kNotRun) {
    std::string note(ToString(e.termination));
    if (e.termination == BranchTermination::kTurningPoint) note += " (natural continuation ends)";
    return note;
  }
  std::string note = fmt::format("{}, mu = {:+.6f}", ToString(e.type), e.critical.re);
  if (e.critical.im != 0.0) note += fmt::format(" {:+.6f}i", e.critical.im);
  if (!e.located) note += ", not located";
  return note;
}

std::string TableRow(int pt, std::string_view ty, double p, const GaitFigures* f, double max_abs,
                     bool stable, const std::string& note) {
  std::string out = fmt::format("{:>6}  {:<2}  {:>14.8g}", pt, ty, p);
  if (f != nullptr) {
    out += fmt::format("  {:>11.6g}  {:>11.6g}  {:>11.8f}  {:<8}", f->speed, f->period, max_abs,
                       stable ? "stable" : "unstable");
  } else {
    out += fmt::format("  {:>11}  {:>11}  {:>11}  {:<8}", "-", "-", "-", "-");
  }
  if (!note.empty()) out += "  " + note;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out + "\n";
}

}  // namespace

std::string BranchTable(const BranchSummary& b, int every) {
  if (every < 1) every = 1;
  std::string out = fmt::format("{:>6}  {:<2}  {:>14}  {:>11}  {:>11}  {:>11}  {}\n", "PT", "TY",
                                b.parameter, "speed", "period", "max|mu|", "stability");
  int row = 0;
  auto events_after = [&](int i) {
    for (const auto& e : b.events) {
      if (e.after_point != i) continue;
      ++row;
      const bool gait = e.z.size() > 0 && !e.multipliers.empty();
      out += TableRow(row, TableLabel(e), e.parameter, gait ? &e.figures : nullptr,
                      gait ? e.multipliers.front().abs : 0.0, e.stable, TableNote(e));
    }
  };
  events_after(-1);
  const int n = static_cast<int>(b.points.size());
  for (int i = 0; i < n; ++i) {
    ++row;
    const BranchPoint& p = b.points[static_cast<std::size_t>(i)];
    if (i % every == 0 || i + 1 == n) {
      out += TableRow(row, "", p.parameter, &p.figures, p.max_multiplier_abs, p.stable, "");
    }
    events_after(i);
  }
  return out;
}

}  // namespace gaitcont
