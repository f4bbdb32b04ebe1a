// The control socket's requests as the server reads them before it acts
// (parse_control_request): what each op takes, and an error a user can act on for
// anything else. The server's answers are these texts (tests/core/test_control_live.cpp
// runs them over the socket).
#include <gtest/gtest.h>

#include <string>

#include "pneuma/services/control_server.hpp"

namespace {

std::string refusal(const std::string& line) {
  try {
    (void)pneuma::parse_control_request(line);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ControlRequests, EachOpGivesItsChanges) {
  EXPECT_EQ(pneuma::parse_control_request(R"({"op": "status"})").op, "status");
  EXPECT_TRUE(pneuma::parse_control_request(R"({"op": "status"})").changes.empty());

  const auto swap = pneuma::parse_control_request(
      R"({"op": "swap", "block": "amp", "type": "basic.gain", "params": {"k": "2", "size": 1}, "library": "/x/l.so"})");
  ASSERT_EQ(swap.changes.size(), 1u);
  EXPECT_EQ(swap.changes[0].block, "amp");
  EXPECT_EQ(swap.changes[0].type, "basic.gain");
  EXPECT_EQ(swap.changes[0].library, "/x/l.so");
  ASSERT_TRUE(swap.changes[0].params.is_map());
  ASSERT_EQ(swap.changes[0].params.map.size(), 2u);
  EXPECT_EQ(swap.changes[0].params.map[1].second.scalar, "1");

  // "-" or no type: the same type; no params: an empty map
  const auto same = pneuma::parse_control_request(R"({"op": "swap", "block": "amp", "type": "-"})");
  EXPECT_EQ(same.changes.at(0).type, "");
  EXPECT_TRUE(same.changes.at(0).params.is_map());

  const auto set = pneuma::parse_control_request(R"({"op": "set", "blocks": {"a": {"k": 1}, "b": {"k": [1, 2]}}})");
  ASSERT_EQ(set.changes.size(), 2u);
  EXPECT_EQ(set.changes[0].block, "a");
  EXPECT_EQ(set.changes[1].block, "b");
  EXPECT_TRUE(set.changes[1].params.find("k")->is_seq());
}

TEST(ControlRequests, WhatIsWrongIsSaidWithWhatIsExpected) {
  EXPECT_NE(refusal("{\"op\": ").find("the request is not JSON: byte 8: "), std::string::npos) << refusal("{\"op\": ");
  EXPECT_NE(refusal("[1]").find("the request has no \"op\"; expected one JSON object per line"), std::string::npos);
  EXPECT_NE(refusal(R"({"op": 3})").find("has no \"op\""), std::string::npos);
  EXPECT_NE(refusal(R"({"op": "stop"})").find("unknown op 'stop'; expected"), std::string::npos);
  EXPECT_EQ(refusal(R"({"op": "swap"})"), "a swap names its \"block\"");
  EXPECT_EQ(refusal(R"({"op": "swap", "block": 1})"), "'block' must be a block name");
  EXPECT_EQ(refusal(R"({"op": "swap", "block": "a", "type": 2})"), "'type' must be LIB.TYPE or \"-\"");
  EXPECT_EQ(refusal(R"({"op": "swap", "block": "a", "params": [1]})"), "'params' must be an object of PARAM: VALUE");
  EXPECT_EQ(refusal(R"({"op": "swap", "block": "a", "params": {"k": null}})"),
            "'a.k' gives no value; give one (e.g. \"k\": 2)");
  EXPECT_EQ(refusal(R"({"op": "set", "blocks": {}})"),
            "a set names at least one block: {\"blocks\": {\"BLOCK\": {\"PARAM\": VALUE}}}");
  EXPECT_EQ(refusal(R"({"op": "set", "blocks": {"a": {}}})"),
            "set: the parameters of 'a' must be a non-empty object of PARAM: VALUE");
  EXPECT_EQ(refusal(R"({"op": "set", "blocks": {"a": {"k": 1, "j": null}}})"), "'a.j' gives no value; give one (e.g. \"j\": 2)");
}

}  // namespace
