// Parsing scenario texts in the io tests: the chain scenario a text gives, and the one Error a bad
// text gives. Uses GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"

namespace impnav::testsupport {

// The chain (arm from a file) scenario `yaml` parses to, read as if from the file `origin`.
inline ChainScenario chainScenarioOf(const std::string& yaml, const std::string& origin) {
  const AnyScenario any = parseScenario(yaml, origin);
  EXPECT_TRUE(std::holds_alternative<ChainScenario>(any));
  return std::get<ChainScenario>(any);
}

// Parsing `yaml` (as the file `origin`) throws one Error whose key() is `key` and whose message
// is "ORIGIN: KEY: ...REASON..." on one line.
inline void expectScenarioError(const std::string& yaml, const std::string& key, const std::string& reason,
                                const std::string& origin = "bad.yaml") {
  try {
    parseScenario(yaml, origin);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.key(), key) << m;
    EXPECT_EQ(m.rfind(origin + ": " + key + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(reason), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace impnav::testsupport
