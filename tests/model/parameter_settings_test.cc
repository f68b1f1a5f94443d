// Parameter files and `--set` (io/parameter_settings.h) for the seed walker: Table I loads as
// the defaults; every kind of bad document is refused with std::invalid_argument naming the
// key and the file; bad assignments are refused naming the field.

#include "gaitcont/io/parameter_settings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "gaitcont/model/torso_biped_params.h"
#include "gaitcont/models.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using test_util::InvalidArgumentMessage;
using ::testing::AllOf;
using ::testing::AnyOf;
using ::testing::HasSubstr;

const std::string kTable1 = std::string(GAITCONT_DATA_DIR) + "/params/table1.yaml";
constexpr const char* kSource = "test-doc.yaml";

// The key as the messages name it: quoted ('m'), or in "parameter m = ...".
::testing::Matcher<std::string> NamesKey(const std::string& key) {
  return AnyOf(HasSubstr("'" + key + "'"), HasSubstr("parameter " + key + " ="));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Table I's text with the line of `key` replaced by `line` (or removed when empty).
std::string Table1With(const std::string& key, const std::string& line) {
  std::istringstream in(ReadText(kTable1));
  std::string out, l;
  bool found = false;
  while (std::getline(in, l)) {
    if (l.rfind(key + ":", 0) == 0) {
      found = true;
      if (!line.empty()) out += line + "\n";
    } else {
      out += l + "\n";
    }
  }
  EXPECT_TRUE(found) << key;
  return out;
}

std::string Parse(const std::string& text) {
  return InvalidArgumentMessage([&] { (void)ParseParameterDocument(text, kSource); });
}

// A temporary file removed at scope exit.
class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    path_ =
        (std::filesystem::temp_directory_path() / ("gaitcont_params_" + std::to_string(::getpid()) +
                                                   "_" + std::to_string(counter_++) + ".yaml"))
            .string();
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

TEST(ParameterFile, Table1LoadsAsTheDefaults) {
  const ParameterSettings s = ReadParameterFile(kTable1);
  EXPECT_EQ(s.model, "torso_biped");
  const TorsoBipedParams defaults;
  for (const auto& [key, value] : s.values) EXPECT_EQ(value, defaults.Get(key)) << key;
  for (const auto& info : TorsoBipedParams::Info()) {
    bool given = false;
    for (const auto& kv : s.values) given = given || kv.first == info.name;
    EXPECT_EQ(given, info.required) << info.name;  // the file gives exactly the paper's set
  }
  ASSERT_EQ(s.choices.size(), 1u);
  EXPECT_EQ(s.choices[0], (std::pair<std::string, std::string>("control", "uvpdw")));
  // Applied to a map with other values, it restores every default.
  auto map = MakeReturnMap("torso_biped");
  map->SetParameters({{"m", 7.0}, {"psi", 0.2}}, {{"control", "passive"}});
  ApplySettings(s, map.get());
  for (const auto& info : TorsoBipedParams::Info()) {
    EXPECT_EQ(map->GetParameter(info.name), defaults.Get(info.name)) << info.name;
  }
  EXPECT_EQ(map->GetChoice("control"), "uvpdw");
}

TEST(ParameterFile, UnknownKeyIsRefused) {
  const std::string msg = Parse(ReadText(kTable1) + "mass: 3\n");
  EXPECT_THAT(msg,
              AllOf(HasSubstr(kSource), HasSubstr("unknown key 'mass'"), HasSubstr("known are m")));
}

TEST(ParameterFile, WrongTypesAreRefused) {
  for (const auto& [key, line] : std::vector<std::pair<std::string, std::string>>{
           {"m", "m: [1, 2]"},
           {"m", "m: {value: 5}"},
           {"m", "m: abc"},
           {"m", "m: true"},
           {"m", "m:"},
           {"R", "R: 0.3 m"},
           {"g", "g: '9.81x'"},
           {"control", "control: [uvpdw]"},
           {"control", "control: 5"},
       }) {
    const std::string msg = Parse(Table1With(key, line));
    EXPECT_THAT(msg, AllOf(HasSubstr(kSource), NamesKey(key))) << line;
  }
}

TEST(ParameterFile, MissingRequiredKeysAreRefused) {
  for (const auto& info : TorsoBipedParams::Info()) {
    if (!info.required) continue;
    const std::string msg = Parse(Table1With(info.name, ""));
    EXPECT_THAT(msg, AllOf(HasSubstr(kSource), HasSubstr("required key '" + info.name + "'")));
  }
  // gamma (our extension) and control may be left out.
  EXPECT_NO_THROW((void)ParseParameterDocument(Table1With("control", ""), kSource));
}

TEST(ParameterFile, MalformedAndEmptyDocumentsAreRefused) {
  for (const std::string text :
       {"m: [1, 2\n", "{m: 5\n", "m: 5\n- 6\n", "a: b: c\n", "m: 5\n\tn: 6\n", "m: *undefined\n"}) {
    EXPECT_THAT(Parse(text), AllOf(HasSubstr(kSource), HasSubstr("malformed YAML at line")))
        << text;
  }
  // yaml-cpp 0.7 reads an unterminated quote as a string: refused as a number all the same.
  EXPECT_THAT(Parse(Table1With("m", "m: 'unterminated")), AllOf(HasSubstr(kSource), NamesKey("m")));
  EXPECT_THAT(Parse(""), AllOf(HasSubstr(kSource), HasSubstr("empty")));
  EXPECT_THAT(Parse("# nothing but a comment\n"), AllOf(HasSubstr(kSource), HasSubstr("empty")));
  EXPECT_THAT(Parse("- 1\n- 2\n"), AllOf(HasSubstr(kSource), HasSubstr("mapping")));
  EXPECT_THAT(Parse("just a string\n"), HasSubstr(kSource));
  // Inputs on which yaml-cpp's LoadAll loops forever (found by the fuzzer): refused, at once.
  for (const std::string text : {" , ", ",{{{[\n"})
    EXPECT_THAT(Parse(text), HasSubstr(kSource)) << text;
  EXPECT_THAT(Parse(ReadText(kTable1) + "m: 6\n"), AllOf(HasSubstr(kSource), NamesKey("m")));
}

TEST(ParameterFile, NonFiniteValuesAreRefused) {
  for (const std::string v : {".nan", ".NaN", ".inf", "-.inf", "nan", "inf", "1e999"}) {
    const std::string msg = Parse(Table1With("m", "m: " + v));
    EXPECT_THAT(msg, AllOf(HasSubstr(kSource), NamesKey("m"))) << v;
  }
}

TEST(ParameterFile, OutOfRangeValuesAreRefused) {
  for (const auto& [key, value, range] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"m", "-1", "m > 0"},
           {"m", "0", "m > 0"},
           {"m_T", "-2", "m_T >= 0"},
           {"a", "0", "a > 0"},
           {"psi", "1.6", "|psi| < pi/2"},
           {"phi", "-0.01", "0 <= phi < pi/2"},
           {"g", "0", "g > 0"},
           {"R", "-0.1", "R >= 0"},
       }) {
    const std::string msg = Parse(Table1With(key, key + ": " + value));
    EXPECT_THAT(msg, AllOf(HasSubstr(kSource), HasSubstr("parameter " + key + " = " + value),
                           HasSubstr(range)))
        << key;
  }
  // Ranges that couple fields (R < l = a + b) are checked when the set is applied.
  const ParameterSettings s = ParseParameterDocument(Table1With("R", "R: 1.5"), kSource);
  auto map = MakeReturnMap("torso_biped");
  EXPECT_THAT(InvalidArgumentMessage([&] { ApplySettings(s, map.get()); }),
              AllOf(HasSubstr("parameter R = 1.5"), HasSubstr("l = a + b")));
  EXPECT_EQ(map->GetParameter("R"), 0.3);  // left unchanged
}

