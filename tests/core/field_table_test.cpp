#include "sim/core/field_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace millimap {
namespace {

struct Inner {
  int count = 2;
  std::vector<double> gains;
};

struct Outer {
  double rate = 1.0;
  bool on = true;
  Inner inner;
  Inner spare;
};

FieldTable<Inner> InnerFields() {
  return {Field("count", &Inner::count, Within("[]", 1, 8), "how many"),
          Field("gains", &Inner::gains, Within("[]", -360, 360), "dB",
                [](const Inner& i) { return !i.gains.empty(); })};
}

FieldTable<Outer> OuterFields() {
  return {Field("rate", &Outer::rate, Above(0, "Hz"), "rate, Hz"),
          Field("on", &Outer::on, AnyValue(), ""),
          Section("inner", &Outer::inner, InnerFields(), "the inner one"),
          Section("spare", &Outer::spare, InnerFields(), "checked only when on",
                  [](const Outer& o) { return o.on; })};
}

std::string ErrorOf(const Outer& o) {
  std::string error;
  EXPECT_FALSE(CheckFields(OuterFields(), o, &error));
  return error;
}

TEST(FieldRule, TextSaysTheRule) {
  EXPECT_EQ(Above(0).Text(), "must be > 0");
  EXPECT_EQ(AtLeast(0, "dB").Text(), "must be >= 0 dB");
  EXPECT_EQ(AtMost(0).Text(), "must be <= 0");
  EXPECT_EQ(Within("[)", 76, 81, "GHz").Text(), "must be in [76, 81) GHz");
  EXPECT_EQ(Within("(]", 0, 12500).Text(), "must be in (0, 12500]");
  EXPECT_EQ(PowerOfTwoAtLeast(8).Text(), "must be a power of two >= 8");
  EXPECT_EQ(Finite().Text(), "must be a finite number");
}

TEST(FieldRule, HoldsAtTheBoundsItSays) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Within("[)", 76, 81).Holds(76));
  EXPECT_FALSE(Within("[)", 76, 81).Holds(81));
  EXPECT_FALSE(Within("(]", 0, 1).Holds(0));
  EXPECT_TRUE(Within("(]", 0, 1).Holds(1));
  EXPECT_FALSE(Above(0).Holds(0));
  EXPECT_TRUE(AtLeast(0).Holds(0));
  EXPECT_FALSE(Above(0).Holds(nan));  // as !(x > 0) in the checks it replaces
  EXPECT_TRUE(AnyValue().Holds(nan));
  EXPECT_FALSE(Finite().Holds(INFINITY));
  EXPECT_TRUE(PowerOfTwoAtLeast(8).Holds(64));
  EXPECT_FALSE(PowerOfTwoAtLeast(8).Holds(48));
  EXPECT_FALSE(PowerOfTwoAtLeast(8).Holds(4));
  EXPECT_FALSE(PowerOfTwoAtLeast(8).Holds(8.5));
}

TEST(FieldTable, CheckNamesTheSectionAndKey) {
  Outer o;
  std::string error;
  EXPECT_TRUE(CheckFields(OuterFields(), o, &error)) << error;
  o.rate = 0;
  EXPECT_EQ(ErrorOf(o), "rate: must be > 0 Hz");
  o = Outer();
  o.inner.count = 9;
  EXPECT_EQ(ErrorOf(o), "inner.count: must be in [1, 8]");
  o = Outer();
  o.inner.gains = {0, 400};
  EXPECT_EQ(ErrorOf(o), "inner.gains: values must be in [-360, 360]");
  // The same table in another section names that section.
  o = Outer();
  o.spare.count = 0;
  EXPECT_EQ(ErrorOf(o), "spare.count: must be in [1, 8]");
  // A section not in use is not checked.
  o.on = false;
  EXPECT_TRUE(CheckFields(OuterFields(), o, &error)) << error;
}

TEST(FieldTable, SectionsReachTheirOwnMembers) {
  const FieldTable<Outer> table = OuterFields();
  Outer o;
  ASSERT_TRUE(table[2].section);
  const FieldEntry<Outer>& count = (*table[2].section)[0];
  EXPECT_EQ(count.key, "count");
  std::get<FieldAccess<Outer, int>>(count.ref)(o) = 5;
  EXPECT_EQ(o.inner.count, 5);
  EXPECT_EQ(o.spare.count, 2);
  const FieldEntry<Outer>& spare_count = (*table[3].section)[0];
  std::get<FieldAccess<Outer, int>>(spare_count.ref)(o) = 7;
  EXPECT_EQ(o.spare.count, 7);
  EXPECT_EQ(o.inner.count, 5);
}

TEST(FieldTable, InlinePrefixesTheKeys) {
  const FieldTable<Outer> flat = Join<Outer>({{Field("rate", &Outer::rate, AnyValue(), "")},
                                              Inline("inner_", &Outer::inner, InnerFields())});
  ASSERT_EQ(flat.size(), 3u);
  EXPECT_EQ(flat[1].key, "inner_count");
  Outer o;
  o.inner.count = 0;
  std::string error;
  EXPECT_FALSE(CheckFields(flat, o, &error));
  EXPECT_EQ(error, "inner_count: must be in [1, 8]");
}

}  // namespace
}  // namespace millimap
