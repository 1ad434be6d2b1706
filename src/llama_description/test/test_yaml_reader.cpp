// YamlReader: the one rule for the stack's YAML loaders (required and optional keys, unknown,
// duplicate and non-string keys, wrong types), without exceptions.
#include <gtest/gtest.h>

#include <fstream>

#include "llama_description/yaml_reader.h"

namespace llama_description {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

bool mentions(const Status& s, const std::string& text) { return s.error.find(text) != std::string::npos; }

TEST(YamlReader, ReadsRequiredAndOptionalKeys) {
  YamlReader r;
  ASSERT_TRUE(YamlReader::open(writeTemp("r1.yaml", "a: 1.5\nn: 3\nflag: true\nname: x\nlist: [1, 2.5]\n"), &r).ok());
  double a = 0;
  int n = 0, absent = 7;
  bool flag = false;
  std::string name;
  std::vector<double> list;
  EXPECT_TRUE(r.required("a", &a).ok());
  EXPECT_TRUE(r.optional("n", &n).ok());
  EXPECT_TRUE(r.optional("absent", &absent).ok());
  EXPECT_TRUE(r.required("flag", &flag).ok());
  EXPECT_TRUE(r.optional("name", &name).ok());
  EXPECT_TRUE(r.optional("list", &list).ok());
  EXPECT_TRUE(r.finish().ok());
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(n, 3);
  EXPECT_EQ(absent, 7);  // the default stays
  EXPECT_TRUE(flag);
  EXPECT_EQ(name, "x");
  EXPECT_EQ(list, (std::vector<double>{1.0, 2.5}));
}

TEST(YamlReader, MissingRequiredKeyNamesKeyAndFile) {
  const std::string file = writeTemp("r2.yaml", "a: 1\n");
  YamlReader r;
  ASSERT_TRUE(YamlReader::open(file, &r).ok());
  double b = 0;
  const Status s = r.required("b", &b);
  EXPECT_EQ(s.error, file + ": missing key 'b'");
}

TEST(YamlReader, UnknownKeyIsAnError) {
  YamlReader r;
  ASSERT_TRUE(YamlReader::open(writeTemp("r3.yaml", "a: 1\nb: 2\n"), &r).ok());
  double a = 0;
  ASSERT_TRUE(r.optional("a", &a).ok());
  EXPECT_TRUE(mentions(r.finish(), "unknown key 'b'")) << r.finish().error;
}

TEST(YamlReader, DuplicateKeyIsAnError) {
  YamlReader r;
  const Status s = YamlReader::open(writeTemp("r4.yaml", "a: 1\na: 2\n"), &r);
  EXPECT_TRUE(mentions(s, "duplicate key 'a'")) << s.error;
}

TEST(YamlReader, NonStringKeyIsAnErrorNotAnException) {
  YamlReader r;
  Status s = YamlReader::open(writeTemp("r5.yaml", "[a, b]: 1\n"), &r);
  EXPECT_TRUE(mentions(s, "not a plain string")) << s.error;
  s = YamlReader::open(writeTemp("r6.yaml", "? {a: 1}\n: 2\n"), &r);
  EXPECT_TRUE(mentions(s, "not a plain string")) << s.error;
}

TEST(YamlReader, WrongTypeNamesTheKey) {
  YamlReader r;
  ASSERT_TRUE(
      YamlReader::open(writeTemp("r7.yaml", "a: abc\nn: 2.5\nflag: maybe\nm: {x: 1}\nbig: .inf\nu: -1\n"), &r).ok());
  double a = 0, m = 0, big = 0;
  int n = 0;
  bool flag = false;
  std::uint64_t u = 0;
  EXPECT_TRUE(mentions(r.optional("a", &a), "'a' must be a number, got 'abc'"));
  EXPECT_TRUE(mentions(r.optional("n", &n), "'n' must be an integer, got '2.5'"));
  EXPECT_TRUE(mentions(r.optional("flag", &flag), "'flag' must be true or false"));
  EXPECT_TRUE(mentions(r.optional("m", &m), "'m' must be a number"));
  EXPECT_TRUE(mentions(r.optional("big", &big), "'big' is not a finite number"));
  EXPECT_TRUE(mentions(r.optional("u", &u), "'u' must be a non-negative integer"));
}

TEST(YamlReader, NestedMapsCarryTheirContext) {
  const std::string file = writeTemp("r8.yaml", "fp: {length: 1, colour: red}\nscalar: 3\n");
  YamlReader r;
  ASSERT_TRUE(YamlReader::open(file, &r).ok());
  YamlReader fp;
  bool present = false;
  ASSERT_TRUE(r.child("fp", &fp, &present).ok());
  ASSERT_TRUE(present);
  double length = 0;
  EXPECT_TRUE(fp.required("length", &length).ok());
  EXPECT_EQ(fp.finish().error, file + ": fp: unknown key 'colour'");
  EXPECT_TRUE(mentions(r.child("scalar", &fp, &present), "'scalar' must be a map"));
  EXPECT_TRUE(r.child("none", &fp, &present).ok());
  EXPECT_FALSE(present);
}

TEST(YamlReader, FileErrors) {
  YamlReader r;
  EXPECT_TRUE(mentions(YamlReader::open("/nonexistent/x.yaml", &r), "/nonexistent/x.yaml"));
  EXPECT_TRUE(mentions(YamlReader::open(writeTemp("r9.yaml", "- 1\n- 2\n"), &r, "a map of things"),
                       "expected a map of things"));
  EXPECT_FALSE(YamlReader::open(writeTemp("r10.yaml", "a: [1\n"), &r).ok());  // a syntax error
  EXPECT_TRUE(YamlReader::open(writeTemp("r11.yaml", ""), &r).ok());          // an empty file: no keys
  EXPECT_TRUE(r.keys().empty());
}

enum class Colour { kRed, kBlue };
Status parseColour(const std::string& text, Colour* out) {
  if (text == "red") return *out = Colour::kRed, Status::success();
  if (text == "blue") return *out = Colour::kBlue, Status::success();
  return Status::failure("colour must be 'red' or 'blue', got '" + text + "'");
}

TEST(YamlReader, EnumsThroughTheirParser) {
  const std::string file = writeTemp("r12.yaml", "colour: blue\nbad: green\n");
  YamlReader r;
  ASSERT_TRUE(YamlReader::open(file, &r).ok());
  Colour c = Colour::kRed;
  EXPECT_TRUE(r.optional("colour", &c, parseColour).ok());
  EXPECT_EQ(c, Colour::kBlue);
  EXPECT_EQ(r.optional("bad", &c, parseColour).error, file + ": colour must be 'red' or 'blue', got 'green'");
}

}  // namespace
}  // namespace llama_description
