// Errors that structures/ raises (it knows no YAML) reach the user at the key's file:line:column,
// as app/'s own do (app::rethrow_located).
#include <gtest/gtest.h>

#include <string>

#include "app/scenario.hpp"
#include "app/yaml_reader.hpp"
#include "mdem/input_error.hpp"

namespace {

std::string error_of(const std::string& text) {
  try {
    mdem::app::load_scenario_text(text, "s.yaml");
  } catch (const mdem::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LocatedErrors, AStructureErrorNamesTheKeysLineAndColumn) {
  const std::string frame =
      "name: frame too narrow\n"
      "structure:\n"
      "  template: frame\n"
      "  span: 0.3 m\n"
      "  height: 2 m\n"
      "  column_width: 0.2 m\n"
      "  beam_depth: 0.3 m\n"
      "  thickness: 0.2 m\n"
      "  packing: {kind: triangular, diameter: 25 mm}\n"
      "materials: {concrete: c30.material.yaml}\n"
      "duration: 0.01 s\n";
  const std::string msg = error_of(frame);
  EXPECT_EQ(msg.rfind("s.yaml:4:9: structure.span: expected more than two column widths", 0), 0u) << msg;
}

TEST(LocatedErrors, AKeyNotInTheFileGetsTheDeepestPartThatIs) {
  const auto root = mdem::app::Node::load_string("a:\n  b: 1\n", "x.yaml");
  try {
    mdem::app::rethrow_located(root, mdem::InputError("a.c: too large"));
  } catch (const mdem::InputError& e) {
    EXPECT_STREQ(e.what(), "x.yaml:2:3: a.c: too large");
  }
  try {
    mdem::app::rethrow_located(root, mdem::InputError("packing.b: too large"), {{"packing", "a"}});
  } catch (const mdem::InputError& e) {
    EXPECT_STREQ(e.what(), "x.yaml:2:6: packing.b: too large");
  }
  try {
    mdem::app::rethrow_located(root, mdem::InputError("z: nowhere"));
  } catch (const mdem::InputError& e) {
    EXPECT_STREQ(e.what(), "x.yaml: z: nowhere");
  }
}

}  // namespace
