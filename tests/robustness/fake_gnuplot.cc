// A stand-in for gnuplot in tests: reads the script named by its argument, creates each file
// named by a `set output '...'` line (as gnuplot does before drawing), then, by the
// environment variable GAITCONT_FAKE_GNUPLOT: "fail" prints a message and exits 1, "hang"
// sleeps 20 s (SIGINT ends it), anything else exits 0.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

namespace {

// The value of a single-quoted gnuplot string starting at s[at] == '\'' ('' is a quote).
std::string SingleQuoted(const std::string& s, std::size_t at) {
  std::string out;
  for (std::size_t i = at + 1; i < s.size(); ++i) {
    if (s[i] == '\'') {
      if (i + 1 < s.size() && s[i + 1] == '\'') {
        out += '\'';
        ++i;
        continue;
      }
      break;
    }
    out += s[i];
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  std::ifstream script(argv[1]);
  std::string line;
  const std::string key = "set output '";
  while (std::getline(script, line)) {
    const std::size_t at = line.find(key);
    if (at != std::string::npos)
      std::ofstream(SingleQuoted(line, at + key.size() - 1)) << "partial";
  }
  const char* mode = std::getenv("GAITCONT_FAKE_GNUPLOT");
  const std::string m = mode ? mode : "";
  if (m == "fail") {
    std::cerr << "fake gnuplot: failure on purpose\n";
    return 1;
  }
  if (m == "hang") std::this_thread::sleep_for(std::chrono::seconds(20));
  return 0;
}
