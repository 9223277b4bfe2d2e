// The one JSON writer (io/Json.hpp): escaping, numbers and the pretty printer, checked by reading
// the output back with a JSON reader (yaml-cpp reads JSON).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "trellis/io/Json.hpp"

using namespace trellis;

TEST(Json, StringsEscapeQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(jsonString(std::string("t\tn\n\x01", 5)), "\"t\\u0009n\\u000a\\u0001\"");
  EXPECT_EQ(jsonString("\xc3\xa9"), "\"\xc3\xa9\"");  // UTF-8 passes through
  const std::string nasty = "q\"uote\\ tab\t nl\n bell\x07 end";
  EXPECT_EQ(YAML::Load(jsonString(nasty)).as<std::string>(), nasty);
}

TEST(Json, NumbersNeverNegativeZeroOrNaN) {
  EXPECT_EQ(jsonNumber(-0.0), "0");
  EXPECT_EQ(jsonNumber(1.5), "1.5");
  EXPECT_EQ(jsonNumber(0.1), "0.1");
  EXPECT_EQ(jsonNumber(123456789.0), "123456789");
  EXPECT_EQ(jsonNumber(std::nan("")), "null");
  EXPECT_EQ(jsonFixed(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(jsonFixed(std::nullopt, 3), "null");
  EXPECT_EQ(jsonFixed(std::numeric_limits<double>::infinity(), 3), "null");
}

TEST(Json, WriterNestsAndReadsBack) {
  JsonWriter json;
  json.beginObject().text("name", "x\"y").count("n", 3).number("f", 0.25, 2).number("u", std::nullopt);
  json.beginArray("list").text("", "a").text("", "b").end();
  json.beginObject("empty").end();
  json.boolean("ok", true).end();
  const std::string text = json.str();
  EXPECT_EQ(text,
            "{\n  \"name\": \"x\\\"y\",\n  \"n\": 3,\n  \"f\": 0.25,\n  \"u\": null,\n  \"list\": [\n    \"a\",\n"
            "    \"b\"\n  ],\n  \"empty\": {},\n  \"ok\": true\n}\n");
  const YAML::Node read = YAML::Load(text);
  EXPECT_EQ(read["name"].as<std::string>(), "x\"y");
  EXPECT_EQ(read["list"][1].as<std::string>(), "b");
  EXPECT_TRUE(read["u"].IsNull());
}
