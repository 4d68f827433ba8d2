#include "text_format.h"

#include <cstdio>
#include <vector>

namespace meshq {
namespace cli {

std::string formatted(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  int length = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> buffer(size_t(length > 0 ? length : 0) + 1);
  std::vsnprintf(buffer.data(), buffer.size(), format, args);
  va_end(args);
  return std::string(buffer.data(), size_t(length > 0 ? length : 0));
}

std::string singleLine(const std::string& message) {
  std::string out;
  for (size_t i = 0; i < message.size(); i++) {
    char c = message[i];
    if (c == '\n' || c == '\r') {
      while (i + 1 < message.size() && (message[i + 1] == '\n' || message[i + 1] == '\r')) i++;
      if (i + 1 < message.size()) out += "; ";
    } else {
      out += c;
    }
  }
  return out;
}

std::string counted(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

} // namespace cli
} // namespace meshq