TEST(ParameterFile, OtherModelsAreRefused) {
  EXPECT_THAT(Parse("model: no_such_model\nm: 5\n"),
              AllOf(HasSubstr(kSource), HasSubstr("'no_such_model'")));
  EXPECT_THAT(InvalidArgumentMessage([&] {
                (void)ParseParameterDocument(ReadText(kTable1), kSource, "another_model");
              }),
              AllOf(HasSubstr(kSource), HasSubstr("'torso_biped'"), HasSubstr("'another_model'")));
}

// The same refusals through ReadParameterFile name the file's path.
TEST(ParameterFile, FileMessagesNameThePath) {
  for (const auto& [key, text] : std::vector<std::pair<std::string, std::string>>{
           {"mass", ReadText(kTable1) + "mass: 3\n"},
           {"m", Table1With("m", "m: [1, 2]")},
           {"m", Table1With("m", "m: .nan")},
           {"m", Table1With("m", "m: -1")},
           {"m_T", Table1With("m_T", "")},
           {"", "m: [1, 2\n"},
           {"", ""},
       }) {
    const TempFile file(text);
    const std::string msg = InvalidArgumentMessage([&] { (void)ReadParameterFile(file.path()); });
    EXPECT_THAT(msg, HasSubstr(file.path())) << text;
    if (!key.empty()) {
      EXPECT_THAT(msg, NamesKey(key)) << text;
    }
  }
  const std::string missing = "/nonexistent/dir/params.yaml";
  EXPECT_THAT(InvalidArgumentMessage([&] { (void)ReadParameterFile(missing); }),
              AllOf(HasSubstr(missing), HasSubstr("cannot open")));
  const TempFile good(ReadText(kTable1));
  EXPECT_NO_THROW((void)ReadParameterFile(good.path()));
}

