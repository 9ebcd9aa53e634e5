#include "tools/config/field_table_yaml.h"

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

enum class Shape { kRound, kSquare };

struct Part {
  int count = 2;
  std::vector<double> gains;
};

struct Thing {
  std::string name = "thing";
  double rate = 1.5;
  bool on = true;
  Shape shape = Shape::kRound;
  std::vector<int> order = {0, 2};
  std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, -2, 0.5}};
  Part part;
  Part spare;
  uint64_t seed = 18446744073709551615u;
  double low = 0, high = 1;
};

FieldTable<Part> PartFields() {
  return {Field("count", &Part::count, Within("[]", 1, 8), "how many"),
          Field("gains", &Part::gains, AnyValue(), "dB, when given",
                [](const Part& p) { return !p.gains.empty(); })};
}

FieldTable<Thing> ThingFields() {
  using T = Thing;
  return {
      Field("name", &T::name, AnyValue(), "what it is called"),
      Field("rate", &T::rate, Above(0, "Hz"), "rate, Hz (datasheet 1.5 Hz)"),
      Field("on", &T::on, AnyValue(), ""),
      EnumField("shape", &T::shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}}, "shape",
                "round or square"),
      Field("order", &T::order, AnyValue(), "indices"),
      Field("points", &T::points, AnyValue(), "[x, y, z] each"),
      Section("part", &T::part, PartFields(), "the part"),
      Section("spare", &T::spare, PartFields(), "written only when on",
              [](const T& t) { return t.on; }),
      Field("seed", &T::seed, AnyValue(), ""),
      Group<T>("range",
               {Field("low", &T::low, AnyValue(), ""), Field("high", &T::high, AnyValue(), "")},
               "T's own members"),
  };
}

// Reads `text` and checks the table's rules, as a loader does.
Thing Parse(const std::string& text) {
  const ConfigNode root = ConfigNode::FromString(text, "t.yaml");
  Thing t;
  ReadFields(root, ThingFields(), &t, {"other"});
  std::string error;
  if (!CheckFields(ThingFields(), t, &error)) FailAtKey(root, error);
  return t;
}

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { Parse(text); });
}

std::string Write(const Thing& t) {
  std::ostringstream s;
  WriteFields(s, ThingFields(), t);
  return s.str();
}

TEST(FieldTableYaml, WritesEveryKeyWithItsComment) {
  Thing t;
  t.part.gains = {0.5, -1};
  EXPECT_EQ(Write(t),
            "name: \"thing\"  # what it is called\n"
            "rate: 1.5  # rate, Hz (datasheet 1.5 Hz)\n"
            "on: true\n"
            "shape: round  # round or square\n"
            "order: [0, 2]  # indices\n"
            "points: [[0, 0, 0], [1, -2, 0.5]]  # [x, y, z] each\n"
            "part:  # the part\n"
            "  count: 2  # how many\n"
            "  gains: [0.5, -1]  # dB, when given\n"
            "spare:  # written only when on\n"
            "  count: 2  # how many\n"
            "seed: 18446744073709551615\n"
            "range:  # T's own members\n"
            "  low: 0\n"
            "  high: 1\n");
  t.on = false;
  EXPECT_EQ(Write(t).find("spare"), std::string::npos);
}

TEST(FieldTableYaml, ReadsWhatItWrites) {
  Thing t;
  t.name = "say \"hi\"";
  t.rate = 1.0 / 3.0;
  t.seed = 12345678901234567890u;
  t.high = 2.5e-300;
  t.on = false;
  t.shape = Shape::kSquare;
  t.order = {2, 1, 0};
  t.points = {{0.25, -3, 1e-3}};
  t.part.count = 7;
  t.part.gains = {1, 2, 3};
  const Thing back = Parse(Write(t));
  EXPECT_EQ(back.name, t.name);
  EXPECT_EQ(back.rate, t.rate);  // the shortest decimal that reads back bit for bit
  EXPECT_EQ(back.seed, t.seed);
  EXPECT_EQ(back.high, t.high);
  EXPECT_EQ(back.on, false);
  EXPECT_EQ(back.shape, Shape::kSquare);
  EXPECT_EQ(back.order, t.order);
  ASSERT_EQ(back.points.size(), 1u);
  EXPECT_EQ(back.points[0], t.points[0]);
  EXPECT_EQ(back.part.count, 7);
  EXPECT_EQ(back.part.gains, t.part.gains);
  EXPECT_EQ(Write(back), Write(t));
}

TEST(FieldTableYaml, AbsentKeysKeepTheirValues) {
  const Thing t = Parse("part:\n  count: 4\nother: 1\n");
  EXPECT_EQ(t.part.count, 4);
  EXPECT_EQ(t.spare.count, 2);
  EXPECT_EQ(t.name, "thing");
  EXPECT_EQ(t.points.size(), 2u);
}

TEST(FieldTableYaml, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(ErrorOf("rate: 2\npart:\n  cuont: 3\n"),
            "t.yaml:3: key 'part.cuont': unknown key; expected one of: count, gains");
  EXPECT_EQ(ErrorOf("rat: 2\n"),
            "t.yaml:1: key 'rat': unknown key; expected one of: name, rate, on, shape, order, "
            "points, part, spare, seed, range, other");
}

