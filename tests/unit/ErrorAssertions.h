#pragma once
// Error checks by id (docs/errors.md): a test asserts the cause through the id, so the words
// of a message can change without touching tests.
#include <gtest/gtest.h>

#include <string>

#include "core/ErrorId.h"

namespace td::test {

// Expects `message` to carry `id`; returns it without its " [id]" suffix, for tests that also
// check what the message names (the file, the line and column, the values it quotes).
inline std::string withoutId(const std::string& message, ErrorId id) {
  EXPECT_EQ(errorIdName(errorIdOf(message)), errorIdName(id)) << message;
  const std::string suffix = " [" + std::string(errorIdName(id)) + "]";
  if (message.size() >= suffix.size() &&
      message.compare(message.size() - suffix.size(), suffix.size(), suffix) == 0)
    return message.substr(0, message.size() - suffix.size());
  return message;
}

}  // namespace td::test
