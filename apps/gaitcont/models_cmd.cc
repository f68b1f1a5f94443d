// gaitcont models: the models with their parameters, units and defaults, built-in and from
// plugins (--plugin).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/models.h"

namespace gaitcont::cli {

Command AddModelsCommand(CLI::App& app) {
  auto* sub =
      app.add_subcommand("models", "List the models with their parameters, units and defaults");
  auto name = std::make_shared<std::string>();
  sub->add_option("model", *name, "Only this model (default: all)");
  return {sub, [name]() {
            const auto models = ListModels();
            if (!name->empty() && std::none_of(models.begin(), models.end(),
                                               [&](const auto& m) { return m.name == *name; })) {
              std::string known;
              for (const auto& m : models) known += (known.empty() ? "" : ", ") + m.name;
              throw std::invalid_argument(
                  fmt::format("model: unknown model '{}': allowed {}", Printable(*name), known));
            }
            for (const auto& m : models) {
              if (!name->empty() && m.name != *name) continue;
              std::cout << fmt::format("{}\n  {}\n", m.name, m.description);
              if (m.origin != "built-in") std::cout << fmt::format("  plugin: {}\n", m.origin);
              std::cout << fmt::format("  section: {}\n  parameters:\n", m.section);
              // One row per parameter and choice, the columns as wide as their widest entry.
              std::vector<std::array<std::string, 5>> rows;
              for (const auto& p : m.parameters) {
                rows.push_back(
                    {p.name, p.unit, FormatDouble(p.default_value), p.RangeText(), p.description});
              }
              for (const auto& c : m.choices) {
                std::string vals;
                for (const auto& v : c.values) vals += (vals.empty() ? "" : "|") + v;
                rows.push_back({c.name, "-", c.values.front(), vals, c.description});
              }
              std::array<std::size_t, 4> width = {8, 8, 8, 24};  // at least these
              for (const auto& r : rows) {
                for (std::size_t k = 0; k < width.size(); ++k) {
                  width[k] = std::max(width[k], r[k].size());
                }
              }
              for (const auto& r : rows) {
                std::cout << fmt::format("    {:<{}} {:<{}} default {:<{}} {:<{}} {}\n", r[0],
                                         width[0], r[1], width[1], r[2], width[2], r[3], width[3],
                                         r[4]);
              }
              const MonitorInfo& mon = m.monitor;
              std::cout << fmt::format("  monitor: {} ({}{}): {}", mon.name, mon.symbol,
                                       mon.unit.empty() ? "" : fmt::format(", {}", mon.unit),
                                       mon.description);
              if (std::isfinite(mon.threshold)) {
                std::cout << fmt::format("; a usable gait keeps its minimum >= {}",
                                         FormatDouble(mon.threshold));
              }
              std::cout << "\n  failures:";
              for (std::size_t i = 0; i < m.failures.size(); ++i) {
                const StepOutcome& f = m.failures[i];
                std::cout << fmt::format("{} {} ({}: {})", i ? "," : "", f.name(),
                                         f.physical() ? "physical" : "numerical", f.description());
              }
              std::cout << "\n  design variables:";
              if (m.design_variables.empty()) std::cout << " none proposed (optimize --vars)";
              for (std::size_t i = 0; i < m.design_variables.size(); ++i) {
                const auto& v = m.design_variables[i];
                std::cout << fmt::format("{} {} in [{}, {}]", i ? "," : "", v.name,
                                         FormatDouble(v.lower), FormatDouble(v.upper));
              }
              std::cout << "\n\n";
            }
            return kExitOk;
          }};
}

}  // namespace gaitcont::cli
