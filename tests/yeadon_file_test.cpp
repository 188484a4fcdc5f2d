// Yeadon measurement and configuration files (salto/io/yeadon_file.hpp): the sample files load,
// and every bad file is rejected with exactly one DiveFileError naming the file, the line and the
// key (the files under tests/bad/yeadon/ say in their first line what is wrong with them).
#include "salto/io/yeadon_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"

namespace salto::io {
namespace {

const std::string kData = SALTO_SOURCE_DIR "/../shared/data/yeadon/";
const std::string kBad = SALTO_SOURCE_DIR "/tests/bad/yeadon/";

std::string Read(const std::string& path) { return salto::testing::ReadFile(path); }

// Runs `load`, which must throw one DiveFileError at `file`:`line` for `key` whose problem
// contains `phrase`.
template <typename F>
void ExpectRejected(F load, const std::string& file, int line, const std::string& key,
                    const std::string& phrase) {
  SCOPED_TRACE(file + ": " + key);
  try {
    load();
    ADD_FAILURE() << "accepted";
  } catch (const DiveFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_NE(e.problem().find(phrase), std::string::npos) << what;
    EXPECT_EQ(what, file + ":" + std::to_string(line) + ": " + key + ": " + e.problem());
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// good files

TEST(YeadonFile, SampleFilesParseIntoMetres) {
  const yeadon::Measurements m = ParseYeadonMeasurements(Read(kData + "male1.txt"), "male1.txt");
  EXPECT_EQ(m.values_m.size(), 95u);
  EXPECT_DOUBLE_EQ(m.values_m.at("Ls1L"), 4.9 * 0.01);  // `measurementconversionfactor :  .01`
  EXPECT_DOUBLE_EQ(m.values_m.at("Lk6d"), 11.1 * 0.01);
  EXPECT_FALSE(m.total_mass_kg);
  // jason.txt's totalmass has a comment after it; female1's -1 means none
  EXPECT_EQ(ParseYeadonMeasurements(Read(kData + "jason.txt"), "jason.txt").total_mass_kg, 83.5);
  EXPECT_FALSE(ParseYeadonMeasurements(Read(kData + "female1.txt"), "f").total_mass_kg);
  EXPECT_EQ(ParseYeadonMeasurements(Read(kData + "male4.txt"), "m").total_mass_kg, 78.745);
}

TEST(YeadonFile, LoadBuildsTheBodyWithItsWarnings) {
  const yeadon::Body male = LoadYeadonBody(kData + "male1.txt", {});
  EXPECT_EQ(male.segments.size(), 11u);
  EXPECT_TRUE(male.warnings.empty());
  const yeadon::Body female = LoadYeadonBody(kData + "female1.txt", {});
  EXPECT_EQ(female.warnings.size(), 8u);
  // the same body from the text
  const yeadon::Body again = ParseYeadonBody(Read(kData + "female1.txt"), "female1.txt", {});
  EXPECT_EQ(again.warnings, female.warnings);
  EXPECT_EQ(again.segments[2].mass, female.segments[2].mass);
}

TEST(YeadonFile, ConfigurationTemplateHasTheTwentyOneVariables) {
  const auto q = ParseYeadonConfiguration(Read(kData + "CFGtemplate.txt"), "CFGtemplate.txt");
  EXPECT_EQ(q.size(), 21u);
  for (std::string_view name : yeadon::ConfigurationNames())
    EXPECT_EQ(q.at(std::string(name)), 0.0) << name;
}

// ---------------------------------------------------------------------------------------------
// bad measurement files

struct BadFile {
  std::string file;
  int line;
  std::string key, phrase;
};

const std::vector<BadFile> kBadFiles = {
    {"missing_measurement.txt", 1, "Lk6d", "missing"},
    {"unknown_name.txt", 14, "Ls3P", "did you mean 'Ls3p'?"},
    {"repeated_name.txt", 98, "Ls2L", "appears twice (first on line 4)"},
    {"negative.txt", 33, "La3p", "negative"},
    {"not_a_number.txt", 70, "Lj4p", "found 'thirty'; expected a number"},
    {"infinite.txt", 18, "Ls0w", "expected a finite number"},
    {"no_value.txt", 15, "Ls5p", "has no value"},
    {"list_value.txt", 15, "Ls5p", "found a list"},
    {"no_factor.txt", 1, "measurementconversionfactor", "missing"},
    {"zero_factor.txt", 2, "measurementconversionfactor", "0; give the factor"},
    // these two pass the parser and are refused by yeadon::Build, at their measurement's line
    {"flat_stadium.txt", 19, "Ls1w", "flat stadium"},
    {"shoulder_without_width.txt", 22, "Ls4w", "must be positive"},
    {"decreasing_length.txt", 5, "Ls3L", "is not above Ls2L"},
    {"absurd_length.txt", 3, "Ls1L", "more than 1000 m"},
    {"not_a_mapping.txt", 2, "(file)", "expected a mapping"},
    {"two_documents.txt", 99, "(file)", "a second YAML document"},
};

TEST(YeadonFile, EveryBadFileIsRefusedAtItsLineAndKey) {
  for (const BadFile& bad : kBadFiles) {
    const std::string path = kBad + bad.file;
    ExpectRejected([&] { LoadYeadonBody(path, {}); }, path, bad.line, bad.key, bad.phrase);
  }
  // a syntax error: wherever yaml-cpp sees it, one error keyed (syntax)
  try {
    LoadYeadonBody(kBad + "syntax_error.txt", {});
    ADD_FAILURE() << "accepted";
  } catch (const DiveFileError& e) {
    EXPECT_EQ(e.key(), "(syntax)") << e.what();
    EXPECT_GE(e.line(), 2) << e.what();
  }
}

TEST(YeadonFile, EveryBadFileHasItsOwnFault) {
  // each file is male1 with one change: the directory holds exactly the files listed
  size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kBad))
    if (entry.path().extension() == ".txt") ++n;
  EXPECT_EQ(n, kBadFiles.size() + 1);  // and the syntax error
}

TEST(YeadonFile, FilesThatCannotBeReadAreRefusedAtLineZero) {
  ExpectRejected([&] { LoadYeadonBody(kBad + "no_such_file.txt", {}); }, kBad + "no_such_file.txt",
                 0, "(file)", "cannot read");
  ExpectRejected([&] { LoadYeadonBody(kBad, {}); }, kBad, 0, "(file)", "folder");
  const std::filesystem::path dir = salto::testing::FreshTempDir("salto_yeadon_file");
  const std::string big = (dir / "big.txt").string();
  {
    std::ofstream out(big);
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 5000; ++i) out << comment;  // 5 MB of comments
  }
  ExpectRejected([&] { LoadYeadonBody(big, {}); }, big, 0, "(file)", "larger than 4 MiB");
  ExpectRejected([&] { ParseYeadonMeasurements(Read(big), "big"); }, "big", 0, "(file)",
                 "larger than 4 MiB");
  std::filesystem::remove_all(dir);
}

// Text built here: faults whose place depends on where they are written.
TEST(YeadonFile, TextFaultsPointAtTheirKey) {
  const std::string male1 = Read(kData + "male1.txt");
  // a conversion factor that turns a value into something not finite
  std::string huge = male1;
  huge.replace(huge.find("Ls1L: 4.9"), 9, "Ls1L: 1e307");
  huge.replace(huge.find(":  .01"), 6, ": 100");
  ExpectRejected([&] { ParseYeadonMeasurements(huge, "huge"); }, "huge", 29, "Ls1L",
                 "not a finite number");
  // a negative factor
  std::string negative = male1;
  negative.replace(negative.find(":  .01"), 6, ": -0.01");
  ExpectRejected([&] { ParseYeadonMeasurements(negative, "neg"); }, "neg", 14,
                 "measurementconversionfactor", "negative");
  // an empty file, a file of a single number
  ExpectRejected([&] { ParseYeadonMeasurements("", "empty"); }, "empty", 1, "(file)",
                 "found nothing; expected a mapping");
  ExpectRejected([&] { ParseYeadonMeasurements("42\n", "n"); }, "n", 1, "(file)",
                 "found '42'; expected a mapping");
  // a ',' outside a flow collection, which yaml-cpp 0.7 would parse without end
  ExpectRejected([&] { ParseYeadonMeasurements(",", "comma"); }, "comma", 1, "(syntax)",
                 "does not advance");
  // a totalmass that is no number; one <= 0 means none
  std::string mass = male1;
  mass.replace(mass.find("Ls1L: 4.9"), 9, "totalmass: heavy\nLs1L: 4.9");
  ExpectRejected([&] { ParseYeadonMeasurements(mass, "mass"); }, "mass", 29, "totalmass",
                 "expected the measured mass");
  // an averaged measurement that forms no solid: the left one's line, both sides named
  std::string arm = male1;
  arm.replace(arm.find("La3L: 33"), 8, "La3L: 10");
  const std::string path =
      (salto::testing::FreshTempDir("salto_yeadon_arm") / "short_arm.txt").string();
  std::ofstream(path) << arm;
  ExpectRejected([&] { LoadYeadonBody(path, {}); }, path, 70, "La3L", "(the mean of La3L");
}

// ---------------------------------------------------------------------------------------------
// configuration files

TEST(YeadonFile, BadConfigurationsAreRefusedAtTheirLineAndKey) {
  const std::string cfg = Read(kData + "CFGtemplate.txt");
  std::string missing = cfg;
  missing.erase(missing.find("K1K2flexion: 0.0"));
  ExpectRejected([&] { ParseYeadonConfiguration(missing, "c"); }, "c", 1, "K1K2flexion", "missing");
  std::string unknown = cfg;
  unknown.replace(unknown.find("twist"), 5, "twsit");
  ExpectRejected([&] { ParseYeadonConfiguration(unknown, "c"); }, "c", 3, "twsit",
                 "did you mean 'twist'?");
  ExpectRejected([&] { ParseYeadonConfiguration(cfg + "tilt: 0.1\n", "c"); }, "c", 22, "tilt",
                 "appears twice (first on line 2)");
  std::string word = cfg;
  word.replace(word.find("J1J2flexion: 0.0"), 16, "J1J2flexion: bent");
  ExpectRejected([&] { ParseYeadonConfiguration(word, "c"); }, "c", 20, "J1J2flexion",
                 "expected an angle in radians");
}

}  // namespace
}  // namespace salto::io
