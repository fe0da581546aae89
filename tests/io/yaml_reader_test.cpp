// The one YAML reader (src/io/yaml_reader.cpp): key checks, typed getters, and errors that carry
// their file, key path and line as data.
#include <gtest/gtest.h>

#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/yaml_reader.hpp"

namespace impnav::yaml {
namespace {

// Runs `f` and returns the Error it throws (fails the test when it throws nothing).
template <class F>
Error thrown(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "nothing thrown";
  return Error("");
}

TEST(YamlReader, UnknownKeyNamesFileKeyLineAndSuggestion) {
  const Reader r("f.yaml");
  const YAML::Node doc = YAML::Load("a: 1\nblock:\n  rnage: 2\n");
  const Map top(r, r.root(doc), {"a", "block"});
  const Error e = thrown([&] { Map(r, top.require("block", "a mapping"), {"range", "gain"}); });
  EXPECT_EQ(std::string(e.what()),
            "f.yaml: block.rnage: unknown key (did you mean 'range'?); expected one of: range, "
            "gain (line 3)");
  EXPECT_EQ(e.key(), "block.rnage");
  EXPECT_EQ(e.site().file, "f.yaml");
  EXPECT_EQ(e.site().line, 3);
  EXPECT_EQ(e.reason(), "unknown key (did you mean 'range'?); expected one of: range, gain");
}

TEST(YamlReader, DuplicateAndMissingKeys) {
  const Reader r("f.yaml");
  const Error dup = thrown([&] { Map(r, r.root(YAML::Load("{a: 1, a: 2}")), {"a"}); });
  EXPECT_NE(std::string(dup.what()).find("a: duplicate key"), std::string::npos) << dup.what();
  const Map m(r, r.root(YAML::Load("a: 1")), {"a", "b"});
  const Error missing = thrown([&] { m.require("b", "a number"); });
  EXPECT_EQ(missing.key(), "b");
  EXPECT_NE(std::string(missing.what()).find("f.yaml: b: missing; expected a number"),
            std::string::npos);
}

TEST(YamlReader, TypedGettersAreStrictAndCarryTheKeyPath) {
  const Reader r("f.yaml");
  const Map m(r, r.root(YAML::Load("x: '1.5'\ny: .nan\nz: -2\nb: yes\nl: [1, 2, x]\nk: rk5\n")),
              {"x", "y", "z", "b", "l", "k"});
  EXPECT_NE(std::string(thrown([&] { r.number(*m.get("x")); }).what())
                .find("x: must be a finite number, got \"1.5\" (a quoted string, not a number)"),
            std::string::npos);
  EXPECT_NE(std::string(thrown([&] { r.number(*m.get("y")); }).what()).find("NaN and infinity"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(r.number(*m.get("z")), -2.0);
  EXPECT_EQ(thrown([&] { r.number(*m.get("z"), Domain::positive); }).reason(),
            "must be a number > 0, got -2");
  EXPECT_EQ(thrown([&] { r.boolean(*m.get("b")); }).reason(), "must be true or false, got \"yes\"");
  const Error item = thrown([&] { r.numbers(*m.get("l"), 3, "elbow3", "numbers"); });
  EXPECT_EQ(item.key(), "l[2]");
  EXPECT_EQ(thrown([&] { r.choice(*m.get("k"), {"euler", "rk4"}); }).reason(),
            "must be one of euler | rk4, got \"rk5\" (did you mean 'rk4'?)");
}

TEST(YamlReader, SeparatorAndLabelsShapeTheMessageNotTheKey) {
  const Reader r("m.yaml", ": ");
  const Map top(r, r.root(YAML::Load("figures:\n  - {id: f, colour: red}\n")), {"figures"});
  const Value item = r.items(top.require("figures", "a list"))[0];
  const Error e = thrown([&] { Map(r, Reader::labelled(item, "f"), {"id"}); });
  EXPECT_NE(std::string(e.what()).find("m.yaml: figures[0] (f): colour: unknown key"),
            std::string::npos) << e.what();
  EXPECT_EQ(e.key(), "figures[0].colour");
}

TEST(YamlReader, OneDocumentOnly) {
  const Reader r("f.yaml");
  EXPECT_NE(std::string(thrown([&] { loadOneDocument(r, "a: 1\n---\nb: 2\n", "a scenario", "empty"); })
                            .what())
                .find("holds 2 YAML documents (separated by ---); a scenario is one"),
            std::string::npos);
  EXPECT_NE(std::string(thrown([&] { loadOneDocument(r, ",\n", "a scenario", "empty"); }).what())
                .find("malformed YAML: unexpected ','"),
            std::string::npos);
  EXPECT_EQ(thrown([&] { loadOneDocument(r, "# nothing\n", "a scenario", "it is empty"); }).reason(),
            "it is empty");
}

TEST(YamlReader, InputFilesMustBeRegularAndSmall) {
  const Error dir = thrown([] { readInputFile("/", "scenario file", 100); });
  EXPECT_EQ(dir.reason(), "is a directory");
  const Error dev = thrown([] { readInputFile("/dev/zero", "scenario file", 100); });
  EXPECT_EQ(dev.reason(), "is not a regular file");
  const Error missing = thrown([] { readInputFile("/nonexistent/x.yaml", "scenario file", 100); });
  EXPECT_NE(std::string(missing.what()).find("/nonexistent/x.yaml: cannot read the scenario file: "),
            std::string::npos);
}

}  // namespace
}  // namespace impnav::yaml
