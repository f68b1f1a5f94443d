// gaitcont lyapunov: the Lyapunov exponents of the return map along a walk (QR method with
// the exact Jacobians).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "common.h"
#include "gaitcont/analysis/lyapunov.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/analysis_output.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {

Command AddLyapunovCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string initial, json;
    int transient = LyapunovOptions{}.transient;
    int steps = LyapunovOptions{}.steps;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("lyapunov",
                         "Lyapunov exponents of the return map along a walk (QR method, exact "
                         "Jacobians); on a stable gait log |mu| of its multipliers");
  args->model.Add(sub);
  sub->add_option("--initial", args->initial,
                  "Section state the walk starts from (default: the model's start)")
      ->check(SectionStateText());
  sub->add_option("--transient", args->transient, "Steps walked before counting")
      ->capture_default_str()
      ->check(IntegerIn(0, 1000000));
  sub->add_option("--steps", args->steps, "Steps counted")
      ->capture_default_str()
      ->check(IntegerIn(1, 10000000));
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "A direction the Jacobian maps to zero (to round-off) has the exponent -inf (JSON: null,\n"
      "counted in zero_directions). Exit status: 0 the exponents, 3 the walk failed (fall,\n"
      "singularity: the step and its outcome printed), 2 bad input. Ctrl-C stops it (exit\n"
      "130, nothing written).");
  return {sub, [args, sub]() {
            const Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            const SectionVector z0 = a.initial.empty() ? map->DefaultStart()
                                                       : ParseSection(a.initial, *map, "--initial");
            LyapunovOptions o;
            o.transient = a.transient;
            o.steps = a.steps;
            const auto t0 = std::chrono::steady_clock::now();
            if (!a.quiet) {
              auto last = std::make_shared<std::chrono::steady_clock::time_point>(t0);
              o.progress = [last, t0](int done, int total) {
                const auto now = std::chrono::steady_clock::now();
                if (now - *last < std::chrono::milliseconds(500)) return;
                *last = now;
                std::cerr << fmt::format("lyapunov: {:.1f} s, {} of {} steps\n",
                                         std::chrono::duration<double>(now - t0).count(), done,
                                         total);
              };
            }
            const LyapunovResult l = LyapunovExponents(*map, z0, o);
            ThrowIfInterrupted();
            std::cout << fmt::format("gaitcont {} — Lyapunov exponents of model {}\n\n",
                                     GAITCONT_VERSION, map->model_name());
            std::cout << fmt::format("walk      {} transient steps, then {} counted\n", o.transient,
                                     o.steps);
            if (!l.ok) {
              std::cout << fmt::format("\nno exponents: {}\n", l.message);
            } else {
              std::cout << "exponents (per step, natural log; exp = the multipliers' moduli "
                           "on a periodic gait)\n";
              for (double e : l.exponents) {
                std::cout << (std::isfinite(e)
                                  ? fmt::format("  {:+.12f}   exp = {:.12f}\n", e, std::exp(e))
                                  : fmt::format("  {:<15}   exp = 0 (a direction mapped to zero)\n",
                                                "-inf"));
              }
              if (!l.note.empty()) std::cout << fmt::format("note      {}\n", l.note);
              std::cout << fmt::format("largest   {:+.12f} ({})\n", l.largest(),
                                       l.largest() < 0 ? "the walk contracts onto its attractor"
                                                       : "not negative: no contraction (chaos "
                                                         "when the walk stays bounded)");
            }
            if (!a.json.empty()) WriteFileAtomically(a.json, LyapunovJson(*map, z0, o, l));
            return l.ok ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
