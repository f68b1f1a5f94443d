// Results are written whole or not at all: to a temporary file beside the target, then
// renamed over it. After an interrupt request (sim/interrupt.h: Ctrl-C) nothing is written:
// the results of an interrupted computation are incomplete.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitcont {

// Throws std::invalid_argument "OPTION: cannot write PATH (reason)" when the file cannot be
// created there; checked before a long computation starts.
void CheckOutputPath(const std::string& path, std::string_view option);

// Thrown instead of writing a result once an interrupt was requested.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted: no results were written") {}
};

// Throws Interrupted when an interrupt was requested.
void ThrowIfInterrupted();

// Writes content to path atomically; throws std::runtime_error on an I/O failure and
// Interrupted (writing nothing) after an interrupt request.
void WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace gaitcont
