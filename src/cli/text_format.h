#pragma once
// printf-style formatting into a std::string, for the tool's tables and messages.

#include <cstdarg>
#include <string>

namespace meshq {
namespace cli {

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

// One line: newlines in a (library) message become "; " so every error stays on one line.
std::string singleLine(const std::string& message);

// "1 face", "3 faces": n and the word for that count.
std::string counted(size_t n, const char* singular, const char* plural);

} // namespace cli
} // namespace meshq
