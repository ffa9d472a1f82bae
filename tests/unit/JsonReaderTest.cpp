#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ErrorAssertions.h"
#include "core/Json.h"
#include "core/JsonReader.h"

namespace td {
namespace {

JsonValue parseOk(std::string_view text) {
  JsonValue v;
  std::string error;
  EXPECT_TRUE(parseJson(text, v, error, "t.json")) << error;
  return v;
}

// The error for `text`; fails the test when it parses.
std::string parseError(std::string_view text, const JsonParseOptions& options = {}) {
  JsonValue v;
  std::string error;
  EXPECT_FALSE(parseJson(text, v, error, "t.json", options)) << "parsed: " << text;
  return test::withoutId(error, ErrorId::JsonSyntax);
}

TEST(JsonReader, ParsesEveryTypeWithTypedAccessors) {
  const JsonValue v = parseOk(
      R"({"n": -12.5e1, "i": 42, "t": true, "f": false, "z": null, "s": "hi",
          "a": [1, [2, 3], {}], "o": {"k": "v"}})");
  ASSERT_TRUE(v.isObject());
  EXPECT_EQ(v.size(), 8u);
  EXPECT_DOUBLE_EQ(v.get("n").asNumber(), -125.0);
  EXPECT_TRUE(v.get("i").isInt());
  EXPECT_EQ(v.get("i").asInt(), 42);
  EXPECT_TRUE(v.get("t").asBool());
  EXPECT_TRUE(v.get("f").isBool());
  EXPECT_FALSE(v.get("f").asBool(true));
  EXPECT_TRUE(v.get("z").isNull());
  EXPECT_TRUE(v.has("z"));
  EXPECT_EQ(v.get("s").asString(), "hi");
  ASSERT_TRUE(v.get("a").isArray());
  EXPECT_EQ(v.get("a").size(), 3u);
  EXPECT_EQ(v.get("a")[1][1].asInt(), 3);
  EXPECT_TRUE(v.get("a")[2].isObject());
  EXPECT_EQ(v.get("o").get("k").asString(), "v");
  EXPECT_STREQ(v.get("o").typeName(), "an object");
}

TEST(JsonReader, MismatchesAndMissingKeysFallBackWithoutThrowing) {
  const JsonValue v = parseOk(R"({"s": "text", "n": 1.5, "big": 3e9})");
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_TRUE(v.get("missing").isNull());
  EXPECT_TRUE(v.get("missing").get("deeper")[7].isNull());
  EXPECT_EQ(v.get("s").asNumber(7.0), 7.0);
  EXPECT_EQ(v.get("n").asString(), "");
  EXPECT_EQ(v.get("n").asString("dflt"), "dflt");
  EXPECT_FALSE(v.get("n").isInt());
  EXPECT_EQ(v.get("n").asInt(-1), -1);
  EXPECT_FALSE(v.get("big").isInt());  // beyond int
  EXPECT_EQ(v.get("s").size(), 0u);
  EXPECT_TRUE(v.get("s").items().empty());
  EXPECT_TRUE(v.get("s").members().empty());
  EXPECT_TRUE(parseOk("[1e2]")[0].isInt());
}

TEST(JsonReader, MembersAndItemsKeepFileOrder) {
  const JsonValue v = parseOk(R"({"zebra": 1, "apple": 2, "mango": 3})");
  std::string order;
  for (const auto& [key, value] : v.members())
    order += key + "=" + std::to_string(value.asInt()) + " ";
  EXPECT_EQ(order, "zebra=1 apple=2 mango=3 ");
  const JsonValue a = parseOk("[3, 1, 2]");
  EXPECT_EQ(a.items()[0].asInt() * 100 + a.items()[1].asInt() * 10 + a.items()[2].asInt(), 312);
}

TEST(JsonReader, ValuesKnowTheirLineAndColumn) {
  const JsonValue v = parseOk("{\n  \"a\": [1,\n    \"x\"]\n}");
  EXPECT_EQ(v.line(), 1);
  EXPECT_EQ(v.column(), 1);
  EXPECT_EQ(v.get("a").line(), 2);
  EXPECT_EQ(v.get("a").column(), 8);
  EXPECT_EQ(v.get("a")[1].line(), 3);
  EXPECT_EQ(v.get("a")[1].column(), 5);
}

TEST(JsonReader, NumbersFollowTheGrammar) {
  const JsonValue v = parseOk("[0, -0, 0.5, 1E3, 1e+2, 2.5e-3, 12345678901234567890, 1e-400]");
  EXPECT_EQ(v[0].asNumber(), 0.0);
  EXPECT_TRUE(std::signbit(v[1].asNumber()));
  EXPECT_EQ(v[2].asNumber(), 0.5);
  EXPECT_EQ(v[3].asNumber(), 1000.0);
  EXPECT_EQ(v[4].asNumber(), 100.0);
  EXPECT_DOUBLE_EQ(v[5].asNumber(), 0.0025);
  EXPECT_DOUBLE_EQ(v[6].asNumber(), 1.2345678901234567e19);
  EXPECT_EQ(v[7].asNumber(), 0.0);  // underflow rounds to zero
  EXPECT_NE(parseError("[1e400]").find("too large"), std::string::npos);
  EXPECT_NE(parseError("[-1e309]").find("too large"), std::string::npos);
  EXPECT_NE(parseError("[01]").find("leading zeros"), std::string::npos);
  EXPECT_NE(parseError("[1.]").find("expected a digit after '.'"), std::string::npos);
  EXPECT_NE(parseError("[1e]").find("exponent"), std::string::npos);
  EXPECT_NE(parseError("[-]").find("after '-'"), std::string::npos);
  parseError("[+1]");
  parseError("[.5]");
  parseError("[0x10]");
  parseError("[NaN]");
  parseError("[Infinity]");
}

TEST(JsonReader, StringEscapesDecodeToUtf8) {
  const JsonValue v =
      parseOk(R"(["\"\\\/\b\f\n\r\t", "\u00e9\u20AC", "\uD83D\uDE00", "a\u0000b", "héllo €"])");
  EXPECT_EQ(v[0].asString(), "\"\\/\b\f\n\r\t");
  EXPECT_EQ(v[1].asString(), "\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(v[2].asString(), "\xF0\x9F\x98\x80");  // U+1F600 from its UTF-16 pair
  EXPECT_EQ(v[3].asString(), std::string("a\0b", 3));
  EXPECT_EQ(v[4].asString(), "h\xC3\xA9llo \xE2\x82\xAC");
}

TEST(JsonReader, BadStringsAreErrors) {
  EXPECT_NE(parseError(R"(["\uD83D"])").find("unpaired high surrogate"), std::string::npos);
  EXPECT_NE(parseError(R"(["\uD83Dx"])").find("unpaired high surrogate"), std::string::npos);
  EXPECT_NE(parseError(R"(["\uD83D\u0041"])").find("not a low surrogate"), std::string::npos);
  EXPECT_NE(parseError(R"(["\uDE00"])").find("unpaired low surrogate"), std::string::npos);
  EXPECT_NE(parseError(R"(["\u12G4"])").find("4 hex digits"), std::string::npos);
  EXPECT_NE(parseError(R"(["\x"])").find("invalid escape \\x"), std::string::npos);
  EXPECT_NE(parseError("[\"a\nb\"]").find("control character U+000A"), std::string::npos);
  EXPECT_NE(parseError("[\"abc").find("unterminated string (opened at 1:2)"), std::string::npos);
  // Invalid UTF-8: a stray continuation, an overlong '/', an encoded surrogate, beyond U+10FFFF.
  for (const char* bad : {"[\"\x80\"]", "[\"\xC0\xAF\"]", "[\"\xED\xA0\x80\"]",
                          "[\"\xF5\x80\x80\x80\"]", "[\"\xC3\"]"})
    EXPECT_NE(parseError(bad).find("invalid UTF-8"), std::string::npos) << bad;
}

TEST(JsonReader, ErrorsNameTheFileLineAndColumn) {
  EXPECT_EQ(parseError("{\n  \"a\": 1\n  \"b\": 2\n}"),
            "t.json:3:3: expected ',' or '}', found '\"'");
  EXPECT_EQ(parseError("[1, 2 3]"), "t.json:1:7: expected ',' or ']', found '3'");
  EXPECT_EQ(parseError("{\"a\" 1}"), "t.json:1:6: expected ':' after the key \"a\", found '1'");
  EXPECT_EQ(parseError("{1: 2}"), "t.json:1:2: expected a string key, found '1'");
  // Columns count characters, not bytes: é is two bytes.
  EXPECT_EQ(parseError("[\"\xC3\xA9\", x]"), "t.json:1:7: expected a value after ',', found 'x'");
  EXPECT_EQ(parseError(""), "t.json:1:1: expected a value, found the end of the input");
  EXPECT_EQ(parseError("  \n "), "t.json:2:2: expected a value, found the end of the input");
  EXPECT_EQ(parseError("[1] 2"), "t.json:1:5: unexpected '2' after the JSON value");
  EXPECT_EQ(parseError("{\"a\": 1, \"a\": 2}"), "t.json:1:10: duplicate key \"a\"");
}

TEST(JsonReader, CommonMistakesGetAHint) {
  EXPECT_NE(parseError("[1, 2,]").find("no trailing comma"), std::string::npos);
  EXPECT_NE(parseError("{\"a\": 1,}").find("no trailing comma"), std::string::npos);
  EXPECT_NE(parseError("[1, // two\n 2]").find("JSON has no comments"), std::string::npos);
  EXPECT_NE(parseError("{'a': 1}").find("double quotes"), std::string::npos);
  EXPECT_NE(parseError("[True]").find("found 'True'"), std::string::npos);
  EXPECT_NE(parseError("[nul]").find("found 'nul'"), std::string::npos);
  EXPECT_NE(parseError("[truex]").find("found 'truex'"), std::string::npos);
  EXPECT_NE(parseError("[\x01]").find("character U+0001"), std::string::npos);
  EXPECT_NE(parseError("[\xFF]").find("byte 0xFF (not UTF-8)"), std::string::npos);
}

TEST(JsonReader, DuplicateKeysAreFoundInLargeObjectsToo) {
  std::string text = "{";
  for (int i = 0; i < 100; ++i)
    text += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ", ";
  EXPECT_EQ(parseOk(text.substr(0, text.size() - 2) + "}").size(), 100u);
  EXPECT_NE(parseError(text + "\"k57\": 0}").find("duplicate key \"k57\""), std::string::npos);
}

TEST(JsonReader, DeepNestingIsAnErrorNotAStackOverflow) {
  const std::string deep(100000, '[');
  EXPECT_EQ(parseError(deep), "t.json:1:257: nesting deeper than 256 arrays and objects (json.depth)");
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  EXPECT_NE(parseError(objects).find("nesting deeper than 256"), std::string::npos);
  // Exactly at the limit is fine.
  const JsonValue v = parseOk(std::string(256, '[') + std::string(256, ']'));
  EXPECT_TRUE(v.isArray());
  JsonParseOptions shallow;
  shallow.maxDepth = 2;
  parseError("[[[]]]", shallow);
}

TEST(JsonReader, AByteOrderMarkIsSkipped) {
  EXPECT_EQ(parseOk("\xEF\xBB\xBF{\"a\": 1}").get("a").asInt(), 1);
  EXPECT_EQ(parseError("\xEF\xBB\xBF["),
            "t.json:1:2: expected a value, found the end of the input");
}

// Every truncation of a valid document fails cleanly (the whole one parses), and random bytes or
// random damage to a document never crash: the parser returns an error naming the input.
TEST(JsonReader, TruncatedAndGarbageInputFailsCleanly) {
  const std::string doc =
      R"({"objects": [{"name": "caf\u00e9 \uD83D\uDE00", "v": [1.5e3, -0, true, null]}],
          "x": {"y": "é\n"}})";
  for (size_t n = 0; n < doc.size(); ++n) {
    JsonValue v;
    std::string error;
    EXPECT_FALSE(parseJson(doc.substr(0, n), v, error, "cut.json")) << n;
    EXPECT_EQ(error.rfind("cut.json:", 0), 0u) << error;
  }
  parseOk(doc);
  uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  const std::string alphabet = "{}[]\",:.-+eE0123456789truefalsnl \\u\xC3\xA9\x80\xFF\n\t";
  for (int round = 0; round < 20000; ++round) {
    std::string text;
    if (round % 2) {
      text = doc;
      for (int k = 0; k < 3; ++k) text[next() % text.size()] = char(next());
    } else {
      const size_t len = next() % 40;
      for (size_t i = 0; i < len; ++i) text += alphabet[next() % alphabet.size()];
    }
    JsonValue v;
    std::string error;
    if (!parseJson(text, v, error, "fuzz.json")) {
      EXPECT_EQ(error.rfind("fuzz.json:", 0), 0u);
    }
  }
}

