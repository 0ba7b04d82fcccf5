// A minimal streaming JSON writer for the reports.
//
// Numbers are written with 17 significant digits, so that every double
// reads back exactly; NaN and infinities, which JSON lacks, become null.
#ifndef WILLMORE_JSON_WRITER_H_
#define WILLMORE_JSON_WRITER_H_

#include <string>
#include <vector>

namespace willmore {

class JsonWriter {
 public:
  // `indent` > 0 pretty-prints with that many spaces per level.
  explicit JsonWriter(int indent = 0) : indent_(indent) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // Inside an object: the key of the next value.
  JsonWriter& Key(const std::string& key);
  JsonWriter& String(const std::string& value);
  JsonWriter& Number(double value);
  JsonWriter& Integer(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  const std::string& text() const { return text_; }

 private:
  void BeforeValue();
  void NewLine();
  void Close(char bracket);

  int indent_;
  std::string text_;
  // Per open container: whether it already holds an element.
  std::vector<bool> has_element_;
  bool after_key_ = false;
};

// `value` as a JSON string literal, quotes included.
std::string JsonQuote(const std::string& value);

}  // namespace willmore

#endif  // WILLMORE_JSON_WRITER_H_
