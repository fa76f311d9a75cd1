#include "granary/core/yaml_text.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../config_error_of.hpp"

namespace granary::core {
namespace {

using granary::testing::config_error_of;

TEST(YamlTextTest, ParsesAMapWhoseKeysAreDistinct) {
  const YAML::Node root = parse_yaml("a: 1\nb: {x: 1, y: 2}\nc: [{x: 1}, {x: 2}]\n", "x.yaml");
  EXPECT_EQ(root["a"].as<int>(), 1);
  EXPECT_EQ(root["b"]["y"].as<int>(), 2);
  EXPECT_EQ(root["c"].size(), 2u);
}

TEST(YamlTextTest, AKeyWrittenTwiceAtTheTopNamesItsLineAndTheFirst) {
  EXPECT_EQ(config_error_of([] { parse_yaml("seed: 1\nname: a\nseed: 2\n", "exp.yaml"); }),
            "exp.yaml:3: seed: key written twice (first at line 1); keep one");
}

TEST(YamlTextTest, AKeyWrittenTwiceInANestedMapOrAListItemNamesItsDottedPath) {
  EXPECT_EQ(config_error_of([] { parse_yaml("pipeline:\n  voxel_leaf_m: 0.1\n  voxel_leaf_m: 0.2\n", "e.yaml"); }),
            "e.yaml:3: pipeline.voxel_leaf_m: key written twice (first at line 2); keep one");
  EXPECT_EQ(config_error_of([] { parse_yaml("sensors:\n  - {name: a, name: b}\n", "e.yaml"); }),
            "e.yaml:2: sensors[0].name: key written twice (first at line 2); keep one");
}

TEST(YamlTextTest, TheSameKeyInSiblingMapsIsNoDuplicate) {
  EXPECT_NO_THROW(parse_yaml("a: {x: 1}\nb: {x: 1}\n", "x.yaml"));
}

TEST(YamlTextTest, ASyntaxErrorIsAConfigErrorWithItsLine) {
  EXPECT_EQ(config_error_of([] { parse_yaml("a: 1\nb: [1, 2\n", "bad.yaml"); }).rfind("bad.yaml:", 0), 0u);
  EXPECT_NE(config_error_of([] { parse_yaml("a: 1\nb: [1, 2\n", "bad.yaml"); }).find("invalid YAML"),
            std::string::npos);
}

TEST(YamlTextTest, ADocumentNestedTooDeeplyIsRefusedNotWalked) {
  const std::string deep = std::string(300, '[') + std::string(300, ']');
  EXPECT_NE(config_error_of([&] { parse_yaml(deep, "deep.yaml"); }).find("nested deeper than"), std::string::npos);
}

}  // namespace
}  // namespace granary::core
