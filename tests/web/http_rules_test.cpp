#include <gtest/gtest.h>

#include <http_rules.hpp>

namespace sot::web {
namespace {

TEST(HttpRules, HostAndOriginAreTheServersOwn) {
  const Origins loop = Origins::forServer("127.0.0.1", 8080, true, {"https://proxy.example"});
  for (const char* h : {"127.0.0.1:8080", "localhost:8080", "LocalHost:8080", "[::1]:8080"}) {
    EXPECT_TRUE(loop.hostAllowed(h)) << h;
  }
  for (const char* h :
       {"127.0.0.1", "127.0.0.1:8081", "evil.example:8080", "", "localhost.evil:8080"}) {
    EXPECT_FALSE(loop.hostAllowed(h)) << h;
  }
  EXPECT_TRUE(loop.originAllowed(""));
  EXPECT_TRUE(loop.originAllowed("http://localhost:8080"));
  EXPECT_TRUE(loop.originAllowed("https://proxy.example"));
  for (const char* o : {"http://evil.example", "http://localhost:8081", "null",
                        "https://localhost:8080", "http://127.0.0.1:8080.evil.example"}) {
    EXPECT_FALSE(loop.originAllowed(o)) << o;
  }
  const Origins lan = Origins::forServer("192.168.1.5", 80, false, {});
  EXPECT_TRUE(lan.hostAllowed("192.168.1.5:80"));
  EXPECT_FALSE(lan.hostAllowed("localhost:80")) << "bound elsewhere, loopback names are foreign";
}

TEST(HttpRules, BoundToEveryInterfaceAnyNameWithThePortAndItsOwnOrigin) {
  const Origins any = Origins::forServer("0.0.0.0", 8080, false, {});
  EXPECT_TRUE(any.hostAllowed("192.168.1.5:8080"));
  EXPECT_TRUE(any.hostAllowed("robot.local:8080"));
  EXPECT_FALSE(any.hostAllowed("robot.local:8081"));
  EXPECT_FALSE(any.hostAllowed(":8080"));
  EXPECT_TRUE(any.originAllowed("http://robot.local:8080", "robot.local:8080"));
  EXPECT_FALSE(any.originAllowed("http://evil.example", "robot.local:8080"));
  EXPECT_FALSE(any.originAllowed("http://robot.local:8080", "other.local:8080"));
  EXPECT_TRUE(isLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(isLoopbackAddress("127.1.2.3"));
  EXPECT_TRUE(isLoopbackAddress("::1"));
  EXPECT_FALSE(isLoopbackAddress("0.0.0.0"));
  EXPECT_TRUE(isWildcardAddress("::"));
}

TEST(HttpRules, TokensFromHeadersAndQueries) {
  EXPECT_EQ(bearerToken("Bearer abc"), "abc");
  EXPECT_EQ(bearerToken("bearer  abc "), "abc");
  EXPECT_EQ(bearerToken("Basic abc"), "");
  EXPECT_EQ(bearerToken("Bearer"), "");
  EXPECT_EQ(queryValue("a=1&token=t%20k&b", "token"), std::optional<std::string>("t k"));
  EXPECT_EQ(queryValue("b&a=1", "b"), std::optional<std::string>(""));
  EXPECT_FALSE(queryValue("tokens=1", "token").has_value());
  EXPECT_FALSE(queryValue("token=%zz", "token").has_value());
  EXPECT_FALSE(percentDecode("%00").has_value());
  EXPECT_FALSE(percentDecode("%4").has_value());
  EXPECT_EQ(percentDecode("a+b%2F"), std::optional<std::string>("a+b/"));
}

TEST(HttpRules, StaticPathsStayInsideTheRoot) {
  EXPECT_EQ(staticFilePath("/srv", "/"), std::optional<std::string>("/srv/index.html"));
  EXPECT_EQ(staticFilePath("/srv", "/js/app.js?v=2"), std::optional<std::string>("/srv/js/app.js"));
  EXPECT_EQ(staticFilePath("/srv", "/js/"), std::optional<std::string>("/srv/js/index.html"));
  for (const char* bad : {"/..", "/../etc/passwd", "/%2e%2e/x", "/a/%2E%2E/%2E%2E/x",
                          "/.git/config", "/a//b", "/a\\b", "/%5c..", "/%00", "x", "", "/a/./b"}) {
    EXPECT_FALSE(staticFilePath("/srv", bad).has_value()) << bad;
  }
  EXPECT_STREQ(contentType("/srv/index.html"), "text/html; charset=utf-8");
  EXPECT_STREQ(contentType("a.JS"), "text/javascript; charset=utf-8");
  EXPECT_STREQ(contentType("robot.urdf"), "application/xml");
  EXPECT_STREQ(contentType("blob"), "application/octet-stream");
}

TEST(HttpRules, TheWriteBudgetRefillsAtItsRate) {
  WriteBudget b(10.0, 3.0);
  const std::int64_t t0 = 1'000'000'000;
  EXPECT_TRUE(b.take(t0));
  EXPECT_TRUE(b.take(t0));
  EXPECT_TRUE(b.take(t0));
  EXPECT_FALSE(b.take(t0)) << "burst of 3 used";
  EXPECT_FALSE(b.take(t0 + 50'000'000)) << "half a token after 50 ms";
  EXPECT_TRUE(b.take(t0 + 150'000'000)) << "one token after 100 ms more";
  EXPECT_TRUE(b.take(t0 + 10'000'000'000));
  EXPECT_TRUE(b.take(t0 + 10'000'000'000));
  EXPECT_TRUE(b.take(t0 + 10'000'000'000));
  EXPECT_FALSE(b.take(t0 + 10'000'000'000)) << "never more than the burst";
}

TEST(HttpRules, HttpClientsHaveABudgetEachByAddress) {
  HttpBudgets budgets(1.0, 2.0);
  const std::int64_t t0 = 1'000'000'000;
  EXPECT_TRUE(budgets.take("10.0.0.1", t0));
  EXPECT_TRUE(budgets.take("10.0.0.1", t0));
  EXPECT_FALSE(budgets.take("10.0.0.1", t0)) << "burst of 2 used";
  EXPECT_TRUE(budgets.take("10.0.0.2", t0)) << "another address has its own";
  EXPECT_TRUE(budgets.take("10.0.0.1", t0 + 1'000'000'000)) << "one token after a second";
  EXPECT_FALSE(budgets.take("10.0.0.1", t0 + 1'000'000'000));
}

}  // namespace
}  // namespace sot::web