TEST(FieldTableYaml, ValueErrorsNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("name: x\nshape: oval\n"),
            "t.yaml:2: key 'shape': unknown shape 'oval'; expected round or square");
  EXPECT_EQ(ErrorOf("\n\nrate: fast\n"), "t.yaml:3: key 'rate': expected a number, got 'fast'");
  EXPECT_EQ(ErrorOf("points: [[0, 0, 0], [1, 2]]\n"),
            "t.yaml:1: key 'points[1]': expected [x, y, z]");
}

TEST(FieldTableYaml, RuleViolationNamesTheKeyItsLineAndTheRule) {
  EXPECT_EQ(ErrorOf("name: x\nrate: 0\n"), "t.yaml:2: key 'rate': must be > 0 Hz");
  EXPECT_EQ(ErrorOf("part:\n  gains: [1]\nspare:\n\n  count: 9\n"),
            "t.yaml:5: key 'spare.count': must be in [1, 8]");
}

TEST(FieldTableYaml, FailAtKeyFindsTheNearestLine) {
  const ConfigNode root =
      ConfigNode::FromString("a: 1\nlist:\n  - {x: 1}\n  - {x: 2,\n     y: 3}\n", "f.yaml");
  auto error_of = [&](const ConfigNode& node, const std::string& error) {
    try {
      FailAtKey(node, error);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(root, "list[1].y: too big"), "f.yaml:5: key 'list[1].y': too big");
  EXPECT_EQ(error_of(root, "key 'list[0]': odd"), "f.yaml:3: key 'list[0]': odd");
  // Not in the file: the line of its nearest ancestor there.
  EXPECT_EQ(error_of(root, "list[1].z: missing"), "f.yaml:4: key 'list[1].z': missing");
  EXPECT_EQ(error_of(root["list"], "[7].x: x"), "f.yaml:3: key 'list.[7].x': x");
  EXPECT_EQ(error_of(root["b"], "c: bad"), "f.yaml:1: key 'b.c': bad");
  // Looking up leaves the document as it was.
  EXPECT_EQ(root["list"].At(1)["y"].As<int>(), 3);
  EXPECT_EQ(root["a"].As<int>(), 1);
}

// A kind word switching a section on, required keys, an optional number and a point.
struct Blob {
  enum class Kind { kNone, kBox };
  Kind kind = Kind::kNone;
  std::optional<double> level;
  Eigen::Vector3d at{0, 0, 0};
  Part box;
};

FieldTable<Blob> BlobFields() {
  using B = Blob;
  return {
      Required(WordField<B>(
          "kind",
          {[](const B& b) { return std::string(b.kind == B::Kind::kBox ? "box" : "none"); },
           [](const std::string& w, B* b) {
             b->kind = w == "box" ? B::Kind::kBox : B::Kind::kNone;
             return w == "box" || w == "none";
           },
           "kind", "none or box"},
          "")),
      Field("level", &B::level, Above(0), "when given",
            [](const B& b) { return b.level.has_value(); }),
      Field("at", &B::at, Finite(), "m"),
      Required(Section("box", &B::box, PartFields(), "kind box only",
                       [](const B& b) { return b.kind == B::Kind::kBox; })),
  };
}

Blob ParseBlob(const std::string& text) {
  const ConfigNode root = ConfigNode::FromString(text, "b.yaml");
  Blob b;
  ReadFields(root, BlobFields(), &b);
  std::string error;
  if (!CheckFields(BlobFields(), b, &error)) FailAtKey(root, error);
  return b;
}

std::string BlobErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { ParseBlob(text); });
}

TEST(FieldTableYaml, RequiredKeysWhileInUse) {
  EXPECT_EQ(BlobErrorOf("at: [1, 2, 3]\n"), "b.yaml:1: key 'kind': is missing");
  EXPECT_EQ(BlobErrorOf("kind: none\n"), "");
  EXPECT_EQ(BlobErrorOf("kind: box\n"), "b.yaml:1: key 'box': is missing");
  EXPECT_EQ(ParseBlob("kind: box\nbox: {count: 3}\n").box.count, 3);
}

TEST(FieldTableYaml, OptionalNumbersAndPoints) {
  Blob b = ParseBlob("kind: none\nat: [1, -2, 0.5]\n");
  EXPECT_FALSE(b.level.has_value());
  EXPECT_EQ(b.at, Eigen::Vector3d(1, -2, 0.5));
  b = ParseBlob("kind: none\nlevel: 2.5\n");
  EXPECT_EQ(b.level, 2.5);
  EXPECT_EQ(BlobErrorOf("kind: none\nlevel: 0\n"), "b.yaml:2: key 'level': must be > 0");
  EXPECT_EQ(BlobErrorOf("kind: none\nat: [1, .inf, 0]\n"),
            "b.yaml:2: key 'at': values must be a finite number");
  EXPECT_EQ(BlobErrorOf("kind: none\nat: [1, 2]\n"), "b.yaml:2: key 'at': expected [x, y, z]");
  // Written and read back; an absent optional is left out.
  b.kind = Blob::Kind::kBox;
  b.at = {0.25, 1, -3};
  std::ostringstream s;
  WriteFields(s, BlobFields(), b);
  const Blob back = ParseBlob(s.str());
  EXPECT_EQ(back.level, 2.5);
  EXPECT_EQ(back.at, b.at);
  EXPECT_EQ(back.kind, Blob::Kind::kBox);
  b.level.reset();
  std::ostringstream t;
  WriteFields(t, BlobFields(), b);
  EXPECT_EQ(t.str().find("level"), std::string::npos);
  EXPECT_FALSE(ParseBlob(t.str()).level.has_value());
}

}  // namespace
}  // namespace millimap::config
