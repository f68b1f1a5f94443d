// The command line's own words for CLI11's parse errors: an unknown subcommand or option
// with the nearest name ("unknown subcommand 'gati' (did you mean 'gait'?)"), a flag given
// more often than it may be ("--for: given 2 times; allowed once").
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace gaitcont::cli {

// The candidate nearest to `word` by edit distance (a swap of two neighbours is one edit),
// when it is near enough to be a typing error (at most 2 edits, and at most half the word's
// length); empty otherwise.
std::string NearestName(const std::string& word, const std::vector<std::string>& candidates);

// The message for a parse error of `app` (the program) given `args` (argv without the
// program's name), without the "gaitcont: " in front.
std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& error,
                              const std::vector<std::string>& args);

// Throws std::invalid_argument naming the option when a numeric option of the parsed
// subcommand `sub` was given an empty value (`--from ''`, `--rtol=`), which CLI11 would read
// as 0, or one beyond double's range (`1e400`, `1e-400`: read as inf or 0).
void CheckNumberValues(const CLI::App& sub);

}  // namespace gaitcont::cli
