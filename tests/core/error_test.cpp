#include "core/error.hpp"

#include <gtest/gtest.h>

// Exit codes are an interface to batch systems and Make; they must never be renumbered.
TEST(ExitCodes, AreStable) {
  EXPECT_EQ(static_cast<int>(gs::Exit::usage), 1);
  EXPECT_EQ(static_cast<int>(gs::Exit::bad_input), 2);
  EXPECT_EQ(static_cast<int>(gs::Exit::numerical), 3);
  EXPECT_EQ(static_cast<int>(gs::Exit::io), 4);
  EXPECT_EQ(static_cast<int>(gs::Exit::interrupted), 5);
  EXPECT_EQ(gs::InputError("x").code(), gs::Exit::bad_input);
}
