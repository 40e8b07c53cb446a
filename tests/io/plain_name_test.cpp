#include <gtest/gtest.h>

#include "io/plain_name.hpp"

namespace mba {
namespace {

TEST(PlainName, OneWordOfLettersDigitsAndTheCharactersARuleAdds) {
  EXPECT_TRUE(is_plain_name("guard-1_b"));
  EXPECT_FALSE(is_plain_name(""));
  EXPECT_FALSE(is_plain_name("a b"));
  EXPECT_FALSE(is_plain_name("p(2)"));
  EXPECT_FALSE(is_plain_name("../x", {.also = "-_."}));
  EXPECT_FALSE(is_plain_name("..", {.also = "-_."})) << "a folder of its own";
  EXPECT_TRUE(is_plain_name("trial.2", {.also = "-_."}));
  EXPECT_FALSE(is_plain_name("trial.2"));
  EXPECT_FALSE(is_plain_name("abcd", {.longest = 3}));
  EXPECT_TRUE(is_plain_name("abc", {.longest = 3}));
  EXPECT_FALSE(is_plain_name("2p", {.letter_first = true}));
  EXPECT_FALSE(is_plain_name("Msg1", {.lowercase_only = true}));
  EXPECT_TRUE(is_plain_name("msg1", {.letter_first = true, .lowercase_only = true}));
  EXPECT_FALSE(is_plain_name("caf\xc3\xa9")) << "ASCII only";
}

}  // namespace
}  // namespace mba
