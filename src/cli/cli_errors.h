#pragma once
// Errors of the command-line tool. Every failure reaches main() as an exception and is printed as
// one line "meshq: error: <message>" on stderr. Exit status: 2 for a wrong command line (unknown
// quantity, unsupported output type, a quantity the output type cannot hold), 1 for everything
// else (unreadable or malformed mesh, a quantity the library cannot compute on that mesh, an
// unwritable output).

#include <stdexcept>
#include <string>

namespace meshq {
namespace cli {

constexpr int exitRuntimeError = 1;
constexpr int exitUsageError = 2;

class UsageError : public std::runtime_error {
public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace cli
} // namespace meshq
