#include <gtest/gtest.h>

#include <sot/log.hpp>
#include <string>
#include <vector>

namespace sot {
namespace {

TEST(Logger, FiltersByLevelAndKeepsOrder) {
  Logger log(8);
  log.setLevel(LogLevel::Info);
  EXPECT_FALSE(log.log(LogLevel::Debug, 1, "hidden"));
  EXPECT_TRUE(log.log(LogLevel::Info, 2, "tick %d", 2));
  EXPECT_TRUE(log.log(LogLevel::Error, 3, "value %.2f", 1.5));
  std::vector<std::string> lines;
  log.drain([&](const LogRecord& r) {
    lines.push_back(std::string(logLevelName(r.level)) + "@" + std::to_string(r.tick) + " " +
                    r.text);
  });
  EXPECT_EQ(lines, (std::vector<std::string>{"info@2 tick 2", "error@3 value 1.50"}));
}

TEST(Logger, TruncatesLongMessages) {
  Logger log(2);
  std::string longText(1000, 'x');
  log.log(LogLevel::Warning, 0, "%s", longText.c_str());
  log.drain(
      [](const LogRecord& r) { EXPECT_EQ(std::string(r.text).size(), LogRecord::kTextSize - 1); });
}

TEST(Logger, DropsAndCountsWhenFull) {
  Logger log(4);
  for (int i = 0; i < 10; ++i) log.log(LogLevel::Info, i, "%d", i);
  EXPECT_EQ(log.dropped(), 6u);
  EXPECT_EQ(log.drain([](const LogRecord&) {}), 4u);
  EXPECT_TRUE(log.log(LogLevel::Info, 11, "again"));
}

}  // namespace
}  // namespace sot
