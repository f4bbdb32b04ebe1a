// The bounded JSON reader for text from outside the process (control socket, WebSocket):
// depth, value count and size are refused before a document that large is built.
#include <gtest/gtest.h>

#include <string>

#include "pneuma/base/json.hpp"

namespace {

std::string nested(std::size_t depth) {
  return R"({"op":"set","blocks":{"amp":{"k":)" + std::string(depth, '[') + "1" + std::string(depth, ']') + "}}}";
}

std::string refusal(const std::string& text, const pneuma::JsonLimits& limits = {}) {
  try {
    (void)pneuma::parse_json(text, limits, "the request");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(JsonLimits, DepthUpToTheLimitParsesAndOneMoreIsRefused) {
  // the set request's own three levels of objects count: 61 arrays inside reach depth 64
  const pneuma::Json ok = pneuma::parse_json(nested(61), {}, "the request");
  EXPECT_EQ(ok["blocks"]["amp"]["k"].size(), 1u);
  EXPECT_EQ(refusal(nested(62)), "the request nests deeper than 64 levels");
  EXPECT_EQ(refusal(nested(15000)), "the request nests deeper than 64 levels");
  EXPECT_EQ(refusal(nested(4), {.depth = 6}), "the request nests deeper than 6 levels");
  EXPECT_EQ(refusal(nested(3), {.depth = 6}), "");
}

TEST(JsonLimits, ValuesAndBytesAreBounded) {
  std::string many = "[";
  for (int i = 0; i < 1000; ++i) many += "[],";
  many += "0]";
  EXPECT_EQ(refusal(many, {.values = 1000}), "the request has more than 1000 values");
  EXPECT_EQ(refusal(many, {.values = 1002}), "");
  EXPECT_EQ(refusal(std::string(70000, ' ') + "{}"), "the request is 70002 bytes, more than the limit of 65536");
}

TEST(JsonLimits, NotJsonSaysWhereTheParserStopped) {
  const std::string why = refusal(R"({"op": "status",})");
  EXPECT_EQ(why, "the request is not JSON: byte 17: syntax error while parsing object key - unexpected '}'; "
                 "expected string literal");
}

TEST(JsonLimits, ANumberPastADoublesRangeIsARefusalNotALogicError) {
  // nlohmann reports it as out_of_range (a std::exception, not a runtime_error): a reader
  // that catches runtime_error only let it end the process
  EXPECT_EQ(refusal(R"({"op":"set","blocks":{"amp":{"k":1e999}}})"),
            "the request is not JSON pneuma reads: number overflow parsing '1e999'");
  EXPECT_EQ(refusal("8888e888"), "the request is not JSON pneuma reads: number overflow parsing '8888e888'");
  EXPECT_EQ(refusal(R"({"k": -1e999})"), "the request is not JSON pneuma reads: number overflow parsing '-1e999'");
}

}  // namespace
