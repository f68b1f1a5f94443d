// The libFuzzer entry points of the parameter parsers. Any input must end in a parsed result
// or std::invalid_argument (a message for the user); another exception, a crash, a hang or a
// sanitizer report is a bug the fuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
