// Line and token helpers shared by the text format readers (internal).
#ifndef WILLMORE_SRC_TEXT_LINES_H_
#define WILLMORE_SRC_TEXT_LINES_H_

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace willmore {
namespace internal {

// Walks a text line by line; accepts LF, CRLF and lone CR endings.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  // Stores the next line without its ending; false at the end of the text.
  bool Next(std::string_view* line) {
    if (position_ >= text_.size()) return false;
    size_t end = position_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') {
      ++end;
    }
    *line = text_.substr(position_, end - position_);
    if (end < text_.size() && text_[end] == '\r') ++end;
    if (end < text_.size() && text_[end] == '\n') ++end;
    position_ = end;
    ++line_number_;
    return true;
  }
  int line_number() const { return line_number_; }
  // Byte offset just past the last line returned.
  size_t position() const { return position_; }

 private:
  std::string_view text_;
  size_t position_ = 0;
  int line_number_ = 0;
};

inline bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r' ||
         c == '\n';
}

// Splits on white space, dropping everything from `comment` on, into
// `tokens` (cleared first; its storage is reused from line to line).
inline void TokenizeInto(std::string_view line,
                         std::vector<std::string_view>* tokens,
                         char comment = '#') {
  tokens->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    if (i >= line.size() || line[i] == comment) break;
    size_t start = i;
    while (i < line.size() && !IsSpace(line[i]) && line[i] != comment) ++i;
    tokens->push_back(line.substr(start, i - start));
  }
}

inline std::vector<std::string_view> Tokenize(std::string_view line,
                                              char comment = '#') {
  std::vector<std::string_view> tokens;
  TokenizeInto(line, &tokens, comment);
  return tokens;
}

// Parses the whole token as a double (locale-independent); accepts "nan" and
// "inf" so that the validator can name non-finite coordinates.
inline bool ParseDouble(std::string_view token, double* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end;
}

inline bool ParseInteger(std::string_view token, long long* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end;
}

inline std::string Quote(std::string_view token) {
  std::string text(token.substr(0, 40));
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 32 ||
        static_cast<unsigned char>(c) > 126)
      c = '?';
  }
  return "'" + text + (token.size() > 40 ? "...'" : "'");
}

}  // namespace internal
}  // namespace willmore

#endif  // WILLMORE_SRC_TEXT_LINES_H_
