// The reports' JSON writer: escaping, non-finite numbers, exact round trips
// and layout.
#include "json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace willmore {
namespace {

TEST(JsonWriterTest, StringsAreEscaped) {
  EXPECT_EQ(JsonQuote("plain"), "\"plain\"");
  EXPECT_EQ(JsonQuote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(JsonQuote("line\nfeed\ttab\rreturn"),
            "\"line\\nfeed\\ttab\\rreturn\"");
  // Other control characters as \u00XX; bytes above 127 (UTF-8) as they are.
  EXPECT_EQ(JsonQuote(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(JsonQuote("Schr\xc3\xb6"
                      "der"),
            "\"Schr\xc3\xb6"
            "der\"");
}

TEST(JsonWriterTest, NonFiniteNumbersAreNull) {
  JsonWriter json;
  json.BeginArray()
      .Number(std::numeric_limits<double>::quiet_NaN())
      .Number(std::numeric_limits<double>::infinity())
      .Number(-std::numeric_limits<double>::infinity())
      .Number(1.5)
      .EndArray();
  EXPECT_EQ(json.text(), "[null,null,null,1.5]");
}

// 17 significant digits: every double reads back bit for bit.
TEST(JsonWriterTest, NumbersRoundTripExactly) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(1, 2);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int k = 0; k < 2000; ++k) {
    const double value =
        std::ldexp(mantissa(rng), exponent(rng)) * (k % 2 == 0 ? 1 : -1);
    JsonWriter json;
    json.Number(value);
    EXPECT_EQ(std::strtod(json.text().c_str(), nullptr), value) << json.text();
  }
  for (double value : {0.1, 1.0 / 3, 5e-324, 1.7976931348623157e308, 0.0}) {
    JsonWriter json;
    json.Number(value);
    EXPECT_EQ(std::strtod(json.text().c_str(), nullptr), value);
  }
}

TEST(JsonWriterTest, ObjectsArraysAndIndentation) {
  JsonWriter compact;
  compact.BeginObject()
      .Key("a")
      .Integer(1)
      .Key("b")
      .BeginArray()
      .Bool(true)
      .Null()
      .String("x")
      .EndArray()
      .Key("c")
      .BeginObject()
      .EndObject()
      .EndObject();
  EXPECT_EQ(compact.text(), "{\"a\":1,\"b\":[true,null,\"x\"],\"c\":{}}");
  JsonWriter pretty(2);
  pretty.BeginObject().Key("a").Integer(1).Key("b").Integer(2).EndObject();
  EXPECT_EQ(pretty.text(), "{\n  \"a\": 1,\n  \"b\": 2\n}");
}

}  // namespace
}  // namespace willmore
