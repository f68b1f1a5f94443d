// gaitcont simulate: walk N steps, a per-step table, the dense trajectory as CSV.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/report.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont::cli {

namespace {

std::invalid_argument TooManyRows(const WalkOptions& wo, double rows, const std::string& detail) {
  return std::invalid_argument(
      fmt::format("--sample-dt: {} with --steps {} gives {:.3g} trajectory rows{}: allowed at most "
                  "{:.0e} rows (raise "
                  "--sample-dt or lower --steps)",
                  wo.sample_dt, wo.steps, rows, detail, kMaxTrajectoryRows));
}

// The trajectory CSV streamed to its output file (committed whole at the end), with a bound
// on the rows.
class CsvStream {
 public:
  CsvStream(const std::string& path, const ReturnMap& map, const WalkOptions& wo)
      : file_(path), wo_(wo) {
    buffer_ = "t";
    for (const auto& c : map.trajectory_columns()) buffer_ += "," + c;
    buffer_ += "\n";
  }
  TrajectorySink Sink() {
    return [this](double t, const std::vector<double>& row) {
      if (++rows_ > kMaxTrajectoryRows) throw TooManyRows(wo_, rows_, " at least");
      buffer_ += fmt::format("{}", t);  // (the shortest form that reads back the same)
      for (double v : row) buffer_ += fmt::format(",{}", v);
      buffer_ += "\n";
      if (buffer_.size() >= kFlushBytes) Flush();
    };
  }
  void Commit() {
    Flush();
    file_.Commit();
  }

 private:
  static constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  void Flush() {
    file_.Write(buffer_);
    buffer_.clear();
  }
  AtomicFile file_;
  WalkOptions wo_;
  std::string buffer_;
  double rows_ = 0;
};

}  // namespace

Command AddSimulateCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    int steps = 10;
    std::string initial, csv, json;
    double sample_dt = 0.01;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("simulate", "Walk N steps from an initial section state; per-step table");
  args->model.Add(sub);
  sub->add_option("--steps", args->steps, "Number of steps (1..100000)")
      ->check(IntegerIn(1, 100000))
      ->capture_default_str();
  sub->add_option("--initial", args->initial,
                  "Initial section state (torso_biped: TH1,DTH1,DTH2 just after heel strike); "
                  "default: the model's default start")
      ->check(SectionStateText());
  sub->add_option(
      "--csv", args->csv,
      "Write the dense trajectory (t, theta1, theta2, theta3, dtheta1, dtheta2, "
      "dtheta3, u1, u2, E, Xg, Zg for torso_biped) to this CSV file (at most 1e7 rows)");
  sub->add_option("--sample-dt", args->sample_dt, "Trajectory sampling interval (s)")
      ->capture_default_str();
  sub->add_option("--json", args->json, "Write the per-step records as JSON");
  sub->footer(
      "Exit status: 0 all steps completed, 3 the walker failed (outcome printed), 2 bad input.");
  return {
      sub, [args, sub]() {
        const Args& a = *args;
        CheckFiles(*sub, {{"--csv", a.csv, FileUse::kOutput},
                          {"--json", a.json, FileUse::kOutput},
                          {"--params", a.model.params_file, FileUse::kInput}});
        auto map = a.model.Build();
        const SectionVector z0 =
            a.initial.empty() ? map->DefaultStart() : ParseSection(a.initial, *map, "--initial");
        WalkOptions wo;
        wo.steps = a.steps;
        wo.sample_dt = a.sample_dt;
        std::string why;
        if (!wo.IsValid(&why)) {
          throw std::invalid_argument(
              NameOption(why, {{"steps", "--steps"}, {"sample_dt", "--sample-dt"}}));
        }
        std::unique_ptr<CsvStream> csv;
        if (!a.csv.empty()) {
          // The rows to come, refused before the walk.
          if (const auto beyond = TrajectoryBeyondLimit(*map, z0, wo)) {
            throw TooManyRows(wo, beyond->rows,
                              fmt::format(" (a step lasts about {:.3g} s)", beyond->step_duration));
          }
          csv = std::make_unique<CsvStream>(a.csv, *map, wo);
        }
        const TrajectorySink sink = csv ? csv->Sink() : TrajectorySink();
        const WalkResult w = Walk(*map, z0, wo, csv ? &sink : nullptr);
        std::cout << WalkReportText(*map, w);
        if (csv) csv->Commit();
        if (!a.json.empty()) WriteFileAtomically(a.json, WalkReportJson(*map, z0, w));
        return w.completed ? kExitOk : kExitNumericalFailure;
      }};
}

}  // namespace gaitcont::cli
