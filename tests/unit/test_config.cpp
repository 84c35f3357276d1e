// The typed config reader: one test per class of bad input, asserting message and location.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "dusk/config.h"
#include "dusk/log.h"
#include "test_support.h"

namespace dusk {
namespace {

using ::testing::HasSubstr;

// Loads text as "scene.yaml", runs read on its root map, and returns the error's message.
template <typename Read>
std::string errorOf(std::string_view text, Read read) {
  try {
    ConfigDocument doc = loadConfigString(text, "scene.yaml");
    ConfigMap root = ConfigMap::root(doc);
    read(root);
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(Config, ReadsTypedValuesAndDefaults) {
  ConfigDocument doc = loadConfigString("a: 3\nb: 2.5\nc: true\nd: hello\ne: zip\nm:\n  x: -4\n", "scene.yaml");
  ConfigMap root = ConfigMap::root(doc);
  EXPECT_EQ(root.integer("a", 0, 10), 3);
  EXPECT_DOUBLE_EQ(root.number("b", 0, 10), 2.5);
  EXPECT_TRUE(root.boolean("c"));
  EXPECT_EQ(root.string("d"), "hello");
  EXPECT_EQ(root.choice("e", {"none", "zip"}), "zip");
  EXPECT_EQ(root.map("m").integer("x", -10, 10), -4);
  EXPECT_EQ(root.integer("absent", 0, 10, 7), 7);
  EXPECT_DOUBLE_EQ(root.number("b2", 0, 10, 1.5), 1.5);
  EXPECT_NO_THROW(root.finish());
}

TEST(Config, WrongTypeNamesLocationKeyPathAndValue) {
  std::string text = "bake:\n  clouds:\n    octaves: eight\n";
  EXPECT_EQ(errorOf(text, [](const ConfigMap& r) { r.map("bake").map("clouds").integer("octaves", 1, 12); }),
            "scene.yaml:3:14: bake.clouds.octaves: expected an integer in 1..12, got \"eight\"");
}

TEST(Config, OutOfRangeNumber) {
  EXPECT_EQ(errorOf("size: 4096\n", [](const ConfigMap& r) { r.integer("size", 16, 1024); }),
            "scene.yaml:1:7: size: expected an integer in 16..1024, got 4096");
  EXPECT_EQ(errorOf("scale: -0.5\n", [](const ConfigMap& r) { r.number("scale", 0, 1); }),
            "scene.yaml:1:8: scale: expected a finite number in 0..1, got -0.5");
}

TEST(Config, NanAndInfinityAreRejected) {
  for (const char* bad : {".nan", ".inf", "-.Inf", ".NaN"}) {
    std::string msg = errorOf(std::string("scale: ") + bad + "\n", [](const ConfigMap& r) { r.number("scale", -1e9, 1e9); });
    EXPECT_THAT(msg, HasSubstr("scene.yaml:1:8: scale: expected a finite number"));
    EXPECT_THAT(msg, HasSubstr("NaN and infinity are not allowed"));
  }
}

TEST(Config, QuotedNumbersAndBooleansAreNotNumbers) {
  EXPECT_THAT(errorOf("n: \"5\"\n", [](const ConfigMap& r) { r.integer("n", 0, 10); }),
              HasSubstr("scene.yaml:1:4: n: expected an integer in 0..10"));
  EXPECT_THAT(errorOf("flag: yes please\n", [](const ConfigMap& r) { r.boolean("flag"); }),
              HasSubstr("scene.yaml:1:7: flag: expected true or false"));
}

TEST(Config, UnknownKeySuggestsTheClosestKnownKey) {
  std::string text = "bake:\n  clouds:\n    octaevs: 4\n";
  EXPECT_EQ(errorOf(text,
                    [](const ConfigMap& r) {
                      ConfigMap clouds = r.map("bake").map("clouds");
                      clouds.integer("octaves", 1, 12, 4);
                      clouds.finish();
                    }),
            "scene.yaml:3:5: bake.clouds.octaevs: unknown key (did you mean \"octaves\"?)");
}

TEST(Config, UnknownKeyWithoutCloseMatchListsAllowedKeys) {
  EXPECT_EQ(errorOf("zzz: 1\n",
                    [](const ConfigMap& r) {
                      r.integer("seed", 0, 9, 1);
                      r.finish();
                    }),
            "scene.yaml:1:1: zzz: unknown key; allowed here: seed");
}

TEST(Config, DuplicateKeysAreErrors) {
  EXPECT_EQ(errorOf("bake:\n  a: 1\n  b: 2\n  a: 3\n", [](const ConfigMap& r) { r.map("bake"); }),
            "scene.yaml:4:3: bake.a: duplicate key (first defined at line 2); each key may appear once");
}

TEST(Config, MissingRequiredKey) {
  EXPECT_EQ(errorOf("seed: 1\n", [](const ConfigMap& r) { r.map("bake"); }),
            "scene.yaml:1:1: bake: missing required key: expected a mapping");
  EXPECT_THAT(errorOf("m: {}\n", [](const ConfigMap& r) { r.map("m").integer("size", 1, 8); }),
              HasSubstr("m.size: missing required key: expected an integer in 1..8"));
}

TEST(Config, EmptyFile) {
  EXPECT_EQ(errorOf("", [](const ConfigMap&) {}), "scene.yaml: the file is empty: expected a mapping of scene settings");
  EXPECT_EQ(errorOf("# only a comment\n", [](const ConfigMap&) {}),
            "scene.yaml: the file is empty: expected a mapping of scene settings");
}

TEST(Config, DocumentThatIsNotAMapping) {
  EXPECT_EQ(errorOf("- a\n- b\n", [](const ConfigMap&) {}),
            "scene.yaml:1:1: expected a mapping of scene settings at the top level, got a sequence");
  EXPECT_THAT(errorOf("just text\n", [](const ConfigMap&) {}), HasSubstr("expected a mapping of scene settings"));
}

TEST(Config, InvalidUtf8NamesTheLine) {
  EXPECT_EQ(errorOf("a: 1\nname: \"caf\xe9\"\n", [](const ConfigMap&) {}),
            "scene.yaml:2:11: invalid UTF-8 (config files must be UTF-8 text)");
  EXPECT_EQ(findInvalidUtf8("ok \xc3\xa9"), std::string_view::npos);
  EXPECT_EQ(findInvalidUtf8("\xed\xa0\x80"), 0u);  // a UTF-16 surrogate
  EXPECT_EQ(findInvalidUtf8("ab\xc0\xaf"), 2u);    // overlong encoding
}

TEST(Config, PrintableTextEscapesWhatIsNotUtf8Text) {
  EXPECT_EQ(printableText("caf\xc3\xa9 ok\n\tnext"), "caf\xc3\xa9 ok\n\tnext");
  EXPECT_EQ(printableText("a\xff\xfe b"), "a\\xff\\xfe b");
  EXPECT_EQ(printableText("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printableText("cut \xc3"), "cut \\xc3");  // a truncated sequence
  EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");
}

TEST(Config, InvalidYamlNamesTheLine) {
  EXPECT_THAT(errorOf("a: [1, 2\nb: 3\n", [](const ConfigMap&) {}), HasSubstr("scene.yaml:"));
  EXPECT_THAT(errorOf("a: [1, 2\nb: 3\n", [](const ConfigMap&) {}), HasSubstr("invalid YAML"));
}

TEST(Config, UnreadableFile) {
  test::TempDir dir;
  try {
    loadConfigFile(dir / "missing.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    EXPECT_THAT(e.what(), HasSubstr("missing.yaml: cannot read the config file"));
  }
  try {
    loadConfigFile(dir.path());  // a directory
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
  }
}

TEST(Config, FileNameInMessagesIsTheOneGiven) {
  test::TempDir dir;
  std::ofstream(dir / "island.yaml") << "seed: x\n";
  ConfigDocument doc = loadConfigFile(dir / "island.yaml");
  try {
    ConfigMap::root(doc).integer("seed", 0, 9);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "island.yaml").string() + ":1:7: seed: expected an integer in 0..9, got \"x\"");
  }
}

TEST(Config, AnchorsAliasesAndMergeKeys) {
  std::string text =
      "x-base: &base\n  level: 3\n  glb: draco\n"
      "a: *base\n"
      "b:\n  <<: *base\n  level: 5\n";
  ConfigDocument doc = loadConfigString(text, "scene.yaml");
  ConfigMap root = ConfigMap::root(doc);
  EXPECT_EQ(root.map("a").integer("level", 0, 8), 3);
  ConfigMap b = root.map("b");
  EXPECT_EQ(b.integer("level", 0, 8), 5);  // explicit key wins over the merged one
  EXPECT_EQ(b.string("glb"), "draco");     // merged
  EXPECT_THAT(errorOf("a: *nope\n", [](const ConfigMap&) {}), HasSubstr("invalid YAML"));
}

TEST(Config, ChoiceSuggestsTheClosestValue) {
  EXPECT_EQ(errorOf("method: recursiv\n", [](const ConfigMap& r) { r.choice("method", {"recursive", "frequency"}); }),
            "scene.yaml:1:9: method: expected one of recursive, frequency, got \"recursiv\" (did you mean \"recursive\"?)");
}

TEST(Config, ClosestMatch) {
  EXPECT_EQ(closestMatch("levle", {"level", "method"}), "level");
  EXPECT_EQ(closestMatch("zzzzzz", {"level", "method"}), std::nullopt);
}

}  // namespace
}  // namespace dusk
