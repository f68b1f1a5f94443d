// gaitcont models: the models with their parameters, units and defaults, built-in and from
// plugins (--plugin).
#include <fmt/format.h>

#include <iostream>

#include "common.h"
#include "gaitcont/models.h"

namespace gaitcont::cli {

Command AddModelsCommand(CLI::App& app) {
  auto* sub =
      app.add_subcommand("models", "List the models with their parameters, units and defaults");
  return {sub, []() {
            for (const auto& m : ListModels()) {
              std::cout << fmt::format("{}\n  {}\n", m.name, m.description);
              if (m.origin != "built-in") std::cout << fmt::format("  plugin: {}\n", m.origin);
              std::cout << fmt::format("  section: {}\n  parameters:\n", m.section);
              for (const auto& p : m.parameters) {
                std::cout << fmt::format("    {:<8} {:<8} default {:<8} {:<24} {}\n", p.name,
                                         p.unit, FormatDouble(p.default_value), p.RangeText(),
                                         p.description);
              }
              for (const auto& c : m.choices) {
                std::string vals;
                for (const auto& v : c.values) vals += (vals.empty() ? "" : "|") + v;
                std::cout << fmt::format("    {:<8} {:<8} default {:<8} {:<24} {}\n", c.name, "-",
                                         c.values.front(), vals, c.description);
              }
              std::cout << "\n";
            }
            return kExitOk;
          }};
}

}  // namespace gaitcont::cli
