#pragma once
// Internal: the strict scanner shared by the text readers (OBJ, OFF, ASCII PLY, ASCII STL).
//
// Conventions:
//   - Lines are counted from 1 and end at '\n'. '\r', '\t', '\v', '\f' and ' ' are blanks, so CRLF
//     files read exactly like LF files.
//   - A token ends at a blank, a newline or the end of the buffer. A number must fill its whole
//     token ("1.5x", "1e", "0x10" are errors), may start with '+', and must be finite (nan and inf
//     are rejected). Values too small for a double underflow to 0 or a subnormal; too large ones
//     are errors.
//   - Every failure throws std::runtime_error("<source>, line <n>: <what>").
//   - Line continuation (BasicTextScanner<true>, for OBJ files that have any): a '\\' directly
//     before a line end ("\\\n" or "\\\r\n") joins the next line to this one; it reads as a
//     blank, and line numbers still count physical lines. TextScanner = BasicTextScanner<false>
//     has none of these checks.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace geometrycentral {
namespace surface {
namespace io {

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool isSpace(char c) { return isBlank(c) || c == '\n'; }

// The length of the UTF-8 byte-order mark (EF BB BF) at the start of [data, data + size), 0 if
// there is none. Text readers skip it: editors and exporters on Windows write it.
inline size_t utf8BomLength(const char* data, size_t size) {
  return size >= 3 && static_cast<unsigned char>(data[0]) == 0xEF && static_cast<unsigned char>(data[1]) == 0xBB &&
                 static_cast<unsigned char>(data[2]) == 0xBF
             ? 3
             : 0;
}

// Whether the physical line that ends with the '\n' at `newline` (not the first byte of the
// buffer at `begin`) ends with a continuation backslash: "\\\n" or "\\\r\n".
inline bool continuesAfter(const char* begin, const char* newline) {
  const char* q = newline;
  if (q != begin && q[-1] == '\r') q--;
  return q != begin && q[-1] == '\\';
}
// If `p` starts a continuation ('\\' then "\n" or "\r\n"), the position after its '\n'; else p.
inline const char* skipContinuation(const char* p, const char* end) {
  if (p == end || *p != '\\') return p;
  const char* q = p + 1;
  if (q != end && *q == '\r') q++;
  return q != end && *q == '\n' ? q + 1 : p;
}

// "1 vertex", "3 vertices": a count and the noun in the matching number.
inline std::string countOf(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// A short, printable rendering of a token for error messages: quoted, at most 40 characters,
// non-printable bytes shown as \xNN.
std::string quoteToken(std::string_view token);

// Throws std::runtime_error("<source>, line <line>: <what>").
[[noreturn]] void throwLineError(const std::string& source, size_t line, const std::string& what);
// Throws std::runtime_error("<source>, byte offset <offset>: <what>").
[[noreturn]] void throwOffsetError(const std::string& source, size_t offset, const std::string& what);
// Throws std::runtime_error("<source>: <what>").
[[noreturn]] void throwFileError(const std::string& source, const std::string& what);

// Parses a double filling [first, last) exactly; false if it is not one finite number.
// Underflow gives 0 or a subnormal, as strtod does.
inline bool parseFiniteDouble(const char* first, const char* last, double& value) {
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') first++;
  std::from_chars_result r = std::from_chars(first, last, value, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range && r.ptr == last) {
    // from_chars reports underflow and overflow alike; strtod tells them apart.
    constexpr std::ptrdiff_t maxLength = 128;
    if (last - first > maxLength) return false;
    char copy[maxLength + 1];
    std::memcpy(copy, first, size_t(last - first));
    copy[last - first] = '\0';
    value = std::strtod(copy, nullptr);
    return std::isfinite(value);
  }
  return r.ec == std::errc() && r.ptr == last && std::isfinite(value);
}

// Parses a decimal integer of type Int filling [first, last) exactly (an optional sign, then
// digits); false on junk or overflow. A plain loop: much faster than from_chars for short indices.
template <typename Int>
bool parseInteger(const char* first, const char* last, Int& value) {
  static_assert(std::is_integral<Int>::value, "integer type expected");
  bool negative = false;
  if (first != last && (*first == '+' || *first == '-')) {
    negative = *first == '-';
    first++;
  }
  if (first == last) return false;
  constexpr unsigned long long maxMagnitude = std::numeric_limits<unsigned long long>::max();
  unsigned long long magnitude = 0;
  for (; first != last; first++) {
    unsigned digit = unsigned(*first) - unsigned('0');
    if (digit > 9) return false;
    if (magnitude > (maxMagnitude - digit) / 10) return false;
    magnitude = magnitude * 10 + digit;
  }
  if (negative) {
    if (!std::is_signed<Int>::value) return magnitude == 0 ? (value = 0, true) : false;
    // |min| = max + 1 for two's complement types.
    if (magnitude > static_cast<unsigned long long>(std::numeric_limits<Int>::max()) + 1) return false;
    value = static_cast<Int>(0 - magnitude);
    return true;
  }
  if (magnitude > static_cast<unsigned long long>(std::numeric_limits<Int>::max())) return false;
  value = static_cast<Int>(magnitude);
  return true;
}

template <bool Continuations>
class BasicTextScanner {
public:
  BasicTextScanner(const char* begin, const char* end, const std::string& source, size_t firstLine = 1)
      : begin_(begin), p_(begin), end_(end), source_(source), line_(firstLine) {}

  size_t line() const { return line_; }
  const char* position() const { return p_; }
  const char* end() const { return end_; }
  bool atEnd() const { return p_ == end_; }
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& what) const { throwLineError(source_, line_, what); }

  // Moves back to `p`, a position earlier on the current line.
  void rewindTo(const char* p) { p_ = p; }

  // ---- Line mode (OBJ, OFF)
  // Skips blanks (and line continuations, when enabled), never a newline.
  void skipBlanks() {
    while (true) {
      while (p_ != end_ && isBlank(*p_)) p_++;
      if (!continuation_ || p_ == end_ || *p_ != '\\') return;
      const char* next = skipContinuation(p_, end_);
      if (next == p_) return;
      p_ = next;
      line_++;
    }
  }
  // Skips blanks; true when nothing but (optionally) a '#' comment is left on this line.
  bool atLineEnd(bool hashComments) {
    skipBlanks();
    return p_ == end_ || *p_ == '\n' || (hashComments && *p_ == '#');
  }
  // Moves past the next '\n'; false (and at end) when there is none. With continuations enabled
  // and `followContinuations` (a record's line, not a comment line), past the '\n' that ends the
  // logical line.
  bool nextLine(bool followContinuations = true) {
    const bool follow = continuation_ && followContinuations;
    if (p_ != end_ && *p_ == '\n' && !(follow && continuesAfter(begin_, p_))) {
      p_++; // common case: the record was read up to its newline
      line_++;
      return true;
    }
    while (true) {
      const void* nl = std::memchr(p_, '\n', size_t(end_ - p_));
      if (nl == nullptr) {
        p_ = end_;
        return false;
      }
      p_ = static_cast<const char*>(nl) + 1;
      line_++;
      if (!follow || !continuesAfter(begin_, p_ - 1)) return true;
    }
  }

  // ---- Token mode (ASCII PLY, ASCII STL)
  // Skips blanks and newlines (counting lines); false at the end of the buffer.
  bool skipWhitespace() {
    while (p_ != end_ && isSpace(*p_)) {
      if (*p_ == '\n') line_++;
      p_++;
    }
    return p_ != end_;
  }

  // ---- Tokens. These start at the current position: skip blanks or whitespace first.
  // The characters up to the next blank/newline (empty at a line end). With continuations, a
  // '\\' that ends the line ends the token and is left for skipBlanks().
  std::string_view token() {
    const char* start = p_;
    while (p_ != end_ && !isSpace(*p_)) p_++;
    if (continuation_ && p_ != start && p_[-1] == '\\' && skipContinuation(p_ - 1, end_) != p_ - 1) p_--;
    return std::string_view(start, size_t(p_ - start));
  }

  // The next token on this line, which must be a finite number; `what` names it in errors.
  double lineDouble(const char* what) {
    skipBlanks();
    return finiteDouble(what);
  }
  // The next token on this line, which must be an integer of type Int.
  template <typename Int>
  Int lineInteger(const char* what) {
    skipBlanks();
    return integer<Int>(what);
  }

  // Fails unless the rest of this line holds only numbers (e.g. colour columns), blanks and an
  // optional comment; leaves the position at the line end.
  void skipNumbersToLineEnd(bool hashComments, const char* what) {
    while (!atLineEnd(hashComments)) finiteDouble(what);
  }
  // Fails unless the rest of this line is blank (or a comment).
  void expectLineEnd(bool hashComments, const char* what) {
    if (!atLineEnd(hashComments)) fail(std::string("unexpected ") + quoteToken(token()) + " " + what);
  }

  // Parses the token at the current position as a finite number.
  double finiteDouble(const char* what) {
    // Fast path: from_chars straight from the buffer, accepted when it ends at a separator.
    const char* q = p_;
    if (q != end_ && *q == '+' && end_ - q > 1 && q[1] != '-' && q[1] != '+') q++;
    double value;
    std::from_chars_result r = std::from_chars(q, end_, value, std::chars_format::general);
    const bool separated =
        r.ptr == end_ || isSpace(*r.ptr) || (continuation_ && skipContinuation(r.ptr, end_) != r.ptr);
    if (r.ec == std::errc() && separated && std::isfinite(value)) {
      p_ = r.ptr;
      return value;
    }
    // Slow path: the whole token, for underflow and for a precise message.
    const char* start = p_;
    std::string_view tok = token();
    if (tok.empty()) fail(std::string("missing ") + what);
    if (!parseFiniteDouble(start, p_, value)) {
      fail(std::string("invalid ") + what + " " + quoteToken(tok) +
           (looksNonFinite(tok) ? " (NaN and infinite values are rejected)" : " (not a finite number)"));
    }
    return value;
  }
  // Parses the token at the current position as an integer of type Int.
  template <typename Int>
  Int integer(const char* what) {
    const char* start = p_;
    std::string_view tok = token();
    Int value;
    if (tok.empty()) fail(std::string("missing ") + what);
    if (!parseInteger(start, p_, value)) {
      fail(std::string("invalid ") + what + " " + quoteToken(tok) + " (expected an integer" +
           (std::is_signed<Int>::value ? "" : " >= 0") + " that fits " + std::to_string(sizeof(Int) * 8) +
           " bits)");
    }
    return value;
  }

private:
  static bool looksNonFinite(std::string_view tok) {
    for (char c : tok) {
      char l = char(c | 0x20);
      if (l == 'n' || l == 'i') return true;
    }
    return false;
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& source_;
  size_t line_;
  static constexpr bool continuation_ = Continuations;
};

using TextScanner = BasicTextScanner<false>;

// Case-insensitive ASCII comparison.
inline bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); i++) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