// --- --set -----------------------------------------------------------------------------------

ParameterSettings TorsoBipedSettings() {
  ParameterSettings s;
  s.model = "torso_biped";
  return s;
}

TEST(ParseAssignment, BadAssignmentsAreRefusedNamingTheField) {
  for (const auto& case_ : std::vector<std::pair<std::string, std::string>>{
           {"m=abc", "m"},
           {"m=", "m"},
           {"m=nan", "m"},
           {"m=inf", "m"},
           {"m=5kg", "m"},
           {"unknown=1", "'unknown'"},
           {"m=-1", "parameter m = -1"},
           {"psi=2", "parameter psi = 2"},
           {"control=foo", "parameter control = 'foo'"},
       }) {
    // References, not a structured binding: clang 14 cannot capture one in a lambda.
    const std::string& text = case_.first;
    const std::string& field = case_.second;
    ParameterSettings s = TorsoBipedSettings();
    const std::string msg = InvalidArgumentMessage([&] { ParseAssignment(text, &s); });
    EXPECT_THAT(msg, AllOf(HasSubstr("--set"), HasSubstr(field))) << text;
    EXPECT_TRUE(s.values.empty() && s.choices.empty()) << text;
  }
  for (const std::string text : {"=5", "m", ""}) {
    ParameterSettings s = TorsoBipedSettings();
    EXPECT_THAT(InvalidArgumentMessage([&] { ParseAssignment(text, &s); }),
                AllOf(HasSubstr("--set"), HasSubstr("'" + text + "'"), HasSubstr("KEY=VALUE")));
  }
  // The numeric ones name the field in the "--set m:" form.
  ParameterSettings s = TorsoBipedSettings();
  EXPECT_THAT(InvalidArgumentMessage([&] { ParseAssignment("m=abc", &s); }),
              HasSubstr("--set m: 'abc'"));
}

TEST(ParseAssignment, GoodAssignmentsOverrideInOrder) {
  ParameterSettings s = ReadParameterFile(kTable1);
  ParseAssignment("m=6", &s);
  ParseAssignment("m=7", &s);  // the later one wins
  ParseAssignment("psi=0.05", &s);
  ParseAssignment("control=passive", &s);
  ParseAssignment("gamma=0.01", &s);
  auto map = MakeReturnMap("torso_biped");
  ApplySettings(s, map.get());
  EXPECT_EQ(map->GetParameter("m"), 7.0);
  EXPECT_EQ(map->GetParameter("psi"), 0.05);
  EXPECT_EQ(map->GetParameter("gamma"), 0.01);
  EXPECT_EQ(map->GetChoice("control"), "passive");
}

}  // namespace
}  // namespace gaitcont