// What the engine's writer writes, the reader reads back unchanged.
TEST(JsonReader, ReadsWhatJsonWriterWrites) {
  std::string awkward = "quote \" backslash \\ tab \t nl \n bell \x07 \xC3\xA9";
  awkward += '\0';
  JsonWriter w;
  w.beginObject().field("s", std::string_view(awkward)).field("x", 0.1).field("n", int64_t(-7));
  w.key("a").beginArray().value(true).value(std::nan("")).endArray().endObject();
  const JsonValue v = parseOk(w.str());
  EXPECT_EQ(v.get("s").asString(), awkward);
  EXPECT_EQ(v.get("x").asNumber(), 0.1);
  EXPECT_EQ(v.get("n").asInt(), -7);
  EXPECT_TRUE(v.get("a")[0].asBool());
  EXPECT_TRUE(v.get("a")[1].isNull());  // NaN is written as null
}

TEST(JsonReader, ReadsFilesAndNamesThemInErrors) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "teardrop-json-tests";
  fs::create_directories(dir);
  const std::string good = (dir / "good.json").string(), bad = (dir / "bad.json").string();
  std::ofstream(good) << "{\"a\": [1, 2]}";
  std::ofstream(bad) << "{\n\"a\": [1 2]}";
  JsonValue v;
  std::string error;
  ASSERT_TRUE(readJsonFile(good, v, error)) << error;
  EXPECT_EQ(v.get("a")[1].asInt(), 2);
  EXPECT_FALSE(readJsonFile(bad, v, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::JsonSyntax), bad + ":2:9: expected ',' or ']', found '2'");
  EXPECT_FALSE(readJsonFile((dir / "missing.json").string(), v, error));
  EXPECT_NE(error.find("missing.json: cannot open"), std::string::npos) << error;
  EXPECT_FALSE(readJsonFile(dir.string(), v, error));  // a folder
  EXPECT_NE(error.find(dir.string()), std::string::npos) << error;
}

}  // namespace
}  // namespace td
