#include <gtest/gtest.h>

#include <sot/error.hpp>
#include <sot/pool.hpp>

#include "test_signals.hpp"

namespace sot {
namespace {

using test::errorOf;

Factory testFactory() {
  Factory f;
  f.add("Offset", "test", "y = x + 1",
        [](const std::string& n) { return std::make_unique<test::Offset>(n); });
  f.add("Clock", "test", "t",
        [](const std::string& n) { return std::make_unique<test::Clock>(n); });
  return f;
}

TEST(Pool, CreatesFindsAndRemovesEntities) {
  Factory f = testFactory();
  Pool pool;
  Entity& a = pool.create(f, "Offset", "a");
  EXPECT_EQ(a.className(), "Offset");
  EXPECT_EQ(a.doc(), "y = x + offset");  // the entity's own doc wins over the factory's
  EXPECT_EQ(pool.find("a"), &a);
  EXPECT_EQ(&pool.signal("a.y"), &a.signal("y"));
  pool.create(f, "Clock", "c");
  EXPECT_EQ(pool.size(), 2u);
  EXPECT_EQ(pool.entities().front(), &a);
  pool.remove("a");
  EXPECT_EQ(pool.find("a"), nullptr);
  EXPECT_EQ(pool.size(), 1u);
}

TEST(Pool, RefusesBadAndDuplicateNames) {
  Factory f = testFactory();
  Pool pool;
  pool.create(f, "Offset", "a");
  EXPECT_EQ(errorOf([&] { pool.create(f, "Offset", "a"); }), "an entity named 'a' already exists");
  EXPECT_NE(errorOf([&] { pool.create(f, "Offset", "a.b"); }).find("invalid entity name 'a.b'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { pool.create(f, "Offset", ""); }).find("invalid entity name ''"),
            std::string::npos);
  EXPECT_EQ(errorOf([&] { pool.create(f, "Nope", "n"); }),
            "unknown entity type 'Nope' (known types: Clock, Offset)");
  EXPECT_EQ(errorOf([&] { pool.remove("zz"); }), "no entity named 'zz'");
  EXPECT_EQ(pool.size(), 1u);
}

TEST(Pool, SignalPathErrorsSayWhatIsMissing) {
  Factory f = testFactory();
  Pool pool;
  pool.create(f, "Offset", "a");
  EXPECT_EQ(errorOf([&] { pool.signal("a"); }),
            "invalid signal name 'a': expected 'entity.signal'");
  EXPECT_EQ(errorOf([&] { pool.signal("b.y"); }), "no entity named 'b'");
  EXPECT_EQ(errorOf([&] { pool.signal("a.z"); }), "entity a has no signal 'z' (signals: x, y)");
}

TEST(Pool, DeletingAnEntityUnplugsItsConsumers) {
  Factory f = testFactory();
  Pool pool;
  pool.create(f, "Clock", "c");
  auto& withConstant = static_cast<test::Offset&>(pool.create(f, "Offset", "a"));
  auto& without = static_cast<test::Offset&>(pool.create(f, "Offset", "b"));
  withConstant.x.setConstant(10.0);
  pool.plug("c.value", "a.x");
  pool.plug("c.value", "b.x");
  EXPECT_EQ(withConstant.y(2), 3.0);
  pool.remove("c");
  EXPECT_EQ(withConstant.x.status(), SignalStatus::Constant);
  EXPECT_EQ(withConstant.y(3), 11.0);
  EXPECT_EQ(without.x.status(), SignalStatus::Unplugged);
  EXPECT_THROW(without.y.read(3), Error);
}

TEST(Pool, DeletingAConsumerDetachesItFromItsSource) {
  Factory f = testFactory();
  Pool pool;
  auto& c = static_cast<test::Clock&>(pool.create(f, "Clock", "c"));
  pool.create(f, "Offset", "a");
  pool.plug("c.value", "a.x");
  EXPECT_EQ(c.value.consumers().size(), 1u);
  pool.remove("a");
  EXPECT_TRUE(c.value.consumers().empty());
}

TEST(Pool, ClearingAGraphWithPlugsInBothDirectionsIsSafe) {
  Factory f = testFactory();
  auto pool = std::make_unique<Pool>();
  pool->create(f, "Offset", "a");
  pool->create(f, "Offset", "b");
  pool->create(f, "Offset", "c");
  pool->signal("a.x").setValue(Value(0.0));
  pool->plug("a.y", "b.x");
  pool->plug("b.y", "c.x");
  pool->remove("b");
  pool->plug("c.y", "a.x");
  pool.reset();
  SUCCEED();
}

}  // namespace
}  // namespace sot
