// The real drone's stdin commands (without a transmitter): whole words, any
// case, spaces around allowed; anything else is not a command. "Disarm" must
// never read as "arm" (it once did: the old check searched for the substring).
#include <gtest/gtest.h>

#include <cstring>

#include "flight/onboard_flight.hpp"

using namespace momav::flight;

using momav::flight::StdinCommand;

namespace {
StdinCommand parse(const char* s) { return momav::flight::parse_stdin_command(s, std::strlen(s)); }
}  // namespace

TEST(StdinCommand, WholeWordsInAnyCase) {
  EXPECT_EQ(parse("arm"), StdinCommand::Arm);
  EXPECT_EQ(parse("ARM"), StdinCommand::Arm);
  EXPECT_EQ(parse("  Arm\r"), StdinCommand::Arm);
  EXPECT_EQ(parse("disarm"), StdinCommand::Disarm);
  EXPECT_EQ(parse("Disarm"), StdinCommand::Disarm);
  EXPECT_EQ(parse("DISARM "), StdinCommand::Disarm);
  EXPECT_EQ(parse("dIsArM"), StdinCommand::Disarm);
  EXPECT_EQ(parse("land"), StdinCommand::Land);
  EXPECT_EQ(parse("\tLAND"), StdinCommand::Land);
}

TEST(StdinCommand, NothingElseIsACommand) {
  for (const char* s : {"alarm", "arms", "armed", "disarmed", "please arm", "arm now", "disarm arm", "landing", "a rm",
                        "disar", "x"})
    EXPECT_EQ(parse(s), StdinCommand::Unknown) << s;
  EXPECT_EQ(parse(""), StdinCommand::None);
  EXPECT_EQ(parse("   \r"), StdinCommand::None);
}
