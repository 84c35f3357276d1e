// The config schema (dusk/schema.h): defaults from the struct, reading with ranges and locations,
// optional and required keys, groups and lists, docs and JSON Schema from the same declarations.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <functional>
#include <optional>

#include "dusk/error.h"
#include "dusk/gen/registry.h"
#include "dusk/schema.h"

namespace dusk {
namespace {

using ::testing::HasSubstr;

struct Inner {
  double speed = 2.5;
  int count = 3;
};

struct Outer {
  enum class Mode { kFast, kSlow };
  int size = 64;
  float ratio = 0.85f;
  std::optional<double> limit;
  Mode mode = Mode::kSlow;
  std::string name = "a";
  std::array<float, 3> color{0.1f, 0.2f, 0.3f};
  bool extra = false;
  double extra_amount = 1;
  Inner inner;
  Inner when_on{9, 9};
  std::vector<Inner> items;
};

const Schema<Outer>& outerSchema() {
  static const Schema<Inner> inner = Schema<Inner>()
                                          .number("speed", &Inner::speed, 0, 10, "m/s", "how fast")
                                          .integer("count", &Inner::count, 1, 5, "", "how many")
                                          .check([](const ConfigMap& map, Inner& i) {
                                            if (i.count == 4) throw map.error("count", "not 4");
                                          });
  static const Schema<Outer> schema = Schema<Outer>()
                                          .integer("size", &Outer::size, 16, 1024, "texels", "edge")
                                          .number("ratio", &Outer::ratio, 0, 1, "", "a float member")
                                          .number("limit", &Outer::limit, 0, 100, "m", "optional: off when absent")
                                          .choice("mode", &Outer::mode,
                                                  std::vector<std::pair<std::string, Outer::Mode>>{{"fast", Outer::Mode::kFast},
                                                                                                   {"slow", Outer::Mode::kSlow}},
                                                  "speed mode")
                                          .string("name", &Outer::name, "a name")
                                          .numbers("color", &Outer::color, 0, 1, "", "a colour")
                                          .boolean("extra", &Outer::extra, "turns extra_amount on")
                                          .number("extra_amount", &Outer::extra_amount, 0, 5, "", "only with extra")
                                          .onlyWith("extra")
                                          .group("inner", &Outer::inner, inner, "a required group")
                                          .optionalGroup("when_on", &Outer::when_on, inner, "an optional group", Inner{})
                                          .list("items", &Outer::items, inner, "a list");
  return schema;
}

ConfigDocument doc(const std::string& text) { return loadConfigString(text, "s.yaml"); }

Outer readOuter(const std::string& text) {
  ConfigDocument d = doc(text);
  ConfigMap root = ConfigMap::root(d);
  Outer o;
  outerSchema().read(root, o);
  root.finish();
  return o;
}

std::string errorOf(const std::string& text) {
  try {
    readOuter(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}

constexpr const char* kMinimal = "inner: {}\nitems: []\n";

TEST(Schema, AbsentKeysKeepTheStructsDefaults) {
  const Outer o = readOuter(kMinimal);
  EXPECT_EQ(o.size, 64);
  EXPECT_FLOAT_EQ(o.ratio, 0.85f);
  EXPECT_FALSE(o.limit.has_value());
  EXPECT_EQ(o.mode, Outer::Mode::kSlow);
  EXPECT_EQ(o.when_on.count, 9);  // absent optional group: untouched
  EXPECT_TRUE(o.items.empty());
}

TEST(Schema, ReadsEveryKindOfKey) {
  const Outer o = readOuter(
      "size: 128\nratio: 0.5\nlimit: 7\nmode: fast\nname: b\ncolor: [1, 0, 0.5]\nextra: true\nextra_amount: 2\n"
      "inner: {speed: 1}\nwhen_on: {count: 2}\nitems: [{count: 1}, {speed: 3, count: 5}]\n");
  EXPECT_EQ(o.size, 128);
  EXPECT_FLOAT_EQ(o.ratio, 0.5f);
  EXPECT_EQ(o.limit, 7.0);
  EXPECT_EQ(o.mode, Outer::Mode::kFast);
  EXPECT_EQ(o.name, "b");
  EXPECT_FLOAT_EQ(o.color[2], 0.5f);
  EXPECT_EQ(o.extra_amount, 2.0);
  EXPECT_EQ(o.inner.speed, 1.0);
  EXPECT_EQ(o.inner.count, 3);
  // A present optional group starts from when_present (Inner{}), not from the member's value.
  EXPECT_EQ(o.when_on.speed, 2.5);
  EXPECT_EQ(o.when_on.count, 2);
  ASSERT_EQ(o.items.size(), 2u);
  EXPECT_EQ(o.items[1].speed, 3.0);
}

TEST(Schema, ErrorsNameTheKeyPathAndLocation) {
  EXPECT_EQ(errorOf("size: 8\ninner: {}\nitems: []\n"), "s.yaml:1:7: size: expected an integer in 16..1024, got 8");
  EXPECT_THAT(errorOf("inner: {}\nitems: []\nmode: medium\n"), HasSubstr("s.yaml:3:7: mode: expected one of fast, slow"));
  EXPECT_EQ(errorOf("items: []\n"), "s.yaml:1:1: inner: missing required key: expected a mapping");
  EXPECT_EQ(errorOf("inner: {count: 4}\nitems: []\n"), "s.yaml:1:16: inner.count: not 4");  // a group's check
  EXPECT_EQ(errorOf("inner: {}\nitems: [{}, {spead: 1}]\n"), "s.yaml:2:14: items[1].spead: unknown key (did you mean \"speed\"?)");
  EXPECT_EQ(errorOf("inner: {}\nitems: []\nextra_amount: 1\n"), "s.yaml:3:15: extra_amount: only together with extra");
}

TEST(Schema, FloatDefaultsAreTheirShortestDecimal) {
  EXPECT_EQ(floatJson(0.85f).get<double>(), 0.85);
  EXPECT_EQ(floatJson(0.1f).get<double>(), 0.1);
  EXPECT_EQ(floatJson(1e-7f).get<double>(), 1e-7);
  const std::vector<FieldSpec> specs = outerSchema().specs();
  EXPECT_EQ(specs[1].key, "ratio");
  EXPECT_EQ(specs[1].fallback.get<double>(), 0.85);
  EXPECT_EQ(specs[5].fallback, nlohmann::json::parse("[0.1, 0.2, 0.3]"));
  EXPECT_TRUE(specs[2].fallback.is_null());
  EXPECT_TRUE(specs[2].optional);
}

TEST(Schema, RecipesRoundTripThroughDecode) {
  // A generator's path: readFields (JSON, the recipe) then decode (the struct).
  ConfigDocument d = doc("size: 32\nratio: 0.25\nmode: fast\n");
  ConfigMap root = ConfigMap::root(d);
  std::vector<FieldSpec> scalars;
  for (const FieldSpec& f : outerSchema().specs()) {
    if (f.type != FieldType::kGroup && f.type != FieldType::kList && !f.optional && f.only_with.empty()) scalars.push_back(f);
  }
  const nlohmann::json params = readFields(root, scalars);
  EXPECT_EQ(params.at("size"), 32);
  EXPECT_EQ(params.at("ratio").get<double>(), 0.25);
  const Outer o = outerSchema().decode(params);
  EXPECT_EQ(o.size, 32);
  EXPECT_EQ(o.mode, Outer::Mode::kFast);
  EXPECT_EQ(o.name, "a");
}

TEST(Schema, DocsAndJsonSchemaComeFromTheDeclarations) {
  const std::vector<FieldSpec> specs = outerSchema().specs();
  const std::string md = markdownRows(specs);
  EXPECT_THAT(md, HasSubstr("| `size` | integer 16..1024 | `64` | texels | edge |"));
  EXPECT_THAT(md, HasSubstr("| `mode` | `fast` \\| `slow` | `slow` | - | speed mode |"));
  EXPECT_THAT(md, HasSubstr("| `inner.speed` | number 0..10 | `2.5` | m/s | how fast |"));
  EXPECT_THAT(md, HasSubstr("| `when_on.count` | integer 1..5 | `3` |"));  // when_present's defaults
  EXPECT_THAT(md, HasSubstr("| `items[].count` |"));
  EXPECT_THAT(md, HasSubstr("only with `extra`"));
  const nlohmann::json js = jsonSchema(specs);
  EXPECT_EQ(js["additionalProperties"], false);
  EXPECT_EQ(js["required"], nlohmann::json::parse(R"(["inner", "items"])"));
  EXPECT_EQ(js["properties"]["size"]["maximum"], 1024);
  EXPECT_EQ(js["properties"]["mode"]["enum"], nlohmann::json::parse(R"(["fast", "slow"])"));
  EXPECT_EQ(js["properties"]["color"]["maxItems"], 3);
  EXPECT_EQ(js["properties"]["items"]["items"]["properties"]["count"]["default"], 3);
}

TEST(Schema, SpellingOutEveryGeneratorDefaultGivesTheSameRecipe) {
  // For every generator: a mapping holding each parameter's documented default reads back as the
  // recipe of an empty mapping (the float defaults were once widened doubles, and differed).
  for (const gen::Generator& g : gen::generators()) {
    // Each default as a person writes it: numbers in their shortest single-precision form (0.45,
    // not 0.44999998807907104); required parameters (a file, an input asset) get a value in both.
    std::function<std::string(const nlohmann::json&)> text = [&](const nlohmann::json& v) -> std::string {
      if (v.is_number_float()) return fmt::format("{}", static_cast<float>(v.get<double>()));
      if (!v.is_array()) return v.dump();
      std::string out;
      for (const auto& x : v) out += (out.empty() ? "" : ", ") + text(x);
      return "[" + out + "]";
    };
    std::string spelled, given;
    for (const FieldSpec& f : g.params) {
      if (f.optional) continue;  // no default to spell out (absent: the feature is off)
      const std::string line = f.key + ": " + (f.fallback.is_null() ? std::string("x") : text(f.fallback)) + "\n";
      spelled += line;
      if (f.fallback.is_null()) given += line;
    }
    const ConfigDocument full = doc(spelled), minimal = doc(given.empty() ? "{}" : given);
    EXPECT_EQ(readFields(ConfigMap::root(full), g.params).dump(), readFields(ConfigMap::root(minimal), g.params).dump()) << g.name;
  }
}

}  // namespace
}  // namespace dusk
