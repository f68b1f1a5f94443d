// One record of the CSV files the tool writes (private to lib/src/io): fields split at commas
// outside double quotes, "" inside quotes standing for one quote (branch_output.cc's Quote).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace gaitcont::internal {

inline std::vector<std::string> SplitCsvRecord(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

// The index of the column `name` in a header, -1 when it has none.
inline int ColumnIndex(const std::vector<std::string>& cols, const std::string& name) {
  const auto it = std::find(cols.begin(), cols.end(), name);
  return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
}

}  // namespace gaitcont::internal
